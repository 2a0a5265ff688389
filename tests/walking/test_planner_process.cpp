// The planner process over real udpm LCM: a valid PLAN_REQUEST is answered with
// an accepted LOCOMOTION_PLAN carrying the same request_id; a request it cannot
// satisfy (stance feet 0.8 m apart) is answered with accepted = false and the
// reason, which also appears in the planner's PROCESS_STATUS last_error.
#include <gtest/gtest.h>

#include "../runtime/test_helpers.hpp"
#include "rpc/locomotion_plan_t.hpp"
#include "rpc/plan_request_t.hpp"
#include "rpc/process_status_t.hpp"
#include "rpc/runtime/clock.hpp"
#include "../common/lcm_test_node.hpp"

namespace {

rpc::plan_request_t request(int id, double left_y) {
  rpc::plan_request_t r{};
  r.utime = 1000000;
  r.request_id = id;
  r.command = "walk-forward";
  r.left_sole.pos[1] = left_y;
  r.right_sole.pos[1] = -0.09;
  r.com_pos[2] = r.dcm[2] = 0.69;
  r.base_pos[2] = 0.75;
  r.left_sole.quat[0] = r.right_sole.quat[0] = r.base_quat[0] = 1.0;
  r.t_plan_start_utime = r.utime + 50000;
  return r;
}

}  // namespace

TEST(PlannerProcess, AnswersAndRejectsWithAReason) {
  const std::string url = rpc::test::unique_udpm_url(77);
  const pid_t pid = rpc::test::spawn({rpc::test::bin("planner"), "--config",
                                      std::string(RPC_SOURCE_DIR) + "/config/planner/humanoid.yaml",
                                      "--lcm", url, "--name", "planner"});
  ASSERT_GT(pid, 0);
  rpc::test::LcmNode node(url);
  std::vector<rpc::locomotion_plan_t> plans;
  std::string last_error;
  bool running = false;
  node.subscribe<rpc::locomotion_plan_t>(
      "LOCOMOTION_PLAN",
      [&](const rpc::locomotion_plan_t& p, const rpc::test::RxInfo&) { plans.push_back(p); });
  node.subscribe<rpc::process_status_t>(
      "PROCESS_STATUS", [&](const rpc::process_status_t& s, const rpc::test::RxInfo&) {
        if (s.name != "planner") return;
        running = true;
        last_error = s.last_error;
      });
  auto spin_until = [&](auto done, double seconds) {
    const int64_t end = rpc::runtime::mono_us() + static_cast<int64_t>(seconds * 1e6);
    while (!done() && rpc::runtime::mono_us() < end) node.handle_timeout(10);
    return done();
  };
  ASSERT_TRUE(spin_until([&] { return running; }, 10.0)) << "no PROCESS_STATUS from the planner";
  node.publish("PLAN_REQUEST", request(1, 0.09));
  ASSERT_TRUE(spin_until([&] { return plans.size() >= 1; }, 5.0));
  EXPECT_EQ(plans[0].request_id, 1);
  EXPECT_TRUE(plans[0].accepted) << plans[0].reason;
  EXPECT_EQ(plans[0].num_footsteps, 5);
  node.publish("PLAN_REQUEST", request(2, 0.8));
  ASSERT_TRUE(spin_until([&] { return plans.size() >= 2; }, 5.0));
  EXPECT_EQ(plans[1].request_id, 2);
  EXPECT_FALSE(plans[1].accepted);
  EXPECT_NE(plans[1].reason.find("apart"), std::string::npos) << plans[1].reason;
  EXPECT_TRUE(
      spin_until([&] { return last_error.find("request 2 rejected") != std::string::npos; }, 5.0))
      << "PROCESS_STATUS last_error: " << last_error;
  rpc::test::kill_and_reap(pid);
}
