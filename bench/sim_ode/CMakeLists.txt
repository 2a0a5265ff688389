# Step time of the ODE backend per robot (issue 4).
rpc_add_bench(bench_ode SOURCES bench_ode.cpp LIBS rpc_sim_ode)
