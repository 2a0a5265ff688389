# Shared test utilities (not a test area of its own).
add_library(rpc_test_alloc_counter STATIC alloc_counter.cpp)
target_include_directories(rpc_test_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# A self-test proves the counter sees allocations at all.
rpc_add_test(test_alloc_counter SOURCES test_alloc_counter.cpp LIBS rpc_test_alloc_counter)
