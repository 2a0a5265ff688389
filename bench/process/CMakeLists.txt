# Process-layer benchmarks: lockstep real-time factor in-process vs multi-process, real-time
# sensor-to-command latency (docs/performance.md "Process layer"). Run: ./build/bench/bench_process.
add_executable(lcm_echo lcm_echo.cpp)
target_link_libraries(lcm_echo PRIVATE rpc_node rpc_bus)
set_target_properties(lcm_echo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

add_executable(bench_process bench_process.cpp)
target_link_libraries(bench_process PRIVATE rpc_config rpc_runtime lcm)
target_compile_definitions(bench_process PRIVATE RPC_BINARY_DIR="${CMAKE_BINARY_DIR}" RPC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(bench_process PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
add_dependencies(bench_process lcm_echo rpc_supervisor sim_bridge estimator planner controller rpc_scenario)
