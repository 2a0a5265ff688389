# rpc_model: rigid-body model from URDF (urdfdom) and dynamics algorithms (issue 3).
find_package(urdfdom REQUIRED)
add_library(rpc_model STATIC
  src/model_builder.cpp
  src/data.cpp
  src/kinematics.cpp
  src/dynamics.cpp
  src/centroidal.cpp
  src/limb_ik.cpp
  src/robot_system.cpp)
target_include_directories(rpc_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_model PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
