rpc_add_test(test_qp
  SOURCES test_qp_kkt.cpp test_qp_cases.cpp test_qp_warm_start.cpp
  LIBS rpc_qp rpc_test_alloc_counter
  LABELS qp)
