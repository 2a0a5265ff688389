# rpc_node: Node (a process's logic over a Bus), StatusReporter (PROCESS_STATUS), run_process()
# (every main) and InProcessHost (the nodes of a launch in one process).
add_library(rpc_node STATIC src/node.cpp src/run_process.cpp src/in_process_host.cpp src/checkpoint.cpp)
target_include_directories(rpc_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_node PUBLIC rpc_bus rpc_runtime rpc_lcmtypes)
