# sim_bridge: the bridge core (lib/bridge) over a simulated robot (lib/sim, MuJoCo | ODE).
add_library(rpc_sim_bridge_node STATIC src/sim_bridge_node.cpp)
target_include_directories(rpc_sim_bridge_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_sim_bridge_node PUBLIC rpc_bridge_node rpc_sim)

add_executable(sim_bridge src/sim_bridge_main.cpp)
target_link_libraries(sim_bridge PRIVATE rpc_sim_bridge_node)
