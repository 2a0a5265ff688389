// Walking end to end (lockstep, real processes through the supervisor:
// sim_bridge, planner, controller --input ground_truth, rpc_scenario; the log
// is read back with lcm::LogFile). Bounds are the issue's:
//   MuJoCo forward: repeated walk-forward carries the pelvis >= 1.5 m; after
//     every plan the pelvis is within 5 cm of the plan's final pelvis position;
//     no fall (no non-foot contact, pelvis above 0.55 m); the right hand holds
//     its torso-frame target within 1 cm while walking.
//   MuJoCo strafe: >= 0.3 m to the left, then >= 0.3 m to the right.
//   MuJoCo turn: 2 x turn-left turn the pelvis by 90 deg +- 10 deg.
//   MuJoCo in place: 20 steps with the pelvis within 5 cm of its start.
//   ODE: 10 forward steps without falling.
//   MuJoCo + KF estimator (controller on STATE): the forward walk again, same
//     bounds (skipped when the estimator binary is not built).
//   WBIC (MuJoCo + KF, in process): the 4 x walk-forward again, same bounds.
//   Continuous walking (issue 17; MuJoCo, KF, lockstep): walk-velocity [0.2, 0, 0] for 10 s then
//     walk-stop carries the pelvis 2 m +- 15 % and ends with the feet side by side (in the
//     heading frame: fore-aft offset < 2 cm, lateral gap = the planner's step width +- 2 cm);
//     [0, 0.1, 0] strafes 0.1 m/s and [0.1, 0, 0.3] turns 0.3 rad/s (+- 15 %, mean pelvis
//     velocity / yaw rate from 1 s after the command to walk-stop) on an arc of radius v / w; the velocity changed every 2 s with a 40 N x
//     0.2 s lateral push in the middle: no fall. Every request is answered with an accepted plan,
//     and the controller's DCM reference never jumps (per status interval).
#include <gtest/gtest.h>
#include <unistd.h>

#include <sys/stat.h>

#include <cmath>
#include <fstream>

#include "rpc/model/robot_system.hpp"
#include "rpc/robot/robot_description.hpp"
#include "rpc/sim/sim_robot.hpp"
#include "rpc/sim/terrain.hpp"
#include "walk_log.hpp"

using namespace rpc::test;

namespace {

constexpr double kFinalPelvisTol = 0.05;  // m
constexpr double kMinPelvisZ = 0.55;      // m

int swings(const rpc::locomotion_plan_t& p) {
  int n = 0;
  for (const auto& ph : p.phases)
    n +=
        ph.type == rpc::contact_phase_t::LEFT_SWING || ph.type == rpc::contact_phase_t::RIGHT_SWING;
  return n;
}

void expect_walked_without_falling(const WalkLog& r, int expected_plans) {
  ASSERT_TRUE(r.exited_ok()) << "scenario exit status " << r.exit_status;
  ASSERT_FALSE(r.truth.empty());
  int accepted = 0;
  for (const auto& p : r.plans) accepted += p.accepted;
  EXPECT_EQ(accepted, expected_plans) << "plans accepted (requests: " << r.requests.size() << ")";
  const FallCheck f = fall_check(r);
  EXPECT_EQ(f.max_other_contacts, 0) << "a non-foot body touched the ground";
  EXPECT_GT(f.min_base_z, kMinPelvisZ);
  int checked = 0;
  const double e = worst_final_pelvis_error(r, checked);
  EXPECT_EQ(checked, expected_plans);
  EXPECT_LT(e, kFinalPelvisTol) << "pelvis vs plan final pelvis";
  std::printf("[walk] plans %d, worst final pelvis error %.4f m, min pelvis z %.3f m\n", accepted,
              e, f.min_base_z);
}

struct HandSample {
  double t = 0.0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      ///< position in the torso frame
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< orientation in the torso frame
};

/// The right hand's pose in the torso frame (from GROUND_TRUTH's base and SENSORS' joints),
/// sampled every `every` ticks over [t0, t1].
std::vector<HandSample> hand_pose_in_torso(const WalkLog& r, double t0, double t1, int every = 1) {
  rpc::model::RobotSystem robot(
      rpc::model::Model::from_urdf(
          std::string(RPC_SOURCE_DIR) + "/config/robots/humanoid/humanoid.urdf",
          rpc::model::BaseType::kFloating),
      {"torso", "r_hand_contact"});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.nq()), v = Eigen::VectorXd::Zero(robot.nv());
  const int torso = robot.tracked_index("torso"), hand = robot.tracked_index("r_hand_contact");
  std::vector<HandSample> out;
  std::size_t k = 0;
  for (const auto& g : r.truth) {
    if (seconds(g.utime) < t0 || seconds(g.utime) > t1 || g.seq % every != 0) continue;
    while (k < r.sensors.size() && r.sensors[k].seq < g.seq) ++k;
    if (k >= r.sensors.size() || r.sensors[k].seq != g.seq) continue;
    const auto& s = r.sensors[k];
    q.head<3>() << g.base_pos[0], g.base_pos[1], g.base_pos[2];
    q.segment<4>(3) << g.base_quat[0], g.base_quat[1], g.base_quat[2], g.base_quat[3];
    for (int j = 0; j < s.num_joints; ++j) q[7 + j] = s.q[static_cast<std::size_t>(j)];
    robot.update(q, v);
    const auto& X_WT = robot.frame_pose(torso);
    const auto& X_WH = robot.frame_pose(hand);
    out.push_back({seconds(g.utime), X_WT.R.transpose() * (X_WH.p - X_WT.p), X_WT.R.transpose() * X_WH.R});
  }
  return out;
}

/// (robot time, the right hand's position in the torso frame), as hand_pose_in_torso.
std::vector<std::pair<double, Eigen::Vector3d>> hand_in_torso(const WalkLog& r, double t0, double t1, int every = 1) {
  std::vector<std::pair<double, Eigen::Vector3d>> out;
  for (const HandSample& h : hand_pose_in_torso(r, t0, t1, every)) out.emplace_back(h.t, h.p);
  return out;
}

/// Worst position error of the right hand in the torso frame against the last
/// TELEOP target, over [t0, t1].
double hand_error_in_torso(const WalkLog& r, double t0, double t1) {
  const auto& target = r.teleop.back().target;
  const Eigen::Vector3d p_target(target.pos[0], target.pos[1], target.pos[2]);
  double worst = 0.0;
  for (const auto& [t, p] : hand_in_torso(r, t0, t1)) worst = std::max(worst, (p - p_target).norm());
  return worst;
}

/// A 50 Hz TELEOP stream of a circle of radius 0.1 m (torso frame, x-z plane, period 4 s) for
/// the right hand from 2 s to 10 s, each target to be reached in one stream period (20 ms);
/// `walk`: walk-velocity [0.2, 0, 0] from 2 s, walk-stop at 10 s. Writes the script and a launch
/// (MuJoCo, KF, IHWBC) into the test's temp folder; returns that folder.
// the forearm forward, the upper arm down (shoulder at (0, -0.18, 0.26) in the torso frame, arm
// 0.25 + 0.22 + 0.1 m): every point of the circle within reach, the hand pointing forward
const Eigen::Vector3d kCircleCentre(0.30, -0.20, 0.0);
constexpr double kCircleRadius = 0.10, kCirclePeriod = 4.0, kStreamDt = 0.02;
Eigen::Vector3d circle_point(double t) {
  const double th = 2.0 * M_PI * (t - 2.0) / kCirclePeriod;
  return kCircleCentre + kCircleRadius * Eigen::Vector3d(std::cos(th), 0.0, std::sin(th));
}
std::string write_circle_launch(const std::string& name, bool walk) {
  const std::string dir = testing::TempDir() + "/circle_" + std::to_string(::getpid());
  ::mkdir(dir.c_str(), 0755);
  const std::string script = dir + "/" + name + "_script.yaml";
  {
    std::ofstream f(script);
    // lead 0.1 s: at 50 Hz, 5 targets wait in the controller's event queue (32 slots) at a time
    f << "duration: 12.0\nlead: 0.1\nmin_base_height: 0.55\nmax_other_contacts: 0\nevents:\n";
    const char* quat = "[0.70710678, 0.0, -0.70710678, 0.0]";  // R_y(-90 deg): the hand along +x
    const Eigen::Vector3d p0 = circle_point(2.0);
    f << "  - {t: 1.0, teleop: {frame: r_hand_contact, reference: torso, pos: [" << p0.x() << ", " << p0.y() << ", "
      << p0.z() << "], quat: " << quat << ", duration: 0.8}}\n";
    if (walk) f << "  - {t: 2.0, operator: walk-velocity, values: [0.2, 0.0, 0.0]}\n";
    for (int k = 1; 2.0 + k * kStreamDt <= 10.0 + 1e-9; ++k) {
      const double t = 2.0 + k * kStreamDt;
      const Eigen::Vector3d p = circle_point(t);
      char line[256];
      std::snprintf(line, sizeof line,
                    "  - {t: %.3f, teleop: {frame: r_hand_contact, reference: torso, pos: [%.6f, %.6f, %.6f], "
                    "quat: %s, duration: %.3f}}\n",
                    t - kStreamDt, p.x(), p.y(), p.z(), quat, kStreamDt);
      f << line;
    }
    if (walk) f << "  - {t: 10.0, operator: walk-stop}\n";
  }
  std::ofstream l(dir + "/" + name + ".yaml");
  l << "description: \"humanoid, MuJoCo, KF, IHWBC: a 50 Hz streamed hand circle" << (walk ? " while walking" : "")
    << "\"\nprocesses:\n"
       "  - {name: sim_bridge, exec: sim_bridge, args: [--config, config/sim/humanoid_mujoco.yaml]}\n"
       "  - {name: estimator, exec: estimator, args: [--config, config/estimator/humanoid.yaml, --mode, kf]}\n"
       "  - {name: planner, exec: planner, args: [--config, config/planner/humanoid.yaml]}\n"
       "  - {name: controller, exec: controller, args: [--config, config/controller/humanoid.yaml]}\n"
       "  - {name: scenario, exec: rpc_scenario, args: [--script, "
    << script << "], role: scenario}\n";
  return dir;
}

/// RMS of the hand's distance to the streamed circle over [3, 10] s, against the circle's point
/// at that time (the target reached at t was sent 20 ms before, to be reached in 20 ms).
double circle_rms(const WalkLog& r) {
  double sum = 0.0;
  int n = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& [t, p] : hand_in_torso(r, 3.0, 10.0, 5)) {
    sum += (p - circle_point(t)).squaredNorm();
    mean += p - circle_point(t);
    ++n;
  }
  if (n == 0) return 1e9;
  mean /= n;
  std::printf("[teleop] mean error (torso frame) %.4f %.4f %.4f m\n", mean.x(), mean.y(), mean.z());
  return std::sqrt(sum / n);
}

class WalkingMujoco : public ::testing::TestWithParam<LaunchMode> {};
class WalkingMujocoKf : public ::testing::TestWithParam<LaunchMode> {};
class WalkingOde : public ::testing::TestWithParam<LaunchMode> {};
class WalkingMujocoInProcess : public ::testing::TestWithParam<LaunchMode> {};  // (launch_mode.hpp)
class WalkingMujocoKfInProcess : public ::testing::TestWithParam<LaunchMode> {};
class WalkingTerrainKfInProcess : public ::testing::TestWithParam<std::string> {};  // [wbic_]engine
class WalkVelocityKf : public ::testing::TestWithParam<LaunchMode> {};
class WalkVelocityKfInProcess : public ::testing::TestWithParam<LaunchMode> {};

/// Continuous walks: every request accepted, no fall, the DCM reference continuous. Returns the
/// number of continuations (requests after the first).
int expect_continuous_walk(const WalkLog& r) {
  EXPECT_TRUE(r.exited_ok()) << "scenario exit status " << r.exit_status;
  EXPECT_FALSE(r.truth.empty());
  int accepted = 0;
  for (const auto& p : r.plans) accepted += p.accepted;
  EXPECT_EQ(accepted, static_cast<int>(r.requests.size())) << "every request answered with a plan";
  int continued = 0;
  for (const auto& q : r.requests) continued += q.continue_from != 0;
  const FallCheck f = fall_check(r);
  EXPECT_EQ(f.max_other_contacts, 0) << "a non-foot body touched the ground";
  EXPECT_GT(f.min_base_z, kMinPelvisZ);
  // The DCM reference of CONTROLLER_STATUS: its rate of change stays that of a walk (a splice that
  // jumped by 1 cm between two statuses 10 ms apart would read 1 m/s above it).
  double worst_rate = 0.0;
  for (std::size_t i = 1; i < r.status.size(); ++i) {
    const double dt = seconds(r.status[i].utime - r.status[i - 1].utime);
    if (dt < 1e-3) continue;
    const Eigen::Vector3d a(r.status[i - 1].dcm_des), b(r.status[i].dcm_des);
    worst_rate = std::max(worst_rate, (b - a).head<2>().norm() / dt);
  }
  std::printf("[walk-velocity] %zu requests (%d continuations), min pelvis z %.3f m, DCM reference rate max %.2f m/s\n",
              r.requests.size(), continued, f.min_base_z, worst_rate);
  EXPECT_LT(worst_rate, 1.5) << "DCM reference jumped";
  return continued;
}

/// Feet in the heading frame of the pelvis at the last sample: (fore-aft offset, lateral gap).
Eigen::Vector2d final_feet(const WalkLog& r) {
  rpc::model::RobotSystem robot(
      rpc::model::Model::from_urdf(std::string(RPC_SOURCE_DIR) + "/config/robots/humanoid/humanoid.urdf",
                                   rpc::model::BaseType::kFloating),
      {"l_foot_contact", "r_foot_contact"});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.nq()), v = Eigen::VectorXd::Zero(robot.nv());
  const auto& g = r.truth.back();
  const rpc::sensors_t* s = nullptr;
  for (const auto& m : r.sensors) {
    if (m.seq == g.seq) s = &m;
  }
  if (s == nullptr) return Eigen::Vector2d::Constant(1e9);
  q.head<3>() << g.base_pos[0], g.base_pos[1], g.base_pos[2];
  q.segment<4>(3) << g.base_quat[0], g.base_quat[1], g.base_quat[2], g.base_quat[3];
  for (int j = 0; j < s->num_joints; ++j) q[7 + j] = s->q[static_cast<std::size_t>(j)];
  robot.update(q, v);
  const Eigen::Vector3d d = robot.frame_pose(robot.tracked_index("l_foot_contact")).p -
                            robot.frame_pose(robot.tracked_index("r_foot_contact")).p;
  const double yaw = yaw_of(g.base_quat);
  return {std::cos(yaw) * d.x() + std::sin(yaw) * d.y(), -std::sin(yaw) * d.x() + std::cos(yaw) * d.y()};
}

constexpr double kStepWidth = 0.16;  // config/planner/humanoid.yaml footsteps.step_width
constexpr double kFootHalfLength = 0.08;  // config/robots/humanoid/robot.yaml feet half_length

}  // namespace

TEST_P(WalkingMujoco, ForwardWalkCarriesTheRobotAndTheHandHolds) {
  const WalkLog r = run_walk_launch("walk_forward_mujoco_gt", 71, 240.0, GetParam());
  expect_walked_without_falling(r, 4);
  ASSERT_FALSE(r.plans.empty());
  const double dx = r.truth.back().base_pos[0] - r.truth.front().base_pos[0];
  std::printf("[walk] forward distance %.3f m\n", dx);
  EXPECT_GE(dx, 1.5);
  ASSERT_FALSE(r.teleop.empty());
  const double t0 = seconds(r.plans.front().t_plan_start_utime);
  const double t1 = plan_end(r.plans.back());
  if (std::getenv("WALK_DEBUG") != nullptr) hand_error_in_torso(r, 0.0, t0);
  const double e = hand_error_in_torso(r, t0, t1);
  std::printf("[walk] hand error in the torso frame while walking %.4f m\n", e);
  // Controller tick time while walking (PROCESS_STATUS windows inside the walk).
  double p50 = 0.0, p99 = 0.0, mx = 0.0;
  for (const auto& ps : r.process) {
    if (ps.name != "controller" || seconds(ps.utime) < t0 + 4.0 || seconds(ps.utime) > t1) continue;
    p50 = std::max(p50, ps.compute_p50_us);
    p99 = std::max(p99, ps.compute_p99_us);
    mx = std::max(mx, ps.compute_max_us);
  }
  std::printf(
      "[walk] controller tick while walking: p50 %.0f us, p99 %.0f us, max %.0f us (worst 4 s "
      "window)\n",
      p50, p99, mx);
  EXPECT_LT(e, 0.01);
}

TEST_P(WalkingMujocoKf, ForwardWalkOnTheEstimatedState) {
  if (::access(bin("estimator").c_str(), X_OK) != 0) GTEST_SKIP() << "estimator not built";
  const WalkLog r = run_walk_launch("walk_forward_mujoco_kf", 76, 240.0, GetParam());
  expect_walked_without_falling(r, 4);
  ASSERT_FALSE(r.plans.empty());
  const double dx = r.truth.back().base_pos[0] - r.truth.front().base_pos[0];
  std::printf("[walk] KF forward distance %.3f m\n", dx);
  EXPECT_GE(dx, 1.5);
  ASSERT_FALSE(r.teleop.empty());
  const double e =
      hand_error_in_torso(r, seconds(r.plans.front().t_plan_start_utime), plan_end(r.plans.back()));
  std::printf("[walk] KF hand error in the torso frame while walking %.4f m\n", e);
  EXPECT_LT(e, 0.01);
}

// The same 4 x walk-forward with WBIC (issue 17: the same planner and walking states, the strict
// task hierarchy of WBIC instead of IHWBC's weights).
TEST_P(WalkingMujocoKfInProcess, WbicWalksFourTimesForward) {
  if (::access(bin("estimator").c_str(), X_OK) != 0) GTEST_SKIP() << "estimator not built";
  const WalkLog r = run_walk_launch("walk_forward_wbic_mujoco_kf", 81, 240.0, GetParam());
  expect_walked_without_falling(r, 4);
  ASSERT_FALSE(r.plans.empty());
  const double dx = r.truth.back().base_pos[0] - r.truth.front().base_pos[0];
  const double t0 = seconds(r.plans.front().t_plan_start_utime), t1 = plan_end(r.plans.back());
  const double e = hand_error_in_torso(r, t0, t1);
  double p50 = 0.0, p99 = 0.0;
  for (const auto& ps : r.process) {
    if (ps.name != "controller" || seconds(ps.utime) < t0 + 4.0 || seconds(ps.utime) > t1) continue;
    p50 = std::max(p50, ps.compute_p50_us);
    p99 = std::max(p99, ps.compute_p99_us);
  }
  std::printf("[walk] WBIC KF forward distance %.3f m, hand error in the torso frame %.4f m, controller tick "
              "p50 %.0f us p99 %.0f us (worst 4 s window)\n", dx, e, p50, p99);
  EXPECT_GE(dx, 1.5);
  EXPECT_LT(e, 0.01);
}

// Locomanipulation (issue 17): the 4 x walk-forward carrying an unmodelled 2 kg payload welded to
// the right hand (tests/walking/config/humanoid_mujoco_payload.yaml), the hand held at its
// torso-frame pose. It walks (same bounds as without the payload) and the hand's position stays
// within the 2 cm of its target in the torso frame over the whole walk, its orientation
// within 5 deg. (The unmodelled load lowers the arm's effective task gains; with the hand's kd at
// 40 the loaded arm rang at every step, 2.5-2.8 cm; see docs/walking.md.)
TEST_P(WalkingMujocoKfInProcess, CarriesAnUnmodelledTwoKilogramPayload) {
  if (::access(bin("estimator").c_str(), X_OK) != 0) GTEST_SKIP() << "estimator not built";
  const WalkLog r = run_walk_launch("payload_walk_mujoco_kf", 84, 240.0, GetParam());
  expect_walked_without_falling(r, 4);
  ASSERT_FALSE(r.plans.empty());
  const double dx = r.truth.back().base_pos[0] - r.truth.front().base_pos[0];
  const double t0 = seconds(r.plans.front().t_plan_start_utime), t1 = plan_end(r.plans.back());
  const double e = hand_error_in_torso(r, t0, t1);
  const auto& target = r.teleop.back().target;
  const Eigen::Quaterniond q_target(target.quat[0], target.quat[1], target.quat[2], target.quat[3]);
  double worst_angle = 0.0;
  for (const HandSample& h : hand_pose_in_torso(r, t0, t1)) {
    worst_angle = std::max(worst_angle, q_target.normalized().angularDistance(Eigen::Quaterniond(h.R)));
  }
  std::printf("[walk] 2 kg payload: forward %.3f m, worst hand error in the torso frame %.4f m (issue 17: < 2 cm), "
              "%.2f deg\n", dx, e, worst_angle * 180.0 / M_PI);
  EXPECT_GE(dx, 1.5);
  EXPECT_LT(e, 0.02);
  EXPECT_LT(worst_angle, 5.0 * M_PI / 180.0);
}

TEST_P(WalkingMujocoInProcess, StrafeLeftThenRight) {
  const WalkLog r = run_walk_launch("strafe_mujoco_gt", 72, 240.0, GetParam());
  expect_walked_without_falling(r, 4);
  ASSERT_GE(r.plans.size(), 4u);
  const double y0 = r.truth.front().base_pos[1];
  const double y_mid = truth_at(r, plan_end(r.plans[1])).base_pos[1];
  const double y_end = r.truth.back().base_pos[1];
  std::printf("[walk] strafe left %.3f m, right %.3f m\n", y_mid - y0, y_mid - y_end);
  EXPECT_GE(y_mid - y0, 0.3);
  EXPECT_GE(y_mid - y_end, 0.3);
}

TEST_P(WalkingMujocoInProcess, TurnNinetyDegrees) {
  const WalkLog r = run_walk_launch("turn_mujoco_gt", 73, 240.0, GetParam());
  expect_walked_without_falling(r, 2);
  const double dyaw =
      std::remainder(yaw_of(r.truth.back().base_quat) - yaw_of(r.truth.front().base_quat),
                     2.0 * M_PI) *
      180.0 / M_PI;
  std::printf("[walk] turned %.2f deg\n", dyaw);
  EXPECT_NEAR(dyaw, 90.0, 10.0);
}

TEST_P(WalkingMujocoInProcess, TwentyStepsInPlace) {
  const WalkLog r = run_walk_launch("in_place_mujoco_gt", 74, 240.0, GetParam());
  expect_walked_without_falling(r, 1);
  ASSERT_EQ(r.plans.size(), 1u);
  EXPECT_EQ(swings(r.plans[0]), 20);
  const double t0 = seconds(r.plans[0].t_plan_start_utime);
  const Eigen::Vector2d p0 = xy(truth_at(r, t0));
  double drift = 0.0;
  for (const auto& g : r.truth) {
    if (seconds(g.utime) >= t0) drift = std::max(drift, (xy(g) - p0).norm());
    if (std::getenv("WALK_DEBUG") != nullptr && g.seq % 100 == 0) {
      std::printf("t %.2f pelvis - start %.4f %.4f\n", seconds(g.utime), xy(g).x() - p0.x(),
                  xy(g).y() - p0.y());
    }
  }
  std::printf("[walk] in-place drift %.4f m\n", drift);
  EXPECT_LT(drift, 0.05);
}

TEST_P(WalkingOde, TenStepsForward) {
  const WalkLog r = run_walk_launch("walk_forward_ode_gt", 75, 300.0, GetParam());
  expect_walked_without_falling(r, 2);
  int steps = 0;
  for (const auto& p : r.plans) steps += swings(p);
  EXPECT_EQ(steps, 10);
  std::printf("[walk] ODE forward distance %.3f m\n",
              r.truth.back().base_pos[0] - r.truth.front().base_pos[0]);
}

TEST_P(WalkVelocityKf, TenSecondsAtPointTwoThenStopWithTheFeetTogether) {
  const WalkLog r = run_walk_launch("walk_velocity_mujoco_kf", 77, 240.0, GetParam());
  const int continued = expect_continuous_walk(r);
  EXPECT_GE(continued, 15) << "replanned at (about) every touchdown of the 10 s walk";
  ASSERT_FALSE(r.requests.empty());
  EXPECT_EQ(r.requests.back().command, "walk-stop");
  const double dx = r.truth.back().base_pos[0] - truth_at(r, 2.0).base_pos[0];
  const Eigen::Vector2d feet = final_feet(r);
  std::printf("[walk-velocity] 0.2 m/s x 10 s: %.3f m; final feet fore-aft %.4f m, lateral %.4f m\n", dx, feet.x(),
              feet.y());
  EXPECT_NEAR(dx, 2.0, 0.3);
  EXPECT_LT(std::abs(feet.x()), 0.02);
  EXPECT_NEAR(feet.y(), kStepWidth, 0.02);
  ASSERT_FALSE(r.status.empty());
  EXPECT_EQ(r.status.back().locomotion_state, "Balance");
}

TEST_P(WalkVelocityKfInProcess, StrafesAndTurnsAtTheCommandedVelocity) {
  const WalkLog s = run_walk_launch("walk_velocity_strafe_mujoco_kf", 78, 240.0, GetParam());
  expect_continuous_walk(s);
  // Mean velocities over 9 step periods (0.55 s: the same gait phase at both ends, so the sway
  // cancels) from one second after the command (the start's transfer and first step).
  constexpr double t0 = 3.0, t1 = t0 + 9 * 0.55;
  const double dy = truth_at(s, t1).base_pos[1] - truth_at(s, t0).base_pos[1];
  const WalkLog c = run_walk_launch("walk_velocity_curve_mujoco_kf", 79, 240.0, GetParam());
  expect_continuous_walk(c);
  const double dyaw =
      std::remainder(yaw_of(truth_at(c, t1).base_quat) - yaw_of(truth_at(c, t0).base_quat), 2.0 * M_PI);
  const double chord = (xy(truth_at(c, t1)) - xy(truth_at(c, t0))).norm();
  const double T = t1 - t0;
  std::printf("[walk-velocity] over %.2f s: strafe %.4f m/s (0.1), yaw rate %.4f rad/s (0.3), chord %.3f m\n", T,
              dy / T, dyaw / T, chord);
  EXPECT_NEAR(dy / T, 0.1, 0.015);
  EXPECT_NEAR(dyaw / T, 0.3, 0.045);
  // the chord of the arc walked: radius v / w, angle dyaw
  EXPECT_NEAR(chord, 2.0 * (0.1 / 0.3) * std::sin(0.5 * dyaw), 0.05);
}

TEST_P(WalkVelocityKfInProcess, VelocityChangedEveryTwoSecondsAndALateralPush) {
  const WalkLog r = run_walk_launch("walk_velocity_changes_mujoco_kf", 80, 240.0, GetParam());
  expect_continuous_walk(r);
  const Eigen::Vector2d feet = final_feet(r);
  std::printf("[walk-velocity] changes + 40 N push: final feet fore-aft %.4f m, lateral %.4f m\n", feet.x(), feet.y());
  EXPECT_LT(std::abs(feet.x()), 0.02);
  EXPECT_NEAR(feet.y(), kStepWidth, 0.02);
}

// Terrain (issue 17): walk-velocity 0.2 m/s over a 5 deg ramp up, a plateau, the ramp down and a
// 2 cm step up and down (tests/walking/config/humanoid_<engine>_terrain.yaml), KF-estimated, in
// MuJoCo and ODE. The walker is blind: the contacts are its terrain sensor (a late contact searches
// down, a landed foot re-bases the next plan at its height, the stance sole's tilt is the plane).
// It must cross everything without a fall and stop beyond the step, and every plan request's two
// soles must differ in height as the ground under them does, to 1.5 cm (the estimate's frame drifts
// in z, so differences: a walker planning on flat ground would be 5.2 cm off on the ramp's ends).
// Soles within half a foot of a step's edge are left out (the ground under them is two heights).
// On the ramps, the slopes the requests carry are the ramp's 5 deg to 1.5 deg. IHWBC in both
// engines, WBIC in MuJoCo.
TEST_P(WalkingTerrainKfInProcess, UpAndDownTheRampAndOverTheStep) {
  const std::string launch = "walk_terrain_" + GetParam() + "_kf";  // [wbic_]<engine>
  const std::string engine = GetParam().substr(GetParam().rfind('_') + 1);
  const auto cfg_file = std::string(RPC_SOURCE_DIR) + "/tests/walking/config/humanoid_" + engine + "_terrain.yaml";
  const auto c = rpc::config::Config::load(cfg_file);
  const rpc::sim::SimConfig scene = rpc::sim::load_sim_config(c, rpc::robot::load_robot_of(c));
  ASSERT_FALSE(scene.terrain.empty());
  const WalkLog r = run_walk_launch(launch, GetParam() == "mujoco" ? 85 : GetParam() == "ode" ? 86 : 87, 300.0,
                                    LaunchMode::kInProcess);
  expect_continuous_walk(r);
  ASSERT_FALSE(r.truth.empty());
  const double x_end = r.truth.back().base_pos[0];
  EXPECT_GT(x_end, scene.terrain.points.back().x() + 0.2) << "walked beyond the step";
  std::vector<double> edges;  // vertical steps of the profile
  for (std::size_t i = 1; i < scene.terrain.points.size(); ++i) {
    if (scene.terrain.points[i].x() == scene.terrain.points[i - 1].x()) edges.push_back(scene.terrain.points[i].x());
  }
  const auto near_edge = [&](double x) {
    for (double e : edges) {
      if (std::abs(x - e) < kFootHalfLength) return true;
    }
    return false;
  };
  double worst = 0.0;
  int compared = 0, sloped = 0, slope_checked = 0;
  double worst_slope = 0.0;
  const double ramp = 5.0 * M_PI / 180.0;
  for (const auto& q : r.requests) {
    const double xl = q.left_sole.pos[0], xr = q.right_sole.pos[0];
    if (q.continue_from == 0 || near_edge(xl) || near_edge(xr)) continue;
    const double truth = rpc::sim::terrain_height(scene.terrain, xl, q.left_sole.pos[1]) -
                         rpc::sim::terrain_height(scene.terrain, xr, q.right_sole.pos[1]);
    worst = std::max(worst, std::abs(q.left_sole.pos[2] - q.right_sole.pos[2] - truth));
    ++compared;
    const Eigen::Vector3d n(q.ground_normal);
    if (n.isZero(0.0)) continue;
    ++sloped;
    const bool up = std::min(xl, xr) > 0.5 + kFootHalfLength && std::max(xl, xr) < 1.1 - kFootHalfLength;
    const bool down = std::min(xl, xr) > 1.5 + kFootHalfLength && std::max(xl, xr) < 2.1 - kFootHalfLength;
    if (!up && !down) continue;
    ++slope_checked;
    const double pitch = std::atan2(-n.x(), n.z());  // rising towards +x is positive
    worst_slope = std::max(worst_slope, std::abs(pitch - (up ? ramp : -ramp)));
  }
  std::printf("[terrain] %s: reached x %.3f m; %d requests compared, worst sole height difference error %.4f m; "
              "%d carried a slope (%d on a ramp, worst %.2f deg off 5 deg)\n",
              GetParam().c_str(), x_end, compared, worst, sloped, slope_checked, worst_slope * 180.0 / M_PI);
  EXPECT_GE(compared, 20);
  EXPECT_LT(worst, 0.015);
  EXPECT_GE(slope_checked, 3) << "the up ramp's slope at least";
  EXPECT_LT(worst_slope, 1.5 * M_PI / 180.0);
}

// Teleop (issue 17): a 50 Hz streamed circle of 10 cm radius, tracked standing (RMS < 1 cm) and
// while walking at 0.2 m/s (RMS < 2 cm); the controller retargets from its current reference.
TEST_P(WalkingMujocoKfInProcess, StreamedHandCircleStandingAndWhileWalking) {
  if (::access(bin("estimator").c_str(), X_OK) != 0) GTEST_SKIP() << "estimator not built";
  const WalkLog s = run_walk_launch("circle_standing", 82, 240.0, GetParam(), write_circle_launch("circle_standing", false));
  ASSERT_TRUE(s.exited_ok()) << s.exit_status;
  EXPECT_GE(s.teleop.size(), 400u);
  const double rms_stand = circle_rms(s);
  const WalkLog w = run_walk_launch("circle_walking", 83, 240.0, GetParam(), write_circle_launch("circle_walking", true));
  expect_continuous_walk(w);
  const double rms_walk = circle_rms(w);
  const double dx = truth_at(w, 10.0).base_pos[0] - truth_at(w, 2.0).base_pos[0];
  std::printf("[teleop] 50 Hz circle r = 0.1 m: RMS %.4f m standing, %.4f m walking (%.2f m walked)\n", rms_stand,
              rms_walk, dx);
  EXPECT_LT(rms_stand, 0.01);
  EXPECT_LT(rms_walk, 0.02);
  EXPECT_GT(dx, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Modes, WalkingMujoco, kBothModes, mode_name);
INSTANTIATE_TEST_SUITE_P(Modes, WalkVelocityKf, kBothModes, mode_name);
INSTANTIATE_TEST_SUITE_P(Modes, WalkingMujocoKfInProcess, kInProcessOnly, mode_name);
INSTANTIATE_TEST_SUITE_P(Modes, WalkVelocityKfInProcess, kInProcessOnly, mode_name);
INSTANTIATE_TEST_SUITE_P(Modes, WalkingMujocoKf, kBothModes, mode_name);
INSTANTIATE_TEST_SUITE_P(Modes, WalkingOde, kInProcessOnly, mode_name);
INSTANTIATE_TEST_SUITE_P(Engines, WalkingTerrainKfInProcess, ::testing::Values("mujoco", "ode", "wbic_mujoco"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });
INSTANTIATE_TEST_SUITE_P(Modes, WalkingMujocoInProcess, kInProcessOnly, mode_name);  // (launch_mode.hpp)
