add_library(rpc_runtime
  src/lcm_node.cpp
  src/log.cpp
  src/loop_stats.cpp
  src/process_args.cpp
  src/rate_loop.cpp
  src/shutdown.cpp
  src/status_publisher.cpp)
target_include_directories(rpc_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_runtime PUBLIC rpc_lcmtypes PkgConfig::LCM rpc_config Eigen3::Eigen Threads::Threads)
