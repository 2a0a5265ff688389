# operator_console tests: unit tests of the table/parser/model, rpc_send over
# real LCM, the console driven through tmux, and e-stop end to end with a real
# sim_bridge.
rpc_add_test(test_operator_unit SOURCES test_command_parser.cpp test_console_model.cpp LIBS rpc_operator rpc_bus)
rpc_add_test(test_rpc_send SOURCES test_rpc_send.cpp LIBS rpc_operator rpc_bus TIMEOUT 120)
add_dependencies(test_rpc_send rpc_send)
rpc_add_test(test_console_tmux SOURCES test_console_tmux.cpp LIBS rpc_operator rpc_bus TIMEOUT 120)
add_dependencies(test_console_tmux rpc_console)
rpc_add_test(test_estop_e2e SOURCES test_estop_e2e.cpp LIBS rpc_operator rpc_bus TIMEOUT 180)
add_dependencies(test_estop_e2e rpc_console rpc_send sim_bridge rpc_pd_hold)
rpc_add_test(test_teleop_e2e SOURCES test_teleop_e2e.cpp LIBS rpc_operator rpc_bus TIMEOUT 120)
add_dependencies(test_teleop_e2e rpc_send sim_bridge controller)
