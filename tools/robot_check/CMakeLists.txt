# rpc_robot_check: `./rpc robot check URDF [--fixed|--floating]` (issue 18).
find_package(urdfdom REQUIRED)
add_library(rpc_robot_report STATIC src/robot_report.cpp)
target_include_directories(rpc_robot_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rpc_robot_report PUBLIC rpc_model rpc_sim PRIVATE rpc_sim_mesh urdfdom::urdfdom_model)
add_executable(rpc_robot_check src/main.cpp)
target_link_libraries(rpc_robot_check PRIVATE rpc_robot_report)

# rpc_robot_new: `./rpc robot new NAME --urdf PATH --kind humanoid|quadruped|arm` (issue 18): the
# robot file, process configs and launch files from config/templates, derived from the URDF.
add_library(rpc_robot_new_lib STATIC src/robot_new.cpp)
target_include_directories(rpc_robot_new_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rpc_robot_new_lib PUBLIC rpc_model Eigen3::Eigen
  PRIVATE rpc_robot rpc_config rpc_sim rpc_estimation rpc_controller rpc_planner_core urdfdom::urdfdom_model)
add_executable(rpc_robot_new src/new_main.cpp)
target_link_libraries(rpc_robot_new PRIVATE rpc_robot_new_lib)

if(RPC_BUILD_TESTS)
  set(_u ${CMAKE_SOURCE_DIR}/tests/model/urdf)
  add_test(NAME robot_check_mimic_gripper COMMAND rpc_robot_check ${_u}/mimic_gripper.urdf --fixed)
  set_tests_properties(robot_check_mimic_gripper PROPERTIES
    PASS_REGULAR_EXPRESSION "couplings \\(2\\).*right_finger_joint = -1 \\* finger_joint.*0 errors")
  add_test(NAME robot_check_meshes COMMAND rpc_robot_check ${_u}/meshes.urdf --fixed)
  set_tests_properties(robot_check_meshes PROPERTIES PASS_REGULAR_EXPRESSION "mujoco: ok.*ode: ok.*0 errors")
  # Errors exit non-zero and name the fix.
  add_test(NAME robot_check_prismatic_mimic COMMAND rpc_robot_check ${_u}/prismatic_mimic_gripper.urdf --fixed)
  set_tests_properties(robot_check_prismatic_mimic PROPERTIES WILL_FAIL TRUE)
  add_test(NAME robot_check_prismatic_mimic_message COMMAND rpc_robot_check ${_u}/prismatic_mimic_gripper.urdf --fixed)
  set_tests_properties(robot_check_prismatic_mimic_message PROPERTIES
    PASS_REGULAR_EXPRESSION "ERROR ode:.*finger_joint2.*simulate this robot in MuJoCo")
  add_test(NAME robot_check_missing_file COMMAND rpc_robot_check /nonexistent.urdf)
  set_tests_properties(robot_check_missing_file PROPERTIES WILL_FAIL TRUE)
endif()
