# rpc_schema: the LCM message set as data (lcmtypes/*.lcm parsed at start-up), fingerprints as
# lcm-gen computes them, and validation of a datagram before it is decoded.
file(GLOB _lcm_files ${CMAKE_SOURCE_DIR}/lcmtypes/*.lcm)
list(SORT _lcm_files)
set(_embedded ${CMAKE_CURRENT_BINARY_DIR}/lcm_sources.cpp)
string(REPLACE ";" "|" _lcm_arg "${_lcm_files}")
add_custom_command(
  OUTPUT ${_embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${_embedded} "-DFILES=${_lcm_arg}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_lcm.cmake
  DEPENDS ${_lcm_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_lcm.cmake
  COMMENT "rpc_schema: embedding lcmtypes/*.lcm"
  VERBATIM)
add_library(rpc_schema STATIC src/schema.cpp src/builtin.cpp ${_embedded})
target_include_directories(rpc_schema PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# rpc_schema_json: messages as JSON and JSON schemas from the Registry (tools only).
find_package(nlohmann_json 3 REQUIRED)
add_library(rpc_schema_json STATIC src/json.cpp)
target_link_libraries(rpc_schema_json PUBLIC rpc_schema nlohmann_json::nlohmann_json)
