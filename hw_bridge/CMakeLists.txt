# hw_bridge: the hardware bridge process (MotorBus over SocketCAN / UDP, same LCM interface as
# sim_bridge) and the MuJoCo-backed motor emulator process.
add_library(rpc_hw_bridge STATIC
  src/hw_config.cpp
  src/joint_layout.cpp
  src/transports.cpp
  src/hw_bridge_core.cpp)
target_include_directories(rpc_hw_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_hw_bridge PUBLIC rpc_can rpc_model rpc_runtime rpc_lcmtypes)

add_executable(hw_bridge src/hw_bridge_main.cpp)
target_link_libraries(hw_bridge PRIVATE rpc_hw_bridge)

# The emulator needs sim_bridge's MuJoCo backend (added before hw_bridge by the top level).
if(NOT TARGET rpc_sim_backend)
  message(STATUS "hw_bridge: sim_bridge not configured, motor_emulator skipped")
  return()
endif()
add_library(rpc_hw_emulator STATIC
  src/emulator_config.cpp
  src/emulated_robot.cpp)
target_include_directories(rpc_hw_emulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_hw_emulator PUBLIC rpc_hw_bridge rpc_sim_backend)

add_executable(motor_emulator src/motor_emulator_main.cpp)
target_link_libraries(motor_emulator PRIVATE rpc_hw_emulator)
