# rpc_live_ws: what rpc_viz and rpc_foxglove share (WebSocket server setup on websocketpp/asio,
# live LCM read in the server's thread, latest-per-channel, schema decoding, console commands).
add_library(rpc_live_ws STATIC live_ws.cpp)
target_include_directories(rpc_live_ws PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rpc_live_ws PUBLIC ASIO_STANDALONE)
target_link_libraries(rpc_live_ws PUBLIC rpc_bus rpc_schema_json rpc_operator Threads::Threads)
