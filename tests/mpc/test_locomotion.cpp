// LocomotionMpc in closed loop with a simulated single rigid body (srbd_sim.hpp), foot
// placement, swing trajectories and contact events.
#include <gtest/gtest.h>

#include <cmath>

#include "mpc_fixtures.hpp"
#include "rpc/mpc/locomotion_mpc.hpp"
#include "srbd_sim.hpp"

namespace rpc::mpc {
namespace {

LocomotionMpcConfig quadruped_locomotion(const test::RobotFixture& robot) {
  LocomotionMpcConfig c;
  c.mpc = test::quadruped_mpc_config(robot);
  c.height = robot.com.z();
  c.hip_H = robot.hip_B;
  c.foot_placement.height = robot.com.z();
  c.foot_placement.k_velocity = 0.03;
  c.foot_placement.k_centrifugal = 0.5;
  c.foot_placement.max_reach = 0.15;
  return c;
}

SwingConfig quadruped_swing() {
  SwingConfig s;
  s.apex_height = 0.06;
  return s;
}

struct Tracking {
  Eigen::Vector2d v_H = Eigen::Vector2d::Zero();  // mean heading-frame velocity
  double yaw_rate = 0.0;                          // mean yaw rate
  double max_tilt = 0.0;                          // max |roll|, |pitch|
  double max_height_error = 0.0;
};

// Trots from standing, commands ramp up over 0.5 s; statistics over the last second.
Tracking run_quadruped(const std::string& gait_name, const VelocityCommand& cmd, double duration,
                       int* failed = nullptr) {
  const test::RobotFixture robot = test::quadruped();
  LocomotionMpcConfig cfg = quadruped_locomotion(robot);
  LocomotionMpc loco(cfg, GaitTable::stand(4));
  const Eigen::Matrix3d I_B = robot.body_inertia;
  test::SrbdPlant plant(robot.mass, [I_B](double) { return I_B; });
  plant.set_state(Eigen::Vector3d::Zero(), robot.com, Eigen::Vector3d::Zero(),
                  Eigen::Vector3d::Zero(), 0.0);
  test::PlantFeet feet(robot.foot, quadruped_swing());
  loco.reset(0.0);
  const double t_walk = 0.3;
  test::ClosedLoop loop{plant, feet, loco, [&](double t) {
                          const double s = std::min(1.0, std::max(0.0, (t - t_walk) / 0.5));
                          return VelocityCommand{s * cmd.vx, s * cmd.vy, s * cmd.yaw_rate};
                        }};
  loop.run(0.0, t_walk, nullptr);
  loco.set_gait(GaitTable::quadruped(gait_name, 0.3));
  Tracking out;
  double yaw_start = 0.0, t_start = t_walk + duration - 1.0;
  Eigen::Vector2d v_sum = Eigen::Vector2d::Zero();
  int samples = 0;
  double yaw_prev = plant.rpy().z(), yaw_unwrapped = 0.0;
  loop.run(t_walk, duration, [&](double t) {
    const Eigen::Vector3d rpy = plant.rpy();
    yaw_unwrapped += std::remainder(rpy.z() - yaw_prev, 2.0 * M_PI);
    yaw_prev = rpy.z();
    if (std::abs(t - t_start) < 5e-4) yaw_start = yaw_unwrapped;
    if (t < t_start) return;
    v_sum += (rotation_z(rpy.z()).transpose() * plant.v()).head<2>();
    ++samples;
    out.max_tilt = std::max({out.max_tilt, std::abs(rpy.x()), std::abs(rpy.y())});
    out.max_height_error = std::max(out.max_height_error, std::abs(plant.p().z() - cfg.height));
  });
  out.v_H = v_sum / samples;
  out.yaw_rate = (yaw_unwrapped - yaw_start) / 1.0;
  if (failed) *failed = loop.failed_solves;
  return out;
}

TEST(LocomotionClosedLoop, QuadrupedTrotTracksHalfAMetrePerSecond) {
  int failed = -1;
  const Tracking r = run_quadruped("trot", VelocityCommand{0.5, 0.0, 0.0}, 3.0, &failed);
  std::printf(
      "trot 0.5 m/s: v_H = (%.3f, %.3f) m/s, yaw rate %.3f rad/s, tilt %.3f rad, "
      "height error %.3f m\n",
      r.v_H.x(), r.v_H.y(), r.yaw_rate, r.max_tilt, r.max_height_error);
  EXPECT_EQ(failed, 0);
  EXPECT_NEAR(r.v_H.x(), 0.5, 0.05);
  EXPECT_NEAR(r.v_H.y(), 0.0, 0.05);
  EXPECT_NEAR(r.yaw_rate, 0.0, 0.05);
  EXPECT_LT(r.max_tilt, 0.1);
  EXPECT_LT(r.max_height_error, 0.03);
}

TEST(LocomotionClosedLoop, QuadrupedTrotTracksAYawRateWhileWalking) {
  int failed = -1;
  const Tracking r = run_quadruped("trot", VelocityCommand{0.5, 0.0, 0.8}, 3.0, &failed);
  std::printf(
      "trot 0.5 m/s + 0.8 rad/s: v_H = (%.3f, %.3f) m/s, yaw rate %.3f rad/s, tilt "
      "%.3f rad, height error %.3f m\n",
      r.v_H.x(), r.v_H.y(), r.yaw_rate, r.max_tilt, r.max_height_error);
  EXPECT_EQ(failed, 0);
  EXPECT_NEAR(r.v_H.x(), 0.5, 0.05);
  EXPECT_NEAR(r.yaw_rate, 0.8, 0.08);
  EXPECT_LT(r.max_tilt, 0.1);
  EXPECT_LT(r.max_height_error, 0.03);
}

TEST(LocomotionClosedLoop, QuadrupedWalkAndBoundStayUpright) {
  for (const char* gait : {"walk", "bound"}) {
    int failed = -1;
    const Tracking r = run_quadruped(gait, VelocityCommand{0.3, 0.0, 0.0}, 3.0, &failed);
    std::printf(
        "%s 0.3 m/s: v_H = (%.3f, %.3f) m/s, yaw rate %.3f rad/s, tilt %.3f rad, "
        "height error %.3f m\n",
        gait, r.v_H.x(), r.v_H.y(), r.yaw_rate, r.max_tilt, r.max_height_error);
    EXPECT_EQ(failed, 0) << gait;
    EXPECT_NEAR(r.v_H.x(), 0.3, 0.05) << gait;
    EXPECT_LT(r.max_tilt, 0.2) << gait;
    EXPECT_LT(r.max_height_error, 0.05) << gait;
  }
}

}  // namespace
}  // namespace rpc::mpc
