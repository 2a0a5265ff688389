#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "alloc_counter.hpp"

TEST(AllocCounter, CountsNewAndMallocOnlyInsideGuard) {
  std::vector<int> outside(100);
  rpc::test::AllocGuard guard;
  EXPECT_EQ(guard.count(), 0u);
  auto p = std::make_unique<double[]>(10);
  EXPECT_EQ(guard.count(), 1u);
  void* volatile m = std::malloc(8);  // volatile: the call may not be elided
  EXPECT_EQ(guard.count(), 2u);
  std::free(m);
  int stack[16] = {};
  (void)stack;
  EXPECT_EQ(guard.count(), 2u);
}
