# controller: ControlArchitecture (state machines, managers, TCI, WBC) and its process.
add_library(rpc_controller STATIC
  src/control_architecture.cpp
  src/controller_config.cpp
  src/dcm_manager.cpp
  src/interrupt_handler.cpp
  src/locomotion_states.cpp
  src/manipulation_states.cpp
  src/mpc_coordinator.cpp
  src/mpc_locomotion_config.cpp
  src/mpc_model.cpp
  src/mpc_locomotion_state.cpp
  src/state_machine.cpp
  src/swing_foot_manager.cpp
  src/task_gain_handler.cpp
  src/walking_config.cpp
  src/walking_coordinator.cpp
  src/walking_states.cpp
  src/wbc_solver.cpp)
target_include_directories(rpc_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_controller PUBLIC rpc_mpc rpc_wbc rpc_planning rpc_interp rpc_model rpc_robot rpc_config rpc_runtime)

add_library(rpc_controller_node STATIC src/controller_node.cpp)
target_link_libraries(rpc_controller_node PUBLIC rpc_controller rpc_node rpc_codec rpc_auth)

add_executable(controller src/controller_main.cpp)
target_link_libraries(controller PRIVATE rpc_controller_node)

# MPC_REQUEST / MPC_PLAN codecs (controller and rpc_mpc).
add_library(rpc_mpc_messages STATIC src/mpc_messages.cpp)
target_link_libraries(rpc_mpc_messages PUBLIC rpc_controller rpc_lcmtypes)
target_link_libraries(rpc_controller_node PUBLIC rpc_mpc_messages)

# rpc_mpc: the convex MPC in its own process (mpc.process). (Target rpc_mpc is lib/mpc.)
add_library(rpc_mpc_node STATIC src/mpc_node.cpp)
target_link_libraries(rpc_mpc_node PUBLIC rpc_mpc_messages rpc_controller rpc_node)
add_executable(rpc_mpc_process src/mpc_main.cpp)
set_target_properties(rpc_mpc_process PROPERTIES OUTPUT_NAME rpc_mpc)
target_link_libraries(rpc_mpc_process PRIVATE rpc_mpc_node)
