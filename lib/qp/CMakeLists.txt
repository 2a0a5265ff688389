# rpc_qp: dense strictly convex QP solver (Goldfarb-Idnani dual active set).
add_library(rpc_qp
  src/qp_solver.cpp
  src/qp_status.cpp)
target_include_directories(rpc_qp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_qp PUBLIC Eigen3::Eigen)
