# CAN layer benchmarks (see docs/performance.md, section "CAN / hw_bridge").
rpc_add_bench(bench_can SOURCES bench_can.cpp LIBS rpc_can)
