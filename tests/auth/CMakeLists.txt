rpc_add_test(test_auth SOURCES test_auth.cpp LIBS rpc_auth rpc_test_alloc_counter TIMEOUT 60)
