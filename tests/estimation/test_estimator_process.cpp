// End-to-end through real processes (supervisor, lockstep, real udpm LCM): the
// humanoid stands under rpc_pd_hold --input STATE (kp 2000, kd 10) driven by the
// KF estimator, and is pushed at the pelvis three times; a simple and a cheater
// estimator run beside it on STATE_SIMPLE / STATE_CHEATER. The lcm-logger log is
// read back and every estimate is compared with GROUND_TRUTH of the same seq:
//   orientation error (max over the run)                 < 1 deg
//   base velocity RMS error (3-D, over the run)          < 0.05 m/s
//   horizontal position drift, max_k |e_xy(k) - e_xy(0)|  < 2 cm over the 10 s run
// (e = estimated - true base position), for MuJoCo and ODE, without and with the
// sensor noise of tests/estimation/config/*_noise.yaml.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <limits>
#include <map>

#include "../runtime/test_helpers.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/process_status_t.hpp"
#include "../common/lcm_test_node.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/state_t.hpp"
#include "rpc/wrench_disturbance_t.hpp"

namespace {

const std::string kRoot = RPC_SOURCE_DIR;
constexpr int64_t kTicks = 10000;  // 10 s of robot time

struct Errors {
  int samples = 0;
  double max_ori_deg = 0.0;
  double vel_rms = 0.0;
  double max_drift_xy = 0.0;
  double max_true_speed = 0.0;
  int nan = 0;
};

// Runs the launch file; pushes the pelvis at fixed ticks from this process.
int run_scenario(const std::string& launch, const std::string& log, int salt,
                 const std::string& body, double scale) {
  const std::string url = rpc::test::unique_udpm_url(salt);
  const pid_t sup =
      rpc::test::spawn({rpc::test::bin("rpc_supervisor"), "up", launch, "--launch-dir",
                        kRoot + "/tests/estimation/launch", "--lcm", url, "--log", log});
  if (sup <= 0) return -1;
  rpc::test::LcmNode node(url);
  const std::map<int64_t, Eigen::Vector3d> pushes = {
      {2000, {60.0, 0.0, 0.0}}, {4500, {0.0, -60.0, 0.0}}, {7000, {-50.0, 40.0, 0.0}}};
  int64_t sent_up_to = 0;
  node.subscribe<rpc::sensors_t>("SENSORS",
                                 [&](const rpc::sensors_t& s, const rpc::test::RxInfo&) {
                                   for (const auto& [seq, f] : pushes) {
                                     if (seq <= sent_up_to || s.seq < seq) continue;
                                     rpc::wrench_disturbance_t d{};
                                     d.utime = s.utime;
                                     d.seq = s.seq;
                                     d.body = body;
                                     for (int k = 0; k < 3; ++k) d.force[k] = scale * f[k];
                                     d.duration = 0.1;
                                     node.publish("DISTURBANCE", d);
                                     sent_up_to = seq;
                                   }
                                 });
  const int64_t deadline = rpc::runtime::mono_us() + 150000000;
  int status = -1;
  while (rpc::runtime::mono_us() < deadline) {
    node.handle_timeout(10);
    int st = 0;
    if (::waitpid(sup, &st, WNOHANG) == sup) {
      status = st;
      break;
    }
  }
  if (status == -1) rpc::test::kill_and_reap(sup);
  return status;
}

template <class Msg>
void decode_into(const lcm::LogEvent* ev, std::map<int64_t, Msg>& out) {
  Msg m;
  if (m.decode(ev->data, 0, ev->datalen) == ev->datalen) out.emplace(m.seq, m);
}

Errors compare(const std::map<int64_t, rpc::state_t>& est,
               const std::map<int64_t, rpc::ground_truth_t>& gt) {
  Errors e;
  double v2 = 0.0;
  bool have0 = false;
  Eigen::Vector2d e0 = Eigen::Vector2d::Zero();
  for (const auto& [seq, s] : est) {
    auto it = gt.find(seq);
    if (it == gt.end()) continue;
    const auto& g = it->second;
    bool finite = true;
    for (double x :
         {s.base_pos[0], s.base_pos[1], s.base_pos[2], s.base_lin_vel[0], s.base_lin_vel[1],
          s.base_lin_vel[2], s.base_quat[0], s.dcm[0], s.dcm[1], s.dcm[2]}) {
      finite = finite && std::isfinite(x);
    }
    if (!finite) {
      ++e.nan;
      continue;
    }
    const Eigen::Quaterniond qe(s.base_quat[0], s.base_quat[1], s.base_quat[2], s.base_quat[3]);
    const Eigen::Quaterniond qt(g.base_quat[0], g.base_quat[1], g.base_quat[2], g.base_quat[3]);
    e.max_ori_deg = std::max(e.max_ori_deg, qe.angularDistance(qt) * 180.0 / M_PI);
    const Eigen::Vector3d ve(s.base_lin_vel[0], s.base_lin_vel[1], s.base_lin_vel[2]);
    const Eigen::Vector3d vt(g.base_lin_vel[0], g.base_lin_vel[1], g.base_lin_vel[2]);
    v2 += (ve - vt).squaredNorm();
    e.max_true_speed = std::max(e.max_true_speed, vt.norm());
    const Eigen::Vector2d exy(s.base_pos[0] - g.base_pos[0], s.base_pos[1] - g.base_pos[1]);
    if (!have0) {
      e0 = exy;
      have0 = true;
    }
    e.max_drift_xy = std::max(e.max_drift_xy, (exy - e0).norm());
    ++e.samples;
  }
  if (e.samples > 0) e.vel_rms = std::sqrt(v2 / e.samples);
  return e;
}

struct RunResult {
  int status = -1;
  Errors kf, simple, cheater;
};

RunResult run_and_compare(const std::string& launch, int salt, const std::string& body = "pelvis",
                          double scale = 1.0) {
  RunResult r;
  const std::string log =
      testing::TempDir() + "/" + launch + "_" + std::to_string(::getpid()) + ".lcm";
  r.status = run_scenario(launch, log, salt, body, scale);
  std::map<int64_t, rpc::ground_truth_t> gt;
  std::map<int64_t, rpc::state_t> kf, simple, cheater;
  std::map<std::string, rpc::process_status_t> last_status;
  {
    lcm::LogFile file(log, "r");
    EXPECT_TRUE(file.good()) << log;
    while (const lcm::LogEvent* ev = file.readNextEvent()) {
      if (ev->channel == "GROUND_TRUTH") decode_into(ev, gt);
      if (ev->channel == "STATE") decode_into(ev, kf);
      if (ev->channel == "STATE_SIMPLE") decode_into(ev, simple);
      if (ev->channel == "STATE_CHEATER") decode_into(ev, cheater);
      if (ev->channel == "PROCESS_STATUS") {
        rpc::process_status_t st{};
        if (st.decode(ev->data, 0, ev->datalen) == ev->datalen &&
            st.name.rfind("estimator", 0) == 0) {
          last_status[st.name] = st;
        }
      }
    }
  }
  std::remove(log.c_str());
  for (const auto& [name, st] : last_status) {
    std::printf(
        "[%s] PROCESS_STATUS %-17s ticks %6lld  compute p50 %.1f us  p99 %.1f us  max %.1f us\n",
        launch.c_str(), name.c_str(), static_cast<long long>(st.ticks), st.compute_p50_us,
        st.compute_p99_us, st.compute_max_us);
  }
  r.kf = compare(kf, gt);
  r.simple = compare(simple, gt);
  r.cheater = compare(cheater, gt);
  for (const auto& [name, e] : {std::pair<const char*, const Errors&>{"kf", r.kf},
                                {"simple", r.simple},
                                {"cheater", r.cheater}}) {
    std::printf(
        "[%s] %-8s samples %5d  orientation max %.4f deg  velocity RMS %.4f m/s  xy drift max %.4f "
        "m  "
        "(true speed max %.3f m/s)\n",
        launch.c_str(), name, e.samples, e.max_ori_deg, e.vel_rms, e.max_drift_xy,
        e.max_true_speed);
  }
  return r;
}

// min_fraction: the KF is in the lockstep chain (pd_hold fails on any STATE gap, checked above),
// so only the logger, the observer, can lose its samples; the side estimators are not, and under
// load the multicast receive buffer of a side process can overflow (it then sees a longer dt).
// A lockstep run goes as fast as the host allows: with two CPU hogs beside it the logger (nice
// -10) still lost up to 8 % of the pairs. The fraction only guards that the bounds were checked
// over most of the run.
void expect_bounds(const Errors& e, const char* what, double min_fraction) {
  EXPECT_GE(e.samples, min_fraction * kTicks)
      << what << ": too few STATE samples matched GROUND_TRUTH";
  EXPECT_EQ(e.nan, 0) << what;
  EXPECT_LT(e.max_ori_deg, 1.0) << what;
  EXPECT_LT(e.vel_rms, 0.05) << what;
  EXPECT_LT(e.max_drift_xy, 0.02) << what;
}

void check_result(const std::string& launch, const RunResult& r, bool with_cheater) {
  SCOPED_TRACE(launch);
  ASSERT_TRUE(WIFEXITED(r.status) && WEXITSTATUS(r.status) == 0)
      << launch << ": the run failed or pd_hold saw a STATE gap (status " << r.status << ")";
  EXPECT_GT(r.kf.max_true_speed, 0.05) << "the pushes must make the robot move";
  expect_bounds(r.kf, "kf", 0.6);
  expect_bounds(r.simple, "simple", 0.6);
  if (!with_cheater) return;  // the noisy runs leave the cheater out (one LCM socket less)
  // Cheater: pose/twist are ground truth by construction.
  EXPECT_GE(r.cheater.samples, 0.6 * kTicks);
  EXPECT_LT(r.cheater.max_ori_deg, 1e-6);
  EXPECT_LT(r.cheater.vel_rms, 1e-9);
}

void check_engine(const std::string& engine, int salt) {
  const std::string clean = "est_humanoid_" + engine, noisy = "est_humanoid_" + engine + "_noise";
  check_result(clean, run_and_compare(clean, salt), true);
  check_result(noisy, run_and_compare(noisy, salt + 1), false);
}

}  // namespace

TEST(EstimatorProcess, HumanoidMujocoStandingPushedWithAndWithoutSensorNoise) {
  check_engine("mujoco", 61);
}
TEST(EstimatorProcess, HumanoidOdeStandingPushedWithAndWithoutSensorNoise) {
  check_engine("ode", 63);
}
// Point feet: the quadruped (kp 60, kd 1) pushed at the trunk with a quarter of the force.
TEST(EstimatorProcess, QuadrupedMujocoStandingPushed) {
  check_result("est_quadruped_mujoco", run_and_compare("est_quadruped_mujoco", 65, "trunk", 0.25),
               false);
}

// The estimator process alone on its own port, fed by this test: a NaN sample and a
// stale one produce no STATE, are counted in STATE.rejected_inputs and in
// PROCESS_STATUS.messages_rejected.
TEST(EstimatorProcess, RejectsNanAndStaleSensorsOverLcm) {
  const std::string url = rpc::test::unique_udpm_url(66);
  const pid_t est = rpc::test::spawn({rpc::test::bin("estimator"), "--config",
                                      kRoot + "/config/estimator/humanoid.yaml", "--lcm", url,
                                      "--name", "est_under_test"});
  ASSERT_GT(est, 0);
  rpc::test::LcmNode node(url);
  std::map<int64_t, rpc::state_t> states;
  node.subscribe<rpc::state_t>(
      "STATE", [&](const rpc::state_t& s, const rpc::test::RxInfo&) { states[s.seq] = s; });
  auto& status = node.subscribe_latest<rpc::process_status_t>("PROCESS_STATUS");
  const int64_t ready_deadline = rpc::runtime::mono_us() + 10000000;
  while (!status.has() && rpc::runtime::mono_us() < ready_deadline) node.handle_timeout(20);
  ASSERT_TRUE(status.has()) << "estimator did not start";
  rpc::sensors_t s{};
  s.num_joints = 27;
  s.q.assign(27, 0.0);
  s.qd.assign(27, 0.0);
  s.tau.assign(27, 0.0);
  s.imu_quat[0] = 1.0;
  s.imu_accel[2] = 9.81;
  s.num_feet = 2;
  s.foot_wrench.assign(2, std::vector<double>{0, 0, 200, 0, 0, 0});
  auto send = [&](int64_t seq, int64_t utime, bool nan) {
    rpc::sensors_t m = s;
    m.seq = seq;
    m.utime = utime;
    if (nan) m.qd[4] = std::numeric_limits<double>::quiet_NaN();
    node.publish("SENSORS", m);
    const int64_t until = rpc::runtime::mono_us() + 100000;
    while (rpc::runtime::mono_us() < until) node.handle_timeout(10);
  };
  send(1, 1000, false);
  send(2, 2000, true);  // NaN
  send(3, 3000, false);
  send(2, 4000, false);  // seq backwards
  send(4, 3000, false);  // utime backwards
  send(5, 5000, false);
  const int64_t deadline = rpc::runtime::mono_us() + 3000000;
  while ((!status.has() || status.get().messages_rejected < 3) &&
         rpc::runtime::mono_us() < deadline) {
    node.handle_timeout(20);
  }
  ::kill(est, SIGTERM);
  const int st = rpc::test::wait_for(est, 10.0);
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << "estimator must stop cleanly on SIGTERM";
  EXPECT_EQ(states.count(1), 1u);
  EXPECT_EQ(states.count(2), 0u) << "a NaN sample must not produce STATE";
  EXPECT_EQ(states.count(3), 1u);
  EXPECT_EQ(states.count(4), 0u) << "a stale sample must not produce STATE";
  ASSERT_EQ(states.count(5), 1u);
  EXPECT_EQ(states[5].rejected_inputs, 3);
  EXPECT_EQ(states[3].rejected_inputs, 1);
  for (const auto& [seq, m] : states) {
    for (double x : {m.base_pos[0], m.base_pos[1], m.base_pos[2], m.base_lin_vel[0], m.dcm[0]}) {
      EXPECT_TRUE(std::isfinite(x)) << "seq " << seq;
    }
  }
  ASSERT_TRUE(status.has());
  EXPECT_EQ(status.get().name, "est_under_test");
  EXPECT_EQ(status.get().messages_rejected, 3);
}

// A typo in the config: start-up fails (exit 1, the error names file:key) before anything runs.
TEST(EstimatorProcess, ConfigTypoFailsAtStartUp) {
  const std::string url = rpc::test::unique_udpm_url(67);
  const std::string bad = testing::TempDir() + "/est_bad_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(bad) << "mode: kf\nurdf: config/robots/humanoid/humanoid.urdf\nimu_frame: imu\n"
                        "foot_frames: [l_foot_contact, r_foot_contact]\nfoot_type: surface\n"
                        "contact: {force_on: 60, force_of: 20}\n";
  const pid_t b = rpc::test::spawn({rpc::test::bin("estimator"), "--config", bad, "--lcm", url});
  const int bs = rpc::test::wait_for(b, 10.0);
  EXPECT_TRUE(WIFEXITED(bs) && WEXITSTATUS(bs) == 1) << "status " << bs;
  std::remove(bad.c_str());
}
