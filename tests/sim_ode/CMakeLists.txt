# ODE backend of sim_bridge (issue 4).
rpc_add_test(test_ode_backend
  SOURCES test_ode_backend.cpp test_ode_contact.cpp
  LIBS rpc_sim_ode rpc_model rpc_test_alloc_counter
  TIMEOUT 600)
# URDF-support robots (tests/model/urdf) in both engines (issue 18).
rpc_add_test(test_urdf_sims SOURCES test_urdf_sims.cpp LIBS rpc_sim rpc_sim_mesh rpc_model rpc_test_alloc_counter TIMEOUT 300)
