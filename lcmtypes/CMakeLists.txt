# LCM message set (package rpc): C++ headers generated at build time into
# ${CMAKE_BINARY_DIR}/lcmtypes/rpc/*.hpp, and a Java jar for lcm-spy.
file(GLOB RPC_LCM_FILES ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
list(SORT RPC_LCM_FILES)
set(_gen_dir ${CMAKE_BINARY_DIR}/lcmtypes)
set(_hpp_files)
set(_java_files)
foreach(f ${RPC_LCM_FILES})
  get_filename_component(_n ${f} NAME_WE)
  list(APPEND _hpp_files ${_gen_dir}/rpc/${_n}.hpp)
  list(APPEND _java_files ${_gen_dir}/java/rpc/${_n}.java)
endforeach()

add_custom_command(
  OUTPUT ${_hpp_files}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${_gen_dir} ${RPC_LCM_FILES}
  DEPENDS ${RPC_LCM_FILES}
  COMMENT "lcm-gen: C++ headers for the rpc message set")
add_custom_target(rpc_lcmtypes_gen DEPENDS ${_hpp_files})

add_library(rpc_lcmtypes INTERFACE)
add_dependencies(rpc_lcmtypes rpc_lcmtypes_gen)
target_include_directories(rpc_lcmtypes SYSTEM INTERFACE ${_gen_dir})
target_link_libraries(rpc_lcmtypes INTERFACE PkgConfig::LCM)

# Java jar of our types, so lcm-spy can decode them (./rpc spy).
set(LCM_JAR /usr/share/java/lcm.jar)
if(Java_JAVAC_EXECUTABLE AND Java_JAR_EXECUTABLE AND EXISTS ${LCM_JAR})
  set(RPC_TYPES_JAR ${CMAKE_BINARY_DIR}/java/rpc_types.jar)
  add_custom_command(
    OUTPUT ${RPC_TYPES_JAR}
    COMMAND ${CMAKE_COMMAND} -E remove_directory ${_gen_dir}/java
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen_dir}/java ${_gen_dir}/classes ${CMAKE_BINARY_DIR}/java
    COMMAND ${LCM_GEN} --java --jpath ${_gen_dir}/java ${RPC_LCM_FILES}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAR} -d ${_gen_dir}/classes ${_java_files}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${RPC_TYPES_JAR} -C ${_gen_dir}/classes .
    DEPENDS ${RPC_LCM_FILES}
    COMMENT "lcm-gen + javac: rpc_types.jar for lcm-spy")
  add_custom_target(rpc_lcmtypes_java ALL DEPENDS ${RPC_TYPES_JAR})
else()
  message(WARNING "javac/jar not found: rpc_types.jar for lcm-spy will not be built")
endif()
