// Convex-MPC trot end to end (lockstep, real processes through the supervisor: sim_bridge, the
// KF estimator (--mode kf), controller on STATE running the MPC in its tick, rpc_scenario; the
// lcm-logger log is read back). Bounds are issue 15's:
//   forward 0.5 m/s and lateral 0.3 m/s: mean heading-frame CoM velocity over 10 s within 10 %
//     of the command; turning 0.5 rad/s: mean yaw rate within 15 %; no fall (scenario: base
//     above 0.15 m, no non-foot contact);
//   a 30 N x 0.2 s lateral push while trotting at 0.5 m/s is survived;
//   mpc-stop: back to Balance, every foot down, standing still.
// MuJoCo and ODE, every case. Every case prints one [mpc] line (and the
// forward runs the MPC's build / solve split and the controller tick, docs/performance.md).
// The MPC in its own process (mpc.process, rpc_mpc; *_process launches): the humanoid walk and
// the trot forward, same bounds, printed as "rpc_mpc" next to the in-controller lines.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "mpc_log.hpp"
#include "rpc/model/robot_system.hpp"
#include "rpc/robot/robot_description.hpp"

using namespace rpc::test;

namespace {

constexpr double kMeasureFrom = 5.0, kMeasureTo = 15.0;  // [s] 10 s of steady trotting

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())));
  return v[i];
}

void expect_ran(const MpcLog& r, double duration) {
  ASSERT_TRUE(r.exited_ok()) << "scenario exit status " << r.exit_status << " (4: fell)";
  ASSERT_FALSE(r.truth.empty());
  ASSERT_GT(seconds(r.truth.back().utime), duration - 0.1)
      << "the lcm-logger log ends early (an overloaded machine: the logger fell behind)";
  ASSERT_FALSE(r.mpc_plans.empty()) << "no MPC_PLAN";
  int failed = 0;
  for (const auto& p : r.mpc_plans) failed += p.status != 0;
  EXPECT_EQ(failed, 0) << "MPC solves that failed out of " << r.mpc_plans.size();
  bool trotted = false;
  for (const auto& s : r.status) trotted = trotted || s.locomotion_state == "MPCLocomotion";
  EXPECT_TRUE(trotted) << "never in MPCLocomotion";
}

/// After mpc-stop (at t_stop): Balance, four feet down, standing still over the last 0.5 s.
void expect_stood(const MpcLog& r, double t_stop) {
  ASSERT_FALSE(r.status.empty());
  const auto& last = r.status.back();
  EXPECT_EQ(last.locomotion_state, "Balance") << "after mpc-stop";
  for (int c = 0; c < last.num_feet; ++c) EXPECT_TRUE(last.contact[static_cast<std::size_t>(c)]) << "foot " << c;
  const double t_end = seconds(r.truth.back().utime);
  const MeanVelocity m = mean_velocity(r, t_end - 0.5, t_end);
  double vmax = 0.0;
  for (const auto& g : r.truth) {
    if (seconds(g.utime) >= t_end - 0.5) vmax = std::max(vmax, std::hypot(g.com_vel[0], g.com_vel[1]));
  }
  double t_balance = -1.0;
  for (const auto& s : r.status) {
    if (seconds(s.utime) > t_stop && s.locomotion_state == "Balance") {
      t_balance = seconds(s.utime);
      break;
    }
  }
  std::printf("[mpc] stop at %.1f s -> Balance at %.2f s, last 0.5 s: mean |v| %.3f m/s, max %.3f m/s\n", t_stop,
              t_balance, std::hypot(m.vx, m.vy), vmax);
  EXPECT_GT(t_balance, t_stop);
  EXPECT_LT(vmax, 0.05);
}

/// Mean of CONTROLLER_STATUS's measured velocity (the controller's, from the estimated state).
Eigen::Vector3d status_velocity(const MpcLog& r, double t0, double t1) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& s : r.status) {
    if (seconds(s.utime) < t0 || seconds(s.utime) > t1) continue;
    m += Eigen::Vector3d(s.mpc_velocity_measured[0], s.mpc_velocity_measured[1], s.mpc_velocity_measured[2]);
    ++n;
  }
  return n > 0 ? Eigen::Vector3d(m / n) : m;
}

void report_timing(const MpcLog& r, const char* what) {
  std::vector<double> build, solve, total;
  for (const auto& p : r.mpc_plans) {
    const double t = seconds(p.utime);
    if (t < kMeasureFrom || t > kMeasureTo) continue;
    build.push_back(p.build_time_us);
    solve.push_back(p.solve_time_us);
    total.push_back(p.build_time_us + p.solve_time_us);
  }
  double p50 = 0.0, p99 = 0.0, mx = 0.0;
  for (const auto& ps : r.process) {
    if (ps.name != "controller" || seconds(ps.utime) < kMeasureFrom + 2.5 || seconds(ps.utime) > kMeasureTo) continue;
    p50 = std::max(p50, ps.compute_p50_us);
    p99 = std::max(p99, ps.compute_p99_us);
    mx = std::max(mx, ps.compute_max_us);
  }
  std::printf(
      "[mpc] %s MPC (%zu updates while walking): build p50 %.1f us p99 %.1f us, solve p50 %.1f us p99 %.1f us, "
      "build+solve p50 %.1f us p99 %.1f us\n",
      what, total.size(), percentile(build, 0.5), percentile(build, 0.99), percentile(solve, 0.5),
      percentile(solve, 0.99), percentile(total, 0.5), percentile(total, 0.99));
  double b50 = 0.0, b99 = 0.0;
  for (const auto& ps : r.process) {
    if (ps.name != "controller" || seconds(ps.utime) < 1.2 || seconds(ps.utime) > 1.95) continue;
    b50 = std::max(b50, ps.compute_p50_us);
    b99 = std::max(b99, ps.compute_p99_us);
  }
  std::printf("[mpc] %s controller tick while walking (worst PROCESS_STATUS window): p50 %.0f us, p99 %.0f us, "
              "max %.0f us; before mpc-start (stand-up, balance): p50 %.0f us, p99 %.0f us\n",
              what, p50, p99, mx, b50, b99);
}

/// The MPC in its own process (mpc.process): every MPC_PLAN is rpc_mpc's answer to a request, the
/// ids in order, none missed (the controller reported no timeout). (Gaps in the logged ids are
/// the lcm-logger's lost fragments in multi-process runs, MPC_PLAN being 3 datagrams: printed.)
void expect_remote(const MpcLog& r, const char* what) {
  ASSERT_FALSE(r.mpc_plans.empty());
  int32_t prev = 0;
  int gaps = 0, own = 0, disorder = 0;
  for (const auto& p : r.mpc_plans) {
    if (p.request_id <= 0) ++own;
    if (prev > 0 && p.request_id > prev + 1) ++gaps;
    if (prev > 0 && p.request_id <= prev) ++disorder;
    prev = p.request_id;
  }
  EXPECT_EQ(own, 0) << "MPC_PLANs not from rpc_mpc (the controller must not publish its own)";
  EXPECT_EQ(disorder, 0) << "MPC_REQUESTs not answered in order";
  if (gaps > 0) std::printf("[mpc] %s: %d gaps in the logged plan ids (logger)\n", what, gaps);
  int misses = 0;
  for (const auto& ps : r.process) {
    if (ps.name == "controller" && std::string(ps.last_error).find("MPC_PLAN") != std::string::npos) ++misses;
  }
  EXPECT_EQ(misses, 0) << "the controller reported a missed MPC_PLAN";
  double b50 = 0.0, b99 = 0.0;
  for (const auto& ps : r.process) {
    if (ps.name != "rpc_mpc" || seconds(ps.utime) < kMeasureFrom) continue;
    b50 = std::max(b50, ps.compute_p50_us);
    b99 = std::max(b99, ps.compute_p99_us);
  }
  std::printf("[mpc] %s rpc_mpc: %zu plans for requests 1..%d; its handler (LocomotionMpc::update + MPC_PLAN fill) "
              "worst window p50 %.0f us, p99 %.0f us\n",
              what, r.mpc_plans.size(), prev, b50, b99);
}

class MpcTrotMujoco : public ::testing::TestWithParam<LaunchMode> {};
class MpcTrotOde : public ::testing::TestWithParam<LaunchMode> {};
class MpcTrotMujocoInProcess : public ::testing::TestWithParam<LaunchMode> {};  // (launch_mode.hpp)

void forward(const char* launch, int salt, const char* what, LaunchMode mode, bool remote = false) {
  const MpcLog r = run_mpc_launch(launch, salt, 600.0, mode);
  expect_ran(r, 17.5);
  const MeanVelocity m = mean_velocity(r, kMeasureFrom, kMeasureTo);
  std::printf("[mpc] %s forward 0.5 m/s: mean vx %.3f m/s, vy %.3f m/s, yaw rate %.3f rad/s, min base z %.3f m, "
              "max tilt %.3f rad\n",
              what, m.vx, m.vy, m.yaw_rate, m.min_base_z, m.max_tilt);
  const Eigen::Vector3d e = status_velocity(r, kMeasureFrom, kMeasureTo);
  std::printf("[mpc] %s CONTROLLER_STATUS measured (estimated state): vx %.3f m/s, vy %.3f m/s, yaw rate %.3f rad/s\n",
              what, e.x(), e.y(), e.z());
  EXPECT_NEAR(m.vx, 0.5, 0.05);
  EXPECT_NEAR(m.vy, 0.0, 0.05);
  report_timing(r, what);
  if (remote) expect_remote(r, what);
  expect_stood(r, 15.0);
}

void lateral(const char* launch, int salt, const char* what, LaunchMode mode) {
  const MpcLog r = run_mpc_launch(launch, salt, 600.0, mode);
  expect_ran(r, 17.5);
  const MeanVelocity m = mean_velocity(r, kMeasureFrom, kMeasureTo);
  std::printf("[mpc] %s lateral 0.3 m/s: mean vx %.3f m/s, vy %.3f m/s, yaw rate %.3f rad/s, max tilt %.3f rad\n",
              what, m.vx, m.vy, m.yaw_rate, m.max_tilt);
  EXPECT_NEAR(m.vy, 0.3, 0.03);
  EXPECT_NEAR(m.vx, 0.0, 0.05);
  expect_stood(r, 15.0);
}

void turn(const char* launch, int salt, const char* what, LaunchMode mode) {
  const MpcLog r = run_mpc_launch(launch, salt, 600.0, mode);
  expect_ran(r, 17.5);
  const MeanVelocity m = mean_velocity(r, kMeasureFrom, kMeasureTo);
  std::printf("[mpc] %s turn 0.5 rad/s: mean yaw rate %.3f rad/s, vx %.3f m/s, vy %.3f m/s, max tilt %.3f rad\n",
              what, m.yaw_rate, m.vx, m.vy, m.max_tilt);
  EXPECT_NEAR(m.yaw_rate, 0.5, 0.075);
  expect_stood(r, 15.0);
}

void push(const char* launch, int salt, const char* what, LaunchMode mode) {
  const MpcLog r = run_mpc_launch(launch, salt, 600.0, mode);
  expect_ran(r, 14.0);
  // lateral velocity and tilt after the push at 8 s
  double vy_max = 0.0, tilt_max = 0.0;
  for (const auto& g : r.truth) {
    const double t = seconds(g.utime);
    if (t < 8.0 || t > 10.0) continue;
    const double yaw = yaw_of(g.base_quat);
    vy_max = std::max(vy_max, std::abs(-std::sin(yaw) * g.com_vel[0] + std::cos(yaw) * g.com_vel[1]));
    const Eigen::Quaterniond Q(g.base_quat[0], g.base_quat[1], g.base_quat[2], g.base_quat[3]);
    tilt_max = std::max(tilt_max, std::acos(std::min(1.0, (Q * Eigen::Vector3d::UnitZ()).z())));
  }
  const MeanVelocity after = mean_velocity(r, 10.0, 12.0);
  std::printf("[mpc] %s 30 N x 0.2 s push at 8 s: max |vy| %.3f m/s, max tilt %.3f rad; 10-12 s mean vx %.3f m/s, "
              "vy %.3f m/s\n",
              what, vy_max, tilt_max, after.vx, after.vy);
  EXPECT_NEAR(after.vx, 0.5, 0.1) << "back to the commanded trot";
  expect_stood(r, 12.0);
}

// Humanoid (IHWBC, 6-D sole wrenches, biped_walk): 0.3 m/s forward, measured over [5, 11] s,
// then [0.2, 0, 0.4] from 11 s to 15 s (a 90 deg left turn), mpc-stop, Balance.
class MpcHumanoid : public ::testing::TestWithParam<LaunchMode> {};
class MpcHumanoidInProcess : public ::testing::TestWithParam<LaunchMode> {};

void humanoid_walk(const char* launch, int salt, const char* what, LaunchMode mode, bool remote = false) {
  const MpcLog r = run_mpc_launch(launch, salt, 1200.0, mode);
  expect_ran(r, 18.0);
  const MeanVelocity f = mean_velocity(r, 5.0, 11.0);
  const MeanVelocity t = mean_velocity(r, 12.0, 15.0);
  const MeanVelocity all = mean_velocity(r, 11.0, 17.0);
  const double turn_deg = all.yaw_rate * 6.0 * 180.0 / M_PI;
  double x0 = 0.0, x1 = 0.0;
  for (const auto& g : r.truth) {
    if (seconds(g.utime) <= 3.0) x0 = g.base_pos[0];
    if (seconds(g.utime) <= 11.0) x1 = g.base_pos[0];
  }
  std::printf("[mpc] %s humanoid forward 0.3 m/s: mean vx %.3f m/s, vy %.3f m/s, yaw rate %.3f rad/s, "
              "x 3 -> 11 s %.3f m, min base z %.3f m, max tilt %.3f rad\n",
              what, f.vx, f.vy, f.yaw_rate, x1 - x0, f.min_base_z, f.max_tilt);
  std::printf("[mpc] %s humanoid turn [0.2, 0, 0.4]: mean yaw rate %.3f rad/s, vx %.3f m/s over [12, 15] s; "
              "heading change 11 -> 17 s %.1f deg, max tilt %.3f rad\n",
              what, t.yaw_rate, t.vx, turn_deg, all.max_tilt);
  EXPECT_NEAR(f.vx, 0.3, 0.045);
  EXPECT_NEAR(f.vy, 0.0, 0.03) << "lateral drift (10 % of the forward command; -0.081 m/s in MuJoCo with the "
                                  "Raibert footholds and the base's angular velocity: docs/mpc.md)";
  EXPECT_NEAR(t.yaw_rate, 0.4, 0.06);
  EXPECT_NEAR(turn_deg, 90.0, 13.5);
  report_timing(r, what);
  if (remote) expect_remote(r, what);
  expect_stood(r, 15.0);
}

// VI-MPC against fixed inertia in closed loop (issue 15): walk 0.3 m/s, turn 0.5 rad/s, both arms
// swinging out and back (posture-arms_out / -arms_down: shoulder roll 0.15 <-> 1.5 rad in 0.6 s,
// I_zz about doubles), tests/mpc_e2e/scripts/humanoid_arms_turn.yaml. Errors of the truth over
// [5.5, 11] s against the command.
struct ArmsTurnErrors {
  double avg_yaw_rate = 0.0;  // RMS error of the whole body's average yaw rate, (I_g^-1 k_G)_z
  double yaw_rate = 0.0, roll = 0.0, pitch = 0.0, height = 0.0, velocity = 0.0;  // RMS
  double mean_yaw_rate = 0.0, mean_vx = 0.0, mean_vy = 0.0, max_tilt = 0.0;
  int failed = 0;
};

ArmsTurnErrors arms_turn(const char* launch, int salt) {
  constexpr double kFrom = 5.5, kTo = 11.0, kVx = 0.3, kYawRate = 0.5;
  const MpcLog r = run_mpc_launch(launch, salt, 600.0, LaunchMode::kInProcess);
  ArmsTurnErrors e;
  expect_ran(r, 14.0);
  if (::testing::Test::HasFatalFailure()) return e;
  double z_mean = 0.0;
  int n = 0;
  for (const auto& g : r.truth) {
    const double t = seconds(g.utime);
    if (t < kFrom || t > kTo) continue;
    z_mean += g.com_pos[2];
    ++n;
  }
  z_mean /= std::max(n, 1);
  // The whole body's average angular velocity from the true base state and the measured joints.
  const rpc::robot::RobotDescription robot = rpc::robot::load_robot("humanoid");
  rpc::model::RobotSystem rs{rpc::model::Model(*robot.model)};
  Eigen::VectorXd q(rs.model().nq()), v(rs.model().nv());
  std::size_t k = 0;
  for (const auto& g : r.truth) {
    const double t = seconds(g.utime);
    if (t < kFrom || t > kTo) continue;
    while (k < r.sensors.size() && r.sensors[k].seq < g.seq) ++k;
    if (k == r.sensors.size() || r.sensors[k].seq != g.seq) {
      ADD_FAILURE() << "no SENSORS of seq " << g.seq;
      return e;
    }
    const Eigen::Quaterniond Q(g.base_quat[0], g.base_quat[1], g.base_quat[2], g.base_quat[3]);
    const int nj = r.sensors[k].num_joints;
    q << Eigen::Vector3d(g.base_pos[0], g.base_pos[1], g.base_pos[2]), Q.w(), Q.x(), Q.y(), Q.z(),
        Eigen::Map<const Eigen::VectorXd>(r.sensors[k].q.data(), nj);
    v << Eigen::Vector3d(g.base_lin_vel[0], g.base_lin_vel[1], g.base_lin_vel[2]),
        Q.conjugate() * Eigen::Vector3d(g.base_ang_vel[0], g.base_ang_vel[1], g.base_ang_vel[2]),
        Eigen::Map<const Eigen::VectorXd>(r.sensors[k].qd.data(), nj);
    rs.update(q, v);
    const Eigen::Vector3d w_avg =
        rs.centroidal_inertia().bottomRightCorner<3, 3>().ldlt().solve(rs.centroidal_momentum().tail<3>());
    e.avg_yaw_rate += std::pow(w_avg.z() - kYawRate, 2);
    const double yaw = yaw_of(g.base_quat);
    // roll / pitch of the base in its heading frame
    const Eigen::Matrix3d R_H = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()) * Q.toRotationMatrix();
    const double roll = std::atan2(R_H(2, 1), R_H(2, 2)), pitch = -std::asin(std::clamp(R_H(2, 0), -1.0, 1.0));
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double vx = c * g.com_vel[0] + s * g.com_vel[1], vy = -s * g.com_vel[0] + c * g.com_vel[1];
    e.yaw_rate += std::pow(g.base_ang_vel[2] - kYawRate, 2);
    e.roll += roll * roll;
    e.pitch += pitch * pitch;
    e.height += std::pow(g.com_pos[2] - z_mean, 2);
    e.velocity += std::pow(vx - kVx, 2) + vy * vy;
    e.mean_yaw_rate += g.base_ang_vel[2];
    e.mean_vx += vx;
    e.mean_vy += vy;
  }
  for (double* x : {&e.avg_yaw_rate, &e.yaw_rate, &e.roll, &e.pitch, &e.height, &e.velocity}) {
    *x = std::sqrt(*x / std::max(n, 1));
  }
  for (double* x : {&e.mean_yaw_rate, &e.mean_vx, &e.mean_vy}) *x /= std::max(n, 1);
  e.max_tilt = mean_velocity(r, kFrom, kTo).max_tilt;
  for (const auto& p : r.mpc_plans) e.failed += p.status != 0;
  expect_stood(r, 11.5);
  return e;
}

}  // namespace

TEST_P(MpcHumanoid, MuJoCoWalksPointThreeMetresPerSecondAndTurnsNinetyDegrees) {
  humanoid_walk("humanoid_walk_mujoco_kf", 931, "MuJoCo", GetParam());
}
TEST_P(MpcHumanoidInProcess, OdeWalksPointThreeMetresPerSecondAndTurnsNinetyDegrees) {
  humanoid_walk("humanoid_walk_ode_kf", 932, "ODE", GetParam());
}
// MuJoCo in both launch modes (the same numbers); ODE in process only (suite time).
// The MPC in its own process (rpc_mpc; the controller's request from the previous tick's state,
// the tick held until the plan): the same bounds as in the controller.
TEST_P(MpcHumanoid, MuJoCoMpcProcessWalksPointThreeMetresPerSecondAndTurnsNinetyDegrees) {
  const char* what = GetParam() == LaunchMode::kInProcess ? "MuJoCo rpc_mpc (in process)" : "MuJoCo rpc_mpc";
  humanoid_walk("humanoid_walk_mujoco_kf_process", 941, what, GetParam(), true);
}
TEST_P(MpcHumanoidInProcess, OdeMpcProcessWalksPointThreeMetresPerSecondAndTurnsNinetyDegrees) {
  const char* what = GetParam() == LaunchMode::kInProcess ? "ODE rpc_mpc (in process)" : "ODE rpc_mpc";
  humanoid_walk("humanoid_walk_ode_kf_process", 944, what, GetParam(), true);
}

// mpc.process with no rpc_mpc running (real processes, real LCM): every MPC request times out
// (plan_timeout of wall time, the previous forces), max_misses in a row stop the MPC locomotion
// (feet down, Balance), the velocity command at 3 s is refused, the robot stands throughout.
TEST_P(MpcHumanoid, MuJoCoMpcProcessMissingStopsIntoBalance) {
  const MpcLog r = run_mpc_launch("humanoid_mpc_process_missing_mujoco", 943, 600.0, GetParam());
  ASSERT_TRUE(r.exited_ok()) << "scenario exit status " << r.exit_status << " (4: fell)";
  EXPECT_TRUE(r.mpc_plans.empty()) << "nobody answers, and the controller publishes no MPC_PLAN of its own";
  bool walked = false, lost = false;
  double t_mpc = -1.0, t_balance = -1.0;
  for (const auto& s : r.status) {
    if (s.locomotion_state == "MPCLocomotion" && !walked) {
      walked = true;
      t_mpc = seconds(s.utime);
    }
    if (walked && s.locomotion_state == "Balance" && t_balance < 0.0) t_balance = seconds(s.utime);
  }
  int misses = 0;
  for (const auto& ps : r.process) {
    if (ps.name != "controller") continue;
    if (std::string(ps.last_error).find("rpc_mpc lost") != std::string::npos) lost = true;
    if (std::string(ps.last_error).find("no MPC_PLAN") != std::string::npos) ++misses;
  }
  bool refused = false;
  for (const auto& s : r.status) {
    if (s.last_operator_command == "mpc-velocity" && !s.last_operator_accepted) refused = true;
  }
  double min_z = 1e9;
  for (const auto& g : r.truth) min_z = std::min(min_z, g.base_pos[2]);
  std::printf("[mpc] no rpc_mpc: MPCLocomotion at %.2f s, back in Balance at %.2f s, min base z %.3f m, "
              "velocity command refused: %s\n",
              t_mpc, t_balance, min_z, refused ? "yes" : "no");
  EXPECT_TRUE(walked);
  EXPECT_GT(t_balance, t_mpc) << "mpc-stop after the misses: back to Balance";
  EXPECT_LT(t_balance, 3.0) << "within max_misses MPC ticks + the stop's settle time";
  EXPECT_TRUE(lost) << "PROCESS_STATUS names the lost MPC process";
  EXPECT_GT(misses, 0) << "the misses are reported";
  EXPECT_TRUE(refused) << "no walking without the MPC";
  EXPECT_EQ(r.status.back().locomotion_state, "Balance");
}
INSTANTIATE_TEST_SUITE_P(Modes, MpcHumanoid, kBothModes, mode_name);
INSTANTIATE_TEST_SUITE_P(Modes, MpcHumanoidInProcess, kInProcessOnly, mode_name);

void vi_against_fixed_inertia(const std::string& engine, const char* what, int salt) {
  const ArmsTurnErrors nominal = arms_turn(("humanoid_arms_turn_" + engine + "_nominal").c_str(), salt);
  const ArmsTurnErrors vi = arms_turn(("humanoid_arms_turn_" + engine + "_predicted").c_str(), salt + 1);
  std::printf("[mpc] VI-MPC closed loop (%s, KF), RMS over [5.5, 11] s: | inertia | average yaw-rate error "
              "[rad/s] | base yaw-rate error [rad/s] | mean base yaw rate | roll [rad] | pitch [rad] | CoM height "
              "[m] | velocity error [m/s] | mean vx, vy [m/s] | max tilt [rad] | failed solves |\n",
              what);
  const std::pair<const char*, const ArmsTurnErrors*> rows[] = {{"nominal", &nominal}, {"predicted (VI-MPC)", &vi}};
  for (const auto& [name, e] : rows) {
    std::printf("[mpc] | %s | %.4f | %.4f | %.3f | %.4f | %.4f | %.4f | %.4f | %.3f, %.3f | %.3f | %d |\n", name,
                e->avg_yaw_rate, e->yaw_rate, e->mean_yaw_rate, e->roll, e->pitch, e->height, e->velocity,
                e->mean_vx, e->mean_vy, e->max_tilt, e->failed);
  }
  for (const auto& [name, e] : rows) {
    EXPECT_EQ(e->failed, 0) << name;
    EXPECT_NEAR(e->mean_yaw_rate, 0.5, 0.075) << name << ": the turn (15 %)";
    EXPECT_NEAR(e->mean_vx, 0.3, 0.045) << name << ": forward (15 %)";
    EXPECT_NEAR(e->mean_vy, 0.0, 0.1) << name;
    EXPECT_LT(e->max_tilt, 0.1) << name;
  }
  // The VI-MPC's claim: the whole body's turn (its average angular velocity, what the single
  // rigid body models) and its velocity are tracked at least as well when the MPC knows the
  // arms' inertia ahead.
  EXPECT_LE(vi.avg_yaw_rate, nominal.avg_yaw_rate);
  EXPECT_LE(vi.velocity, nominal.velocity);
}

// VI-MPC with the MPC in its own process: the predicted joints travel in MPC_REQUEST (27 x 13),
// rpc_mpc's InertiaPredictor uses them; the same bounds as above, next to the in-controller run.
TEST(ViMpcClosedLoop, MuJoCoMpcProcessArmsSwingingWhileTurning) {
  // (the in-controller run of the same manoeuvre is ViMpcClosedLoop.MuJoCoArmsSwingingWhileTurning's)
  const ArmsTurnErrors remote = arms_turn("humanoid_arms_turn_mujoco_predicted_process", 945);
  const std::pair<const char*, const ArmsTurnErrors*> rows[] = {{"predicted, rpc_mpc", &remote}};
  for (const auto& [name, e] : rows) {
    std::printf("[mpc] VI-MPC (MuJoCo, KF) | %s | avg yaw-rate err %.4f | base yaw-rate err %.4f | mean yaw rate %.3f | "
                "velocity err %.4f | mean vx, vy %.3f, %.3f | max tilt %.3f | failed %d |\n",
                name, e->avg_yaw_rate, e->yaw_rate, e->mean_yaw_rate, e->velocity, e->mean_vx, e->mean_vy, e->max_tilt,
                e->failed);
    EXPECT_EQ(e->failed, 0) << name;
    EXPECT_NEAR(e->mean_yaw_rate, 0.5, 0.075) << name << ": the turn (15 %)";
    EXPECT_NEAR(e->mean_vx, 0.3, 0.045) << name << ": forward (15 %)";
    EXPECT_NEAR(e->mean_vy, 0.0, 0.1) << name;
    EXPECT_LT(e->max_tilt, 0.1) << name;
  }
}
TEST(ViMpcClosedLoop, MuJoCoArmsSwingingWhileTurning) { vi_against_fixed_inertia("mujoco", "MuJoCo", 951); }
TEST(ViMpcClosedLoop, OdeArmsSwingingWhileTurning) { vi_against_fixed_inertia("ode", "ODE", 953); }

TEST_P(MpcTrotMujoco, ForwardHalfAMetrePerSecondThenStop) {
  forward("trot_forward_mujoco_kf", 921, "MuJoCo", GetParam());
}
TEST_P(MpcTrotMujoco, MpcProcessForwardHalfAMetrePerSecondThenStop) {
  const char* what = GetParam() == LaunchMode::kInProcess ? "MuJoCo rpc_mpc (in process)" : "MuJoCo rpc_mpc";
  forward("trot_forward_mujoco_kf_process", 942, what, GetParam(), true);
}
TEST_P(MpcTrotMujocoInProcess, LateralPointThreeMetresPerSecond) { lateral("trot_lateral_mujoco_kf", 922, "MuJoCo", GetParam()); }
TEST_P(MpcTrotMujocoInProcess, TurningHalfARadianPerSecond) { turn("trot_turn_mujoco_kf", 923, "MuJoCo", GetParam()); }
TEST_P(MpcTrotMujoco, SurvivesALateralPushWhileTrotting) { push("trot_push_mujoco_kf", 924, "MuJoCo", GetParam()); }
TEST_P(MpcTrotOde, LateralPointThreeMetresPerSecond) { lateral("trot_lateral_ode_kf", 926, "ODE", GetParam()); }
TEST_P(MpcTrotOde, TurningHalfARadianPerSecond) { turn("trot_turn_ode_kf", 927, "ODE", GetParam()); }
TEST_P(MpcTrotOde, SurvivesALateralPushWhileTrotting) { push("trot_push_ode_kf", 928, "ODE", GetParam()); }

TEST_P(MpcTrotOde, ForwardHalfAMetrePerSecondThenStop) {
  forward("trot_forward_ode_kf", 925, "ODE", GetParam());
}

INSTANTIATE_TEST_SUITE_P(Modes, MpcTrotMujoco, kBothModes, mode_name);
INSTANTIATE_TEST_SUITE_P(Modes, MpcTrotOde, kInProcessOnly, mode_name);
INSTANTIATE_TEST_SUITE_P(Modes, MpcTrotMujocoInProcess, kInProcessOnly, mode_name);  // (launch_mode.hpp)
