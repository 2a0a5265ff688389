# rpc_codec: plain data (rpc_interface, rpc_planning) <-> LCM messages, at the nodes' edge.
add_library(rpc_codec STATIC src/codec.cpp)
target_include_directories(rpc_codec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_codec PUBLIC rpc_interface rpc_planning rpc_lcmtypes)
