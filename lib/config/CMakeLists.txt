# rpc_config: the one YAML config loader of the tree (errors name file and key path).
add_library(rpc_config STATIC src/config.cpp)
target_include_directories(rpc_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_config PUBLIC yaml-cpp Eigen3::Eigen)
