# The one bridge policy and core, on both devices (MuJoCo and the CAN motor bus), no multicast.
rpc_add_test(test_bridge SOURCES test_bridge.cpp
             LIBS rpc_sim_bridge_node rpc_hw_bridge_node rpc_test_alloc_counter TIMEOUT 120)
