rpc_add_test(test_config SOURCES test_config.cpp LIBS rpc_config)
