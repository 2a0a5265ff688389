# estimator process (issue 6): SENSORS (+ GROUND_TRUTH in cheater mode) -> STATE.
add_executable(estimator src/estimator_main.cpp)
target_link_libraries(estimator PRIVATE rpc_estimation rpc_runtime)
