# rpc_wbc: tasks, contacts, internal constraints, TCIContainer, IHWBC and WBIC (issue 5).
add_library(rpc_wbc STATIC
  src/actuation.cpp
  src/task.cpp
  src/selected_joint_task.cpp
  src/joint_task.cpp
  src/link_pos_task.cpp
  src/link_ori_task.cpp
  src/com_task.cpp
  src/cam_task.cpp
  src/wbo_task.cpp
  src/centroidal_bias.cpp
  src/contact.cpp
  src/point_contact.cpp
  src/surface_contact.cpp
  src/internal_constraint.cpp
  src/coupled_joint_constraint.cpp
  src/weighted_gram.cpp
  src/tci_container.cpp
  src/contact_stack.cpp
  src/internal_force_projection.cpp
  src/pseudo_inverse.cpp
  src/tree_inverse.cpp
  src/joint_integrator.cpp
  src/ihwbc.cpp
  src/wbic.cpp)
target_include_directories(rpc_wbc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_wbc PUBLIC rpc_model rpc_qp Eigen3::Eigen)
