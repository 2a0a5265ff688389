# Estimator tests (issue 6).
rpc_add_test(test_estimation_units SOURCES test_kalman_filter.cpp test_contact_detector.cpp test_state_estimator.cpp
             LIBS rpc_estimation rpc_codec rpc_test_alloc_counter)
rpc_add_test(test_estimator_process SOURCES test_estimator_process.cpp LIBS rpc_bus rpc_runtime Eigen3::Eigen TIMEOUT 200)
# The end-to-end test runs these binaries (present in a full configure).
foreach(_t estimator sim_bridge rpc_pd_hold rpc_supervisor)
  if(TARGET ${_t})
    add_dependencies(test_estimator_process ${_t})
  endif()
endforeach()
