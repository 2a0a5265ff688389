rpc_add_test(test_wbc
  SOURCES test_coupled_joint.cpp test_pseudo_inverse.cpp test_tasks.cpp test_contacts.cpp test_ihwbc.cpp test_joint_integrator.cpp test_wbic.cpp test_no_alloc.cpp test_closed_loop.cpp test_tci_container.cpp test_closed_loop_humanoid.cpp test_wbic_reference.cpp test_tree_inverse.cpp
  LIBS rpc_wbc rpc_test_alloc_counter)
