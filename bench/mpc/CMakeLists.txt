rpc_add_bench(bench_mpc SOURCES bench_mpc.cpp LIBS rpc_mpc rpc_qp)
if(TARGET bench_mpc)
  # Robot fixtures and the single-rigid-body plant shared with tests/mpc.
  target_include_directories(bench_mpc PRIVATE ${CMAKE_SOURCE_DIR}/tests/mpc)
endif()
