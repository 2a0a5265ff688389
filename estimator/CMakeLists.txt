# estimator: the EstimatorNode (SENSORS -> STATE) and its process.
add_library(rpc_estimator_node STATIC src/estimator_node.cpp)
target_include_directories(rpc_estimator_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rpc_estimator_node PUBLIC rpc_estimation rpc_node rpc_codec)

add_executable(estimator src/estimator_main.cpp)
target_link_libraries(estimator PRIVATE rpc_estimator_node)
