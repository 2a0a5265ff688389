add_executable(rpc_supervisor supervisor_main.cpp launch_file.cpp process_group.cpp)
target_link_libraries(rpc_supervisor PRIVATE rpc_runtime)
target_compile_definitions(rpc_supervisor PRIVATE RPC_BINARY_DIR="${CMAKE_BINARY_DIR}")

# rpc_heartbeat: the smallest real process (publishes PROCESS_STATUS at 10 Hz,
# stops cleanly on SIGTERM); used by supervisor tests and as a template.
add_executable(rpc_heartbeat heartbeat_main.cpp)
target_link_libraries(rpc_heartbeat PRIVATE rpc_runtime)
