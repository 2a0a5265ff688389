// Fault campaign, the bus (issue 14): the humanoid balancing in MuJoCo in real time
// (tests/faults/launch/humanoid_rt_fuzz.yaml, no restart policy: a crash fails the run) while
// rpc_fuzz, a stray publisher with a socket of its own, sends
//   - 10^6 hostile datagrams at 20 000/s on every channel of the run (replays, truncations,
//     flipped bytes, bad array counts, NaN/Inf, wrong fingerprints, random bodies, bad headers,
//     garbage fragments, junk) plus the smallest valid OPERATOR / GAINS / TELEOP / PLAN_REQUEST /
//     LOCOMOTION_PLAN messages mutated the same way (ESTOP and DISTURBANCE are left out: any
//     e-stop stops the robot by design, and a push is a push);
//   - a junk flood (bad headers, garbage fragments, non-LCM bytes) at 20 000/s for 60 s.
// Asserted: no process crashed or was restarted, the humanoid never fell (base height within 2 cm
// of before, only the feet on the ground), the bridge never left normal (no hold, no damping
// tick), and the processes counted what they refused (stray sources, malformed, not LCM).
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdio>
#include <cstdlib>

#include "fault_run.hpp"
#include "rpc/process_status_t.hpp"

namespace {

using rpc::test::RobotWatch;
using rpc::test::Supervised;

const std::string kLaunchDir = std::string(RPC_SOURCE_DIR) + "/tests/faults/launch";

struct Campaign {
  const char* name;
  std::vector<std::string> fuzz_args;
};

std::string campaign_name(const ::testing::TestParamInfo<Campaign>& i) { return i.param.name; }

class BalancingUnderAttack : public ::testing::TestWithParam<Campaign> {};

TEST_P(BalancingUnderAttack, NoCrashNoFallNoDamping) {
  // The servo path may run SCHED_FIFO here (the suite's default RPC_NO_REALTIME=1 exists for the
  // lcm-logger of the lockstep tests; this run has no logger).
  ::setenv("RPC_NO_REALTIME", "0", 1);
  const std::string url = rpc::test::unique_udpm_url(800 + static_cast<int>(GetParam().name[0]));
  RobotWatch robot(url);
  std::map<std::string, rpc::process_status_t> status;
  robot.node.subscribe<rpc::process_status_t>("PROCESS_STATUS", [&](const rpc::process_status_t& s,
                                                                    const rpc::test::RxInfo&) { status[s.name] = s; });
  Supervised sup = rpc::test::start_launch(kLaunchDir, "humanoid_rt_fuzz", url);
  ASSERT_TRUE(robot.spin_until([&] { return robot.state == "Balance" && robot.utime > 3000000; }, 60.0))
      << "never balanced\n" << sup.output();
  const double z_before = robot.mean_base_z(0.5);
  robot.reset_counts();
  std::vector<std::string> fuzz{rpc::test::bin("rpc_fuzz"), "--lcm", url};
  fuzz.insert(fuzz.end(), GetParam().fuzz_args.begin(), GetParam().fuzz_args.end());
  const pid_t fuzzer = rpc::test::spawn(fuzz);
  int fuzz_status = -1;
  robot.spin_until([&] { return ::waitpid(fuzzer, &fuzz_status, WNOHANG) == fuzzer; }, 200.0);
  status.clear();  // (the fuzzer mutated PROCESS_STATUS too: keep only what the processes send now)
  robot.spin_for(1.0);
  const double z_after = robot.mean_base_z(0.5);
  const std::string out = sup.output();
  long long stray = 0, malformed = 0, not_lcm = 0;
  for (const auto& [name, s] : status) {
    for (int i = 0; i < s.num_rejections; ++i) {
      const auto& r = s.rejection_reason[static_cast<std::size_t>(i)];
      const long long n = s.rejection_count[static_cast<std::size_t>(i)];
      if (r == "stray-source") stray += n;
      if (r == "malformed" || r == "wrong-type") malformed += n;
      if (r == "not-lcm" || r == "bad-fragment") not_lcm += n;
    }
    std::printf("[faults] %-12s rejected %lld (", name.c_str(), static_cast<long long>(s.messages_rejected));
    for (int i = 0; i < s.num_rejections; ++i) {
      std::printf("%s%s %s %lld", i ? ", " : "", s.rejection_channel[static_cast<std::size_t>(i)].c_str(),
                  s.rejection_reason[static_cast<std::size_t>(i)].c_str(),
                  static_cast<long long>(s.rejection_count[static_cast<std::size_t>(i)]));
    }
    std::printf("); deadline misses %lld, tick p99 %.0f us\n", static_cast<long long>(s.deadline_misses),
                s.compute_p99_us);
  }
  std::printf("[faults] %s: base %.4f -> %.4f m (min %.4f), bridge ticks normal %lld hold %lld damping %lld; "
              "counted: stray %lld, malformed/wrong type %lld, not LCM/bad fragment %lld\n",
              GetParam().name, z_before, z_after, robot.min_base_z,
              static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_NORMAL]),
              static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_HOLD]),
              static_cast<long long>(robot.mode_ticks[+rpc::sensors_t::MODE_DAMPING]), stray, malformed, not_lcm);
  ASSERT_TRUE(WIFEXITED(fuzz_status) && WEXITSTATUS(fuzz_status) == 0) << "the fuzzer did not send everything";
  EXPECT_TRUE(rpc::test::wait_for(sup.pid, 0.0) == -1) << "the supervisor is still running\n" << out;
  EXPECT_EQ(out.find("unexpectedly"), std::string::npos) << out;
  EXPECT_EQ(out.find("restarted "), std::string::npos) << out;
  EXPECT_EQ(out.find("is hung"), std::string::npos) << out;
  EXPECT_EQ(robot.mode_ticks[+rpc::sensors_t::MODE_DAMPING], 0);
  EXPECT_EQ(robot.mode_ticks[+rpc::sensors_t::MODE_HOLD], 0);
  EXPECT_GT(robot.mode_ticks[+rpc::sensors_t::MODE_NORMAL], 10000);
  EXPECT_NEAR(z_after, z_before, 0.02);
  EXPECT_GT(robot.min_base_z, z_before - 0.02) << "never fell, not even for a moment";
  EXPECT_EQ(robot.other_contacts, 0);
  EXPECT_GT(not_lcm, 0) << "junk reached the processes and was counted";
  ::kill(sup.pid, SIGINT);
  EXPECT_NE(rpc::test::wait_for(sup.pid, 20.0), -1);
}

INSTANTIATE_TEST_SUITE_P(
    Faults, BalancingUnderAttack,
    ::testing::Values(Campaign{"Fuzz1M", {"--channels", "all", "--record", "1", "--count", "1000000", "--rate", "20000",
                                          "--seed", "14",
                                          "--zero", "OPERATOR:operator_command_t,GAINS:task_gains_t,TELEOP:teleop_target_t,"
                                                    "PLAN_REQUEST:plan_request_t,LOCOMOTION_PLAN:locomotion_plan_t"}},
                      Campaign{"JunkFlood60s", {"--only", "junk", "--duration", "60", "--rate", "20000", "--seed", "15"}}),
    campaign_name);

}  // namespace
