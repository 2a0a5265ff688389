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

# rpc_sim_mesh: URDF mesh paths (package://) and STL/OBJ/DAE triangles, for both engines.
find_library(RPC_TINYXML_LIB tinyxml REQUIRED)
add_library(rpc_sim_mesh STATIC src/urdf_mesh.cpp)
target_include_directories(rpc_sim_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_sim_mesh PUBLIC Eigen3::Eigen PRIVATE ${RPC_TINYXML_LIB})

add_library(rpc_sim_mujoco_model STATIC src/mujoco_model.cpp src/mujoco_precision.cpp)
target_include_directories(rpc_sim_mujoco_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_sim_mujoco_model PUBLIC rpc_model mujoco::mujoco
                      PRIVATE rpc_sim_mesh urdfdom::urdfdom_model ${RPC_TINYXML_LIB})

# rpc_sim_ode: the ODE 0.16 backend (its own target: ODE's headers stay private to it).
include(${CMAKE_CURRENT_SOURCE_DIR}/ode.cmake)

# rpc_sim: the PhysicsBackend interface, the MuJoCo backend and make_backend() (MuJoCo | ODE).
# No LCM: bridge devices (sim_bridge, motor_emulator) are built on it.
# SimRobot: a robot in an engine as bridge devices and the motor emulator use it.
add_library(rpc_sim STATIC src/mujoco_backend.cpp src/make_backend.cpp src/sim_robot.cpp src/terrain.cpp)
target_include_directories(rpc_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_sim PUBLIC rpc_sim_mujoco_model rpc_sim_ode rpc_model rpc_interface rpc_robot rpc_config)
