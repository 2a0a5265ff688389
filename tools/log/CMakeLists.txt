# rpc_log: LCM logs as MCAP (JSON + JSON schema per channel), CSV for ./rpc plot, a summary.
add_executable(rpc_log log_main.cpp mcap_writer.cpp)
target_link_libraries(rpc_log PRIVATE rpc_schema_json PkgConfig::LCM)
