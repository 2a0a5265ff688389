# The process layer end to end: reproducibility over LCM and in one process; the nodes driven
# without multicast.
rpc_add_test(test_determinism SOURCES test_determinism.cpp LABELS e2e TIMEOUT 900)
add_dependencies(test_determinism sim_bridge estimator planner controller rpc_scenario rpc_supervisor)
