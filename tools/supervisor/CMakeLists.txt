# rpc_supervisor: starts, watches and stops a launch file's processes (or runs its nodes in one
# process, --in-process).
add_executable(rpc_supervisor supervisor_main.cpp launch_file.cpp process_group.cpp process_monitor.cpp in_process.cpp)
target_link_libraries(rpc_supervisor PRIVATE rpc_bus rpc_auth rpc_config rpc_runtime rpc_node
  rpc_sim_bridge_node rpc_estimator_node rpc_planner_node rpc_controller_node rpc_mpc_node rpc_scenario_node rpc_pd_hold_node)
target_compile_definitions(rpc_supervisor PRIVATE RPC_BINARY_DIR="${CMAKE_BINARY_DIR}")

# rpc_heartbeat: the smallest real process (publishes PROCESS_STATUS at 10 Hz,
# stops cleanly on SIGTERM); used by supervisor tests and as a template.
add_executable(rpc_heartbeat heartbeat_main.cpp)
target_link_libraries(rpc_heartbeat PRIVATE rpc_node)

# rpc_logger: the supervisor's lossless --log recorder (logger_main.cpp).
add_executable(rpc_logger logger_main.cpp)
target_link_libraries(rpc_logger PRIVATE rpc_bus rpc_runtime)
add_dependencies(rpc_supervisor rpc_logger)
