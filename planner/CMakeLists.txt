# planner: PlanBuilder (footsteps + DCM plans, no LCM), the PlannerNode and its process.
add_library(rpc_planner_core STATIC src/plan_builder.cpp src/planner_config.cpp)
target_include_directories(rpc_planner_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_planner_core PUBLIC rpc_planning rpc_interp rpc_robot rpc_config)

add_library(rpc_planner_node STATIC src/planner_node.cpp)
target_link_libraries(rpc_planner_node PUBLIC rpc_planner_core rpc_node rpc_codec)

add_executable(planner src/planner_main.cpp)
target_link_libraries(planner PRIVATE rpc_planner_node)
