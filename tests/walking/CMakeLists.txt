# Walking: planner algorithm and walking states in process, and end-to-end
# walking runs (MuJoCo, ODE) through the supervisor.
rpc_add_test(test_walking_unit SOURCES test_walking_unit.cpp
             LIBS rpc_controller rpc_planner_core rpc_codec rpc_test_alloc_counter)
rpc_add_test(test_walking_e2e SOURCES test_walking_e2e.cpp LIBS rpc_model rpc_sim rpc_lcmtypes PkgConfig::LCM
             LABELS e2e TIMEOUT 1200)
add_dependencies(test_walking_e2e sim_bridge planner controller rpc_scenario rpc_supervisor)
if(TARGET estimator)
  add_dependencies(test_walking_e2e estimator)  # WalkingMujocoKf (skipped without the binary)
endif()
rpc_add_test(test_planner_process SOURCES test_planner_process.cpp LIBS rpc_bus rpc_runtime TIMEOUT 60)
add_dependencies(test_planner_process planner)
