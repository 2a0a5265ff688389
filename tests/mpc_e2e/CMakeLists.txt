# Convex-MPC quadruped trot end to end (MuJoCo, ODE; KF estimator) through the supervisor.
rpc_add_test(test_mpc_e2e SOURCES test_mpc_e2e.cpp LIBS rpc_robot rpc_model rpc_lcmtypes PkgConfig::LCM Eigen3::Eigen
             LABELS e2e TIMEOUT 2400)
add_dependencies(test_mpc_e2e sim_bridge estimator controller rpc_scenario rpc_supervisor)
