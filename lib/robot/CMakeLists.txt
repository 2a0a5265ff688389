# rpc_robot: RobotDescription, the one robot file (config/robots/<robot>/robot.yaml).
add_library(rpc_robot STATIC src/robot_description.cpp)
target_include_directories(rpc_robot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_robot PUBLIC rpc_model rpc_config)
