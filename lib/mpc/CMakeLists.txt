# rpc_mpc: convex MPC (single rigid body) and VI-MPC, gait tables, Raibert foot placement,
# swing trajectories and contact events (issue 15). LCM-free; depends on the robot model
# (VI-MPC inertias), the interpolation curves (swing) and the QP status codes.
add_library(rpc_mpc STATIC
  src/srbd.cpp
  src/contact_cone.cpp
  src/mpc_config.cpp
  src/ltv_condensing.cpp
  src/condensed_mpc_qp.cpp
  src/block_row_qp.cpp
  src/convex_mpc.cpp
  src/gait_table.cpp
  src/reference.cpp
  src/inertia_predictor.cpp
  src/foot_placement.cpp
  src/swing_trajectory.cpp
  src/contact_event.cpp
  src/locomotion_mpc.cpp)
target_include_directories(rpc_mpc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_mpc PUBLIC rpc_qp rpc_model rpc_interp Eigen3::Eigen)
