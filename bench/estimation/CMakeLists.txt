# Estimator update time per tick (issue 6).
rpc_add_bench(bench_estimation SOURCES bench_estimation.cpp LIBS rpc_estimation rpc_codec)
