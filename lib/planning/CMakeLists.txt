# rpc_planning: footstep generation and DCM (divergent component of motion) planning.
add_library(rpc_planning
  src/footstep_generator.cpp
  src/dcm_segment.cpp
  src/dcm_planner.cpp
  src/walk_command.cpp)
target_include_directories(rpc_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_planning PUBLIC rpc_interp Eigen3::Eigen)
