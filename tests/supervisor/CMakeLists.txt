rpc_add_test(test_supervisor SOURCES test_supervisor.cpp LIBS rpc_bus rpc_runtime TIMEOUT 200)
add_dependencies(test_supervisor rpc_supervisor rpc_heartbeat)
