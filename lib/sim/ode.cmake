# rpc_sim_ode: the ODE 0.16 (double precision) PhysicsBackend (see
# include/rpc/sim/ode_backend.hpp and docs/sim_ode.md). Included from lib/sim/CMakeLists.txt.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
# Debian's ode.pc carries no -DdDOUBLE; <ode/precision.h> defaults to dDOUBLE
# and ode.pc declares precision=dDOUBLE. Check it here, and a static_assert on
# sizeof(dReal) in the sources catches any mismatch at compile time.
pkg_get_variable(ODE_PRECISION ode precision)
if(NOT ODE_PRECISION STREQUAL "dDOUBLE")
  message(FATAL_ERROR "rpc_sim_ode needs a double-precision ODE (ode.pc precision=${ODE_PRECISION})")
endif()

add_library(rpc_sim_ode STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ode_backend.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ode_backend_build.cpp)
target_include_directories(rpc_sim_ode PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_sim_ode PUBLIC rpc_model Eigen3::Eigen PRIVATE PkgConfig::ODE urdfdom::urdfdom_model rpc_sim_mesh)
