# sim_bridge: physics backends (MuJoCo, ODE) behind one LCM interface.
add_library(rpc_sim_backend STATIC
  src/sim_bridge_core.cpp
  src/sim_config.cpp
  src/sim_bridge_app.cpp)
target_include_directories(rpc_sim_backend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_sim_backend PUBLIC rpc_sim rpc_model rpc_runtime rpc_lcmtypes)

add_executable(sim_bridge src/sim_bridge_main.cpp)
target_link_libraries(sim_bridge PRIVATE rpc_sim_backend)
