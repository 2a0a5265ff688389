# rpc_scenario: the scripted operator of end-to-end runs (ScenarioNode).
add_library(rpc_scenario_node STATIC scenario_node.cpp)
target_include_directories(rpc_scenario_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rpc_scenario_node PUBLIC rpc_node rpc_config)
add_executable(rpc_scenario scenario_main.cpp)
target_link_libraries(rpc_scenario PRIVATE rpc_scenario_node)
