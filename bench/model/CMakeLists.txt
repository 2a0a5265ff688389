# Robot model benchmarks vs MuJoCo (issue 3).
rpc_add_bench(bench_model SOURCES bench_model.cpp LIBS rpc_model rpc_sim_mujoco_model)
