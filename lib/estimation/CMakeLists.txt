# rpc_estimation: floating-base state estimation (issue 6): contact detection,
# simple (IMU + leg kinematics) and Kalman-filter estimators, cheater pass-through.
add_library(rpc_estimation STATIC
  src/contact_detector.cpp
  src/contact_schedule.cpp
  src/leg_kinematics.cpp
  src/velocity_filter.cpp
  src/simple_estimator.cpp
  src/kalman_filter.cpp
  src/kf_estimator.cpp
  src/input_validator.cpp
  src/estimator_config.cpp
  src/state_estimator.cpp)
target_include_directories(rpc_estimation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_estimation PUBLIC rpc_model rpc_interface rpc_planning rpc_config rpc_robot Eigen3::Eigen)
