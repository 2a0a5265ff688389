# rpc_foxglove: the live robot in Foxglove Studio (foxglove.websocket.v1 on websocketpp/asio).
add_library(rpc_foxglove_server STATIC foxglove_server.cpp)
target_include_directories(rpc_foxglove_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rpc_foxglove_server PUBLIC rpc_live_ws rpc_robot rpc_config)
add_executable(rpc_foxglove foxglove_main.cpp)
target_link_libraries(rpc_foxglove PRIVATE rpc_foxglove_server)
