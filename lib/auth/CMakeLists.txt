# rpc_auth: keyed MACs (HMAC-SHA256, libsodium) on the messages that can move a robot.
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
add_library(rpc_auth STATIC src/auth.cpp)
target_include_directories(rpc_auth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_auth PUBLIC rpc_bus PRIVATE PkgConfig::SODIUM)
