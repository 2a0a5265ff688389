rpc_add_bench(bench_planning SOURCES bench_planning.cpp LIBS rpc_planning)
