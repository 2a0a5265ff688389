# LCM logs as MCAP / CSV / plots (tools/log), read back by @mcap/core (web/).
rpc_add_test(test_log SOURCES test_log.cpp LIBS rpc_schema_json rpc_lcmtypes PkgConfig::LCM LABELS e2e TIMEOUT 300)
add_dependencies(test_log rpc_log rpc_supervisor sim_bridge estimator controller)
