# The viewer in a real browser (Chromium headless via playwright-core, web/).
rpc_add_test(test_viz SOURCES test_viz.cpp LIBS rpc_schema_json rpc_lcmtypes PkgConfig::LCM LABELS e2e TIMEOUT 400)
add_dependencies(test_viz rpc_viz rpc_supervisor sim_bridge estimator planner controller rpc_scenario)
