# rpc_foxglove against a running humanoid, through @foxglove/ws-protocol's client (web/).
rpc_add_test(test_foxglove SOURCES test_foxglove.cpp LIBS rpc_schema_json LABELS e2e TIMEOUT 120)
add_dependencies(test_foxglove rpc_foxglove rpc_supervisor sim_bridge estimator controller)
