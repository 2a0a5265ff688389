// LocomotionMpc in closed loop with a simulated single rigid body (srbd_sim.hpp), foot
// placement, swing trajectories and contact events.
#include <gtest/gtest.h>

#include <cmath>

#include "mpc_fixtures.hpp"
#include "rpc/mpc/locomotion_mpc.hpp"
#include "srbd_sim.hpp"

namespace rpc::mpc {
namespace {

struct Tracking {
  Eigen::Vector2d v_H = Eigen::Vector2d::Zero();  // mean heading-frame velocity
  double yaw_rate = 0.0;                          // mean yaw rate
  double max_tilt = 0.0;                          // max |roll|, |pitch|
  double max_height_error = 0.0;
  int failed = 0;
};

// Stands 0.3 s, then walks with `gait_name`; the command ramps up over 0.5 s; statistics
// over the last second of `duration`.
Tracking run_quadruped(const std::string& gait_name, const VelocityCommand& cmd, double duration) {
  const test::RobotFixture robot = test::quadruped();
  const LocomotionMpcConfig cfg = test::quadruped_locomotion_config(robot);
  SwingConfig swing;
  swing.apex_height = 0.06;
  test::StandingRig rig(robot, cfg, GaitTable::stand(4), swing);
  const double t_walk = 0.3;
  test::ClosedLoop loop{rig.plant, rig.feet, rig.loco, [&](double t) {
                          const double s = std::min(1.0, std::max(0.0, (t - t_walk) / 0.5));
                          return VelocityCommand{s * cmd.vx, s * cmd.vy, s * cmd.yaw_rate};
                        }};
  loop.run(0.0, t_walk, nullptr);
  rig.loco.set_gait(GaitTable::quadruped(gait_name, 0.3));
  Tracking out;
  const double t_start = t_walk + duration - 1.0;
  double yaw_start = 0.0, yaw_prev = rig.plant.rpy().z(), yaw_unwrapped = 0.0;
  int samples = 0;
  loop.run(t_walk, duration, [&](double t) {
    const Eigen::Vector3d rpy = rig.plant.rpy();
    yaw_unwrapped += std::remainder(rpy.z() - yaw_prev, 2.0 * M_PI);
    yaw_prev = rpy.z();
    if (std::abs(t - t_start) < 5e-4) yaw_start = yaw_unwrapped;
    if (t < t_start) return;
    out.v_H += (rotation_z(rpy.z()).transpose() * rig.plant.v()).head<2>();
    ++samples;
    out.max_tilt = std::max({out.max_tilt, std::abs(rpy.x()), std::abs(rpy.y())});
    out.max_height_error = std::max(out.max_height_error, std::abs(rig.plant.p().z() - cfg.height));
  });
  out.v_H /= samples;
  out.yaw_rate = yaw_unwrapped - yaw_start;  // over 1 s
  out.failed = loop.failed_solves;
  std::printf(
      "%s (%.1f m/s, %.1f rad/s): v_H = (%.3f, %.3f) m/s, yaw rate %.3f rad/s, tilt "
      "%.3f rad, height error %.3f m\n",
      gait_name.c_str(), cmd.vx, cmd.yaw_rate, out.v_H.x(), out.v_H.y(), out.yaw_rate, out.max_tilt,
      out.max_height_error);
  return out;
}

// Velocity within 10 % of the command (0.05 m/s at 0.5), yaw rate within 10 % (0.05 rad/s
// when zero), upright and at height.
void expect_tracks(const std::string& gait, const VelocityCommand& cmd, double max_tilt,
                   double max_height_error) {
  const Tracking r = run_quadruped(gait, cmd, 3.0);
  EXPECT_EQ(r.failed, 0) << gait;
  EXPECT_NEAR(r.v_H.x(), cmd.vx, std::max(0.05, 0.1 * cmd.vx)) << gait;
  EXPECT_NEAR(r.v_H.y(), cmd.vy, 0.05) << gait;
  EXPECT_NEAR(r.yaw_rate, cmd.yaw_rate, std::max(0.05, 0.1 * cmd.yaw_rate)) << gait;
  EXPECT_LT(r.max_tilt, max_tilt) << gait;
  EXPECT_LT(r.max_height_error, max_height_error) << gait;
}

TEST(LocomotionClosedLoop, QuadrupedTrotTracksHalfAMetrePerSecond) {
  expect_tracks("trot", VelocityCommand{0.5, 0.0, 0.0}, 0.1, 0.03);
}

TEST(LocomotionClosedLoop, QuadrupedTrotTracksAYawRateWhileWalking) {
  expect_tracks("trot", VelocityCommand{0.5, 0.0, 0.8}, 0.1, 0.03);
}

TEST(LocomotionClosedLoop, QuadrupedWalkAndBoundStayUpright) {
  expect_tracks("walk", VelocityCommand{0.3, 0.0, 0.0}, 0.2, 0.05);
  expect_tracks("bound", VelocityCommand{0.3, 0.0, 0.0}, 0.2, 0.05);
}

}  // namespace
}  // namespace rpc::mpc
