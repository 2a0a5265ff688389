rpc_add_test(test_planning
  SOURCES test_footstep_generator.cpp test_dcm_planner.cpp
  LIBS rpc_planning rpc_test_alloc_counter
  LABELS planning)
