rpc_add_bench(bench_qp SOURCES bench_qp.cpp LIBS rpc_qp)
