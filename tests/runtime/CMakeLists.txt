rpc_add_test(test_messages SOURCES test_messages.cpp LIBS rpc_lcmtypes)
rpc_add_test(test_loop SOURCES test_loop.cpp LIBS rpc_runtime rpc_test_alloc_counter)
