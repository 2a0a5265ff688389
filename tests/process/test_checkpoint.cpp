// Checkpoint (lib/node): what a restarted process continues from. Round trip through a second
// mapping (the restarted instance), an empty file reads as nothing, another layout starts empty,
// the write is allocation-free (it runs in the estimator's tick), and the names of two URLs differ.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>

#include "alloc_counter.hpp"
#include "rpc/node/checkpoint.hpp"
#include "rpc/runtime/clock.hpp"

namespace {

struct Rec {
  int64_t utime;
  double pos[3];
};
struct Other {
  double x[5];
};

TEST(Checkpoint, SurvivesTheWriterAndRefusesOtherLayouts) {
  const std::string name = rpc::node::checkpoint_name("test-" + std::to_string(::getpid()), "udpm://x");
  {
    rpc::node::Checkpoint<Rec> fresh(name);
    ASSERT_TRUE(fresh.enabled());
    Rec r{};
    EXPECT_FALSE(fresh.read(r, nullptr)) << "nothing written yet";
    const Rec w{1234, {0.1, -0.2, 0.7}};
    const int64_t before = rpc::runtime::wall_us();
    {
      rpc::test::AllocGuard alloc;
      fresh.write(w);
      EXPECT_EQ(alloc.count(), 0) << "write() runs in a control tick";
    }
    int64_t at = 0;
    rpc::node::Checkpoint<Rec> restarted(name);  // another instance maps the same file
    ASSERT_TRUE(restarted.read(r, &at));
    EXPECT_EQ(r.utime, 1234);
    EXPECT_EQ(r.pos[2], 0.7);
    EXPECT_GE(at, before);
    EXPECT_LE(at, rpc::runtime::wall_us());
  }
  rpc::node::Checkpoint<Other> other(name);  // another layout under the same name: empty
  Other o{};
  EXPECT_FALSE(other.read(o, nullptr));
  std::remove(("/dev/shm/rpc-" + name).c_str());
  EXPECT_NE(rpc::node::checkpoint_name("estimator", "udpm://239.255.76.67:7667?ttl=0"),
            rpc::node::checkpoint_name("estimator", "udpm://239.255.76.67:7668?ttl=0"));
}

}  // namespace
