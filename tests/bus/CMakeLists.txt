rpc_add_test(test_bus SOURCES test_bus.cpp LIBS rpc_bus)
