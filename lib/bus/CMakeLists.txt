# rpc_bus: the Bus interface, LcmBus (LCM's UDP multicast protocol, liblcm for other providers),
# MemoryBus, and typed publish / validated subscribe over rpc_schema.
add_library(rpc_bus STATIC src/bus.cpp src/lcm_wire.cpp src/lcm_bus.cpp src/memory_bus.cpp src/log_writer.cpp
            src/async_publisher.cpp)
target_include_directories(rpc_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_bus PUBLIC rpc_schema rpc_lcmtypes PkgConfig::LCM Threads::Threads)
