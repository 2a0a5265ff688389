cmake_minimum_required(VERSION 3.16)
project(rpc_over_lcm LANGUAGES C CXX)

# ---------------------------------------------------------------------------
# Build settings: C++17, Release (-O3) by default, warnings on.
# ---------------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wpedantic -Wno-deprecated-copy)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(RPC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RPC_BUILD_BENCH "Build the benchmarks" ON)

# Absolute path of the source tree, baked into binaries so tests and tools can
# find config/ and URDFs wherever they are started from.
add_compile_definitions(RPC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# ---------------------------------------------------------------------------
# Dependencies (Debian packages; scripts/bootstrap.sh installs them).
# ---------------------------------------------------------------------------
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN lcm-gen REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(Java COMPONENTS Development)

if(RPC_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
if(RPC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# rpc_add_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l] [TIMEOUT s])
# One GoogleTest executable registered as one ctest entry.
function(rpc_add_test name)
  if(NOT RPC_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main Threads::Threads)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${name} PRIVATE RPC_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # Test drivers are glue around the -O3 libraries: -O1 halves their build time.
  target_compile_options(${name} PRIVATE -O1)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "RPC_BIN_DIR=${CMAKE_BINARY_DIR}/bin;RPC_TEST_BIN_DIR=${CMAKE_BINARY_DIR}/tests")
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# rpc_add_bench(NAME SOURCES a.cpp LIBS lib1)
function(rpc_add_bench name)
  if(NOT RPC_BUILD_BENCH)
    return()
  endif()
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark Threads::Threads)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

# RPC_ONLY (developer option): a list of folders to configure, e.g.
# -DRPC_ONLY="lib/runtime;tests/runtime" to build one component while another
# is half-written. Empty (the default, and CI): everything.
set(RPC_ONLY "" CACHE STRING "Only configure these folders (developer option)")
function(rpc_selected dir out)
  if(NOT RPC_ONLY OR dir STREQUAL "tests" OR dir STREQUAL "bench" OR dir STREQUAL "tests/common")
    set(${out} TRUE PARENT_SCOPE)
  else()
    list(FIND RPC_ONLY ${dir} _i)
    if(_i GREATER -1)
      set(${out} TRUE PARENT_SCOPE)
    else()
      set(${out} FALSE PARENT_SCOPE)
    endif()
  endif()
endfunction()

# ---------------------------------------------------------------------------
# Components. Each folder owns its CMakeLists.txt; folders appear as the
# components are built, so optional ones are added only when present.
# ---------------------------------------------------------------------------
add_subdirectory(lcmtypes)
foreach(dir
    lib/config lib/schema lib/bus lib/auth lib/interface lib/runtime lib/model lib/qp lib/interp lib/planning lib/mpc lib/codec
    lib/robot lib/node lib/bridge lib/wbc lib/estimation lib/can
    lib/sim
    sim_bridge hw_bridge estimator planner controller operator_console tools/supervisor tools/pd_hold tools/scenario tools/robot_check tools/fuzz tools/log tools/live_ws tools/viz tools/foxglove
    tests bench)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt)
    rpc_selected(${dir} _sel)
    if(_sel)
      add_subdirectory(${dir})
    endif()
  endif()
endforeach()

# Code off the servo path (start-up parsing of YAML / URDF / meshes, the supervisor, operator and
# developer tools) builds at -O1, as the test drivers do: a third less compile time (the viewer's
# server, websocketpp + asio: 47 -> 31 s) and no effect on a control tick. The servo path (bus,
# schema validation, nodes, model, WBC, MPC, simulators, estimators, CAN) stays at -O3.
foreach(t rpc_config rpc_robot rpc_sim_mesh rpc_schema_json rpc_robot_report rpc_robot_check rpc_robot_new_lib
          rpc_robot_new rpc_supervisor rpc_heartbeat rpc_log rpc_live_ws rpc_viz_server rpc_viz rpc_foxglove_server
          rpc_foxglove rpc_console rpc_send)
  if(TARGET ${t})
    target_compile_options(${t} PRIVATE -O1)
  endif()
endforeach()
