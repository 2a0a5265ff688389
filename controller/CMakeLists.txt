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
