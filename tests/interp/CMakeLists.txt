rpc_add_test(test_interp
  SOURCES test_scalar_curves.cpp test_vector_curves.cpp test_quaternion_curve.cpp
  LIBS rpc_interp rpc_test_alloc_counter
  LABELS interp)
