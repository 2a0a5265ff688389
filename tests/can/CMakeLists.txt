# CAN layer tests (lib/can). Unit tests use the in-process LoopbackCanBus; the link tests use the
# user-space UDP transport on the host and real SocketCAN (vcan) inside QEMU.
rpc_add_test(test_can_protocol SOURCES test_can_protocol.cpp LIBS rpc_can)
rpc_add_test(test_can_mapping SOURCES test_can_mapping.cpp LIBS rpc_can)
rpc_add_test(test_can_motor_bus SOURCES test_can_motor_bus.cpp LIBS rpc_can rpc_test_alloc_counter)
rpc_add_test(test_can_transports SOURCES test_can_transports.cpp LIBS rpc_can)
rpc_add_test(test_can_multi_bus SOURCES test_can_multi_bus.cpp LIBS rpc_can rpc_test_alloc_counter)
rpc_add_test(test_can_signal SOURCES test_can_signal.cpp LIBS rpc_can)

# Link test program (plain executable, also run inside QEMU on vcan).
add_executable(can_link_test can_link_test.cpp)
target_link_libraries(can_link_test PRIVATE rpc_can Threads::Threads)
set_target_properties(can_link_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
if(RPC_BUILD_TESTS)
  add_test(NAME test_can_link_udp
           COMMAND can_link_test --transport udp --motors 12 --seconds 2 --mode lockstep)
  set_tests_properties(test_can_link_udp PROPERTIES TIMEOUT 120 LABELS "can")
endif()

# Real SocketCAN: the same link test on two CanSocket(vcan0) inside a QEMU (TCG) VM. Skips (77)
# only when qemu-system-x86_64 / busybox-static / a kernel with CAN modules are not installed.
# The lockstep link run and test_can_transports (CanSocket on vcan0) decide pass/fail; a realtime
# run (1 kHz wall clock, TCG) is reported after them.
if(RPC_BUILD_TESTS)
  add_test(NAME test_can_vcan_qemu
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/qemu/run_vcan_test.sh ${CMAKE_BINARY_DIR}/qemu-vcan
                   $<TARGET_FILE:can_link_test> --transport vcan --motors 12 --seconds 2 --mode lockstep)
  set_tests_properties(test_can_vcan_qemu PROPERTIES
                       LABELS "qemu;can" SKIP_RETURN_CODE 77 TIMEOUT 900
                       ENVIRONMENT "RPC_VCAN_EXTRA_BINS=$<TARGET_FILE:test_can_transports>;RPC_VCAN_EXTRA_CMDS=/bin/vcan_test --transport vcan --motors 12 --seconds 2 --mode realtime --require-no-miss 0")
endif()
