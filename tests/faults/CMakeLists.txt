# The fault campaign (issue 14): each fault class against the real processes.
rpc_add_test(test_process_faults SOURCES test_process_faults.cpp LIBS rpc_bus rpc_runtime LABELS e2e TIMEOUT 600)
add_dependencies(test_process_faults rpc_supervisor sim_bridge estimator controller)
rpc_add_test(test_bus_faults SOURCES test_bus_faults.cpp LIBS rpc_bus rpc_runtime LABELS e2e TIMEOUT 600)
add_dependencies(test_bus_faults rpc_supervisor sim_bridge estimator controller rpc_fuzz)
rpc_add_test(test_mutator SOURCES test_mutator.cpp LIBS rpc_fuzz_lib rpc_schema TIMEOUT 60)
rpc_add_test(test_two_hosts SOURCES test_two_hosts.cpp LIBS rpc_runtime lcm LABELS e2e TIMEOUT 300)
add_dependencies(test_two_hosts rpc_supervisor hw_bridge motor_emulator estimator controller rpc_scenario)
rpc_add_test(test_hw_faults SOURCES test_hw_faults.cpp LIBS rpc_bus rpc_runtime LABELS e2e TIMEOUT 600)
add_dependencies(test_hw_faults rpc_supervisor hw_bridge motor_emulator estimator controller)
rpc_add_test(test_config_errors SOURCES test_config_errors.cpp
             LIBS rpc_sim_bridge_node rpc_estimator_node rpc_controller_node rpc_planner_node rpc_hw_bridge_node rpc_hw_emulator yaml-cpp TIMEOUT 600)
