rpc_add_test(test_mpc
  SOURCES test_block_row_qp.cpp test_srbd.cpp test_convex_mpc.cpp test_locomotion.cpp test_foot_swing.cpp test_vi_mpc.cpp
    test_mpc_alloc.cpp
  LIBS rpc_mpc rpc_qp rpc_test_alloc_counter
  LABELS mpc)
