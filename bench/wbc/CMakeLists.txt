rpc_add_bench(bench_wbc SOURCES bench_wbc.cpp LIBS rpc_wbc)
if(TARGET bench_wbc)
  # Robot fixtures (standing postures, TCIContainers) shared with tests/wbc.
  target_include_directories(bench_wbc PRIVATE ${CMAKE_SOURCE_DIR}/tests/wbc)
endif()
