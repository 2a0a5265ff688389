# rpc_runtime: clocks, logging, loop statistics, rate loops, signals, process arguments.
# No LCM, no YAML: rpc_bus and rpc_config own those.
add_library(rpc_runtime
  src/log.cpp
  src/loop_stats.cpp
  src/process_args.cpp
  src/rate_loop.cpp
  src/shutdown.cpp)
target_include_directories(rpc_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_runtime PUBLIC Threads::Threads)
