# hw_bridge: the bridge core (lib/bridge) over the motor bus (lib/can: SocketCAN / UDP), and the
# motor emulator (lib/can MotorEmulator on lib/sim physics).
add_library(rpc_hw_device STATIC
  src/hw_config.cpp
  src/joint_layout.cpp
  src/transports.cpp
  src/hw_device.cpp)
target_include_directories(rpc_hw_device PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_hw_device PUBLIC rpc_can rpc_bridge rpc_robot rpc_runtime)

add_library(rpc_hw_bridge_node STATIC src/hw_bridge_node.cpp)
target_link_libraries(rpc_hw_bridge_node PUBLIC rpc_hw_device rpc_bridge_node)

add_executable(hw_bridge src/hw_bridge_main.cpp)
target_link_libraries(hw_bridge PRIVATE rpc_hw_bridge_node)

add_library(rpc_hw_emulator STATIC src/emulator_config.cpp src/emulated_robot.cpp src/motor_emulator_node.cpp)
target_link_libraries(rpc_hw_emulator PUBLIC rpc_hw_device rpc_sim rpc_node rpc_codec)

add_executable(motor_emulator src/motor_emulator_main.cpp)
target_link_libraries(motor_emulator PRIVATE rpc_hw_emulator)
