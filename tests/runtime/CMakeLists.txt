add_executable(rpc_test_publisher publisher_main.cpp)
target_link_libraries(rpc_test_publisher PRIVATE rpc_runtime)
set_target_properties(rpc_test_publisher PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

rpc_add_test(test_messages SOURCES test_messages.cpp LIBS rpc_lcmtypes)
rpc_add_test(test_config SOURCES test_config.cpp LIBS rpc_runtime)
rpc_add_test(test_lcm_node SOURCES test_lcm_node.cpp LIBS rpc_runtime)
add_dependencies(test_lcm_node rpc_test_publisher)
rpc_add_test(test_loop SOURCES test_loop.cpp LIBS rpc_runtime rpc_test_alloc_counter)
