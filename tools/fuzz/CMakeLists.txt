# rpc_fuzz: a hostile publisher for the fault campaign (records real traffic, sends mutations).
add_library(rpc_fuzz_lib STATIC mutator.cpp)
target_include_directories(rpc_fuzz_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rpc_fuzz_lib PUBLIC rpc_schema rpc_bus)
add_executable(rpc_fuzz fuzz_main.cpp)
target_link_libraries(rpc_fuzz PRIVATE rpc_fuzz_lib rpc_bus rpc_runtime)
