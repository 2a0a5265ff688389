# Plain bench binary (prints a table): LCM ping-pong between two processes.
add_executable(bench_lcm_pingpong bench_lcm_pingpong.cpp)
target_link_libraries(bench_lcm_pingpong PRIVATE rpc_bus rpc_runtime)
target_compile_definitions(bench_lcm_pingpong PRIVATE RPC_BINARY_DIR="${CMAKE_BINARY_DIR}")
set_target_properties(bench_lcm_pingpong PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
