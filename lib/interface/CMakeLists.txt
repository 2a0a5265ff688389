# rpc_interface: the plain data that crosses the process boundaries (SensorData, RobotState,
# GroundTruth, JointCommand, BridgeMode). No LCM: rpc_codec converts to and from the messages.
add_library(rpc_interface STATIC src/interface.cpp)
target_include_directories(rpc_interface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_interface PUBLIC Eigen3::Eigen)
