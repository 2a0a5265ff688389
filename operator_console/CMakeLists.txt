# operator_console: the command table, parser and console model (rpc_operator),
# the script form rpc_send and the ncurses console rpc_console.
find_package(Curses REQUIRED)

add_library(rpc_operator
  src/ack.cpp
  src/command_parser.cpp
  src/command_table.cpp
  src/console_config.cpp
  src/console_state.cpp
  src/console_view.cpp
  src/key_input.cpp
  src/message_factory.cpp
  src/request.cpp)
target_include_directories(rpc_operator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_operator PUBLIC rpc_runtime rpc_config rpc_lcmtypes rpc_auth)

add_executable(rpc_send src/rpc_send_main.cpp)
target_link_libraries(rpc_send PRIVATE rpc_operator rpc_bus)

add_executable(rpc_console src/rpc_console_main.cpp src/curses_screen.cpp)
target_include_directories(rpc_console PRIVATE ${CURSES_INCLUDE_DIRS})
target_link_libraries(rpc_console PRIVATE rpc_operator rpc_bus rpc_node ${CURSES_LIBRARIES})
