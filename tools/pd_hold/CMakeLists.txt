# rpc_pd_hold: the smallest controller (PdHoldNode), for lockstep tests and benchmarks.
add_library(rpc_pd_hold_node STATIC pd_hold_node.cpp)
target_include_directories(rpc_pd_hold_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rpc_pd_hold_node PUBLIC rpc_node rpc_auth)
add_executable(rpc_pd_hold pd_hold_main.cpp)
target_link_libraries(rpc_pd_hold PRIVATE rpc_pd_hold_node)
