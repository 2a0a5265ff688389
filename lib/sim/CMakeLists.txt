# rpc_sim_mujoco_model: URDF -> MuJoCo model loader and index mapping (issue 3).
find_package(mujoco REQUIRED)
find_package(urdfdom REQUIRED)
# Debian's mujoco 2.2.2 CMake config lists /usr/include/libqhull_r/ (only present
# with libqhull-dev, which the public headers do not need): drop missing paths.
# The target is made global so tests/ and bench/ can link it too.
get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mj_inc_ok "")
foreach(_d ${_mj_inc})
  if(EXISTS "${_d}")
    list(APPEND _mj_inc_ok "${_d}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_inc_ok}"
                      IMPORTED_GLOBAL TRUE)

add_library(rpc_sim_mujoco_model STATIC src/mujoco_model.cpp src/mujoco_precision.cpp)
target_include_directories(rpc_sim_mujoco_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_sim_mujoco_model PUBLIC rpc_model mujoco::mujoco PRIVATE urdfdom::urdfdom_model)
