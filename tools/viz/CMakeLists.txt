# rpc_viz: the browser view (HTTP + WebSocket on websocketpp/asio, messages as JSON from the schema).
add_library(rpc_viz_server STATIC viz_server.cpp)
target_include_directories(rpc_viz_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rpc_viz_server PUBLIC rpc_live_ws rpc_robot PkgConfig::LCM)
add_executable(rpc_viz viz_main.cpp)
target_link_libraries(rpc_viz PRIVATE rpc_viz_server)
