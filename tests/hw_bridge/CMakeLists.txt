# hw_bridge + motor_emulator: configuration/layout unit tests and full-stack process tests over the
# user-space UDP CAN transport (this host has no SocketCAN).
rpc_add_test(test_hw_bridge_config SOURCES test_hw_bridge_config.cpp LIBS rpc_hw_emulator)
rpc_add_test(test_hw_bridge_process SOURCES test_hw_bridge_process.cpp hw_stack.cpp
             LIBS rpc_hw_device rpc_bus rpc_auth rpc_model rpc_runtime TIMEOUT 300)
add_dependencies(test_hw_bridge_process hw_bridge motor_emulator)
foreach(t rpc_pd_hold rpc_supervisor estimator controller rpc_scenario)
  if(TARGET ${t})
    add_dependencies(test_hw_bridge_process ${t})
  endif()
endforeach()
rpc_add_test(test_hw_bridge_core SOURCES test_hw_bridge_core.cpp LIBS rpc_hw_device rpc_test_alloc_counter)
