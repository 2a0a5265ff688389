# The process layer end to end: reproducibility over LCM and in one process; the nodes driven
# without multicast.
rpc_add_test(test_determinism SOURCES test_determinism.cpp LABELS e2e TIMEOUT 900)
add_dependencies(test_determinism sim_bridge estimator planner controller rpc_scenario rpc_supervisor)
rpc_add_test(test_nodes SOURCES test_nodes.cpp ../../tools/supervisor/process_monitor.cpp
             LIBS rpc_sim_bridge_node rpc_estimator_node rpc_planner_node rpc_controller_node rpc_mpc_node rpc_scenario_node
                  rpc_test_alloc_counter TIMEOUT 300)
rpc_add_test(test_checkpoint SOURCES test_checkpoint.cpp LIBS rpc_node rpc_test_alloc_counter TIMEOUT 60)
