# `rpc robot new` (issue 18): generate a robot from a URDF written here, run its launch.
rpc_add_test(test_robot_new SOURCES test_robot_new.cpp
  LIBS rpc_robot_new_lib rpc_robot rpc_config rpc_lcmtypes PkgConfig::LCM Eigen3::Eigen yaml-cpp TIMEOUT 300)
add_dependencies(test_robot_new rpc_robot_new sim_bridge controller estimator rpc_scenario rpc_supervisor)
