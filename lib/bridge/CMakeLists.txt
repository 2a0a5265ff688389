# rpc_bridge: THE bridge policy (command validation, timeout, hold, damping, e-stop, gain ramp)
# and the device interface, LCM-free. rpc_bridge_node: the one servo loop of both bridges
# (lockstep / real time, SENSORS, ROBOT_DESCRIPTION, ESTOP) over a Bus.
add_library(rpc_bridge STATIC src/bridge_policy.cpp src/bridge_settings.cpp)
target_include_directories(rpc_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_bridge PUBLIC rpc_interface rpc_robot rpc_config)

add_library(rpc_bridge_node STATIC src/bridge_node.cpp)
target_link_libraries(rpc_bridge_node PUBLIC rpc_bridge rpc_node rpc_codec rpc_auth)
