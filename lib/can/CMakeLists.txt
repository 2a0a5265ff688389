# rpc_can: MIT-mode motor protocol, SocketCAN / user-space CAN transports, MotorBus (bridge core)
# and MotorEmulator. No LCM dependency: the hw_bridge process shell adds that.
add_library(rpc_can
  src/bridge_config_loader.cpp
  src/can_socket.cpp
  src/can_transport.cpp
  src/joint_motor_map.cpp
  src/exit_motor_mode_on_signal.cpp
  src/loopback_can_bus.cpp
  src/mit_protocol.cpp
  src/motor_bus.cpp
  src/motor_emulator.cpp
  src/multi_turn_tracker.cpp
  src/udp_can_transport.cpp)
target_include_directories(rpc_can PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_can PUBLIC rpc_config Threads::Threads)
