// Real-time proof: the MPC tick (ConvexMpc::update, LocomotionMpc::update with fixed and
// variable inertia, and the swing / contact-event helpers) performs no heap allocation.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "mpc_fixtures.hpp"
#include "rpc/mpc/contact_event.hpp"
#include "rpc/mpc/convex_mpc.hpp"
#include "rpc/mpc/inertia_predictor.hpp"
#include "rpc/mpc/locomotion_mpc.hpp"
#include "rpc/mpc/swing_trajectory.hpp"

namespace rpc::mpc {
namespace {

LocomotionMpcConfig locomotion_config(const test::RobotFixture& robot, bool humanoid,
                                      FootholdRule rule = FootholdRule::kRaibert) {
  LocomotionMpcConfig c;
  c.mpc = humanoid ? test::humanoid_mpc_config(robot) : test::quadruped_mpc_config(robot);
  c.height = robot.com.z();
  c.hip_H = robot.hip_B;
  c.foot_placement.height = robot.com.z();
  c.foot_placement.rule = rule;
  return c;
}

// Ticks through a gait cycle with moving state and changing measured contacts (early and
// late touchdowns included); returns the allocations counted inside the ticks.
std::size_t allocations_of_ticks(const test::RobotFixture& robot, bool humanoid, bool vi,
                                 FootholdRule rule = FootholdRule::kRaibert) {
  const LocomotionMpcConfig cfg = locomotion_config(robot, humanoid, rule);
  const GaitTable gait = humanoid ? GaitTable::biped_walk(0.3, 0.1) : GaitTable::trot(0.3);
  LocomotionMpc loco(cfg, gait);
  InertiaPredictor predictor(robot.rs->model());
  if (vi) loco.use_inertia_predictor(&predictor);
  const int nc = cfg.mpc.num_contacts(), N = cfg.mpc.horizon;
  LocomotionInput in(nc);
  Eigen::MatrixXd joints(predictor.num_joints(), N + 1);
  for (int k = 0; k <= N; ++k) joints.col(k) = robot.q.tail(predictor.num_joints());
  in.joint_plan = vi ? &joints : nullptr;
  in.command = VelocityCommand{0.4, 0.1, 0.3};
  SwingTrajectory swing;
  ContactEventDetector events;
  Eigen::Vector3d p, v, a;
  std::size_t count = 0;
  for (int tick = 0; tick < 60; ++tick) {
    const double t = tick * cfg.mpc.dt;
    in.time = t;
    in.x0.segment<3>(kPos) = robot.com + Eigen::Vector3d(0.4 * t, 0.0, 0.005 * std::sin(t));
    in.x0.segment<3>(kVel) << 0.4 + 0.05 * std::sin(3 * t), 0.02, 0.0;
    in.x0(kTheta + 2) = 0.3 * t;
    for (int c = 0; c < nc; ++c) {
      in.foot_pos.col(c) =
          robot.foot[static_cast<std::size_t>(c)] + in.x0.segment<3>(kPos) - robot.com;
      in.foot_pos(2, c) = 0.0;
      // Contacts as scheduled, but every 7th tick a swing foot touches and every 5th a
      // stance foot is missing.
      const bool scheduled = gait.in_stance(c, t);
      in.measured_contact[static_cast<std::size_t>(c)] =
          scheduled ? (tick % 5 != 0) : (tick % 7 == 0 && gait.progress(c, t) > 0.5);
    }
    rpc::test::AllocGuard guard;
    const MpcSolution& s = loco.update(in);
    if (tick % 10 == 0) swing.start(t, t + 0.15, in.foot_pos.col(0), loco.foot_target(0));
    swing.retarget(t + 0.01, loco.foot_target(0));
    swing.evaluate(t + 0.02, p, v, a);
    events.update(t, gait.in_stance(0, t), gait.progress(0, t), in.measured_contact[0] != 0);
    count += guard.count();
    EXPECT_TRUE(s.ok()) << "tick " << tick << ": " << s.message;
  }
  return count;
}

TEST(MpcNoAlloc, QuadrupedTrotTicksDoNotAllocate) {
  const test::RobotFixture robot = test::quadruped();
  EXPECT_EQ(allocations_of_ticks(robot, false, false), 0u);
}

TEST(MpcNoAlloc, HumanoidWrenchMpcTicksDoNotAllocate) {
  const test::RobotFixture robot = test::humanoid();
  EXPECT_EQ(allocations_of_ticks(robot, true, false), 0u);
}

TEST(MpcNoAlloc, HumanoidCapturePointFootholdTicksDoNotAllocate) {
  const test::RobotFixture robot = test::humanoid();
  EXPECT_EQ(allocations_of_ticks(robot, true, false, FootholdRule::kCapturePoint), 0u);
}

TEST(MpcNoAlloc, ViMpcTicksDoNotAllocate) {
  const test::RobotFixture robot = test::humanoid();
  EXPECT_EQ(allocations_of_ticks(robot, true, true), 0u);
}

TEST(MpcNoAlloc, ConvexMpcUpdateDoesNotAllocateFromTheFirstCall) {
  const test::RobotFixture robot = test::quadruped();
  const MpcConfig cfg = test::quadruped_mpc_config(robot);
  ConvexMpc mpc(cfg);
  MpcProblem p(cfg);
  p.x0.segment<3>(kPos) = robot.com;
  for (int k = 0; k < cfg.horizon; ++k) {
    for (int c = 0; c < 4; ++c)
      p.contact_pos.col(p.idx(k, c)) = robot.foot[static_cast<std::size_t>(c)];
  }
  const GaitTable gait = GaitTable::trot(0.3);
  std::size_t count = 0;
  for (int tick = 0; tick < 20; ++tick) {
    rpc::test::AllocGuard guard;
    p.time = tick * cfg.dt;
    gait.fill_schedule(p.time, p);
    fill_weight_sharing(cfg, p);
    fill_velocity_reference(VelocityCommand{0.5, 0.0, 0.2}, robot.com.z(), p);
    fill_fixed_inertia(cfg.body_inertia, p);
    const MpcSolution& s = mpc.update(p);
    count += guard.count();
    ASSERT_TRUE(s.ok());
    p.x0 = s.states.col(1);
  }
  EXPECT_EQ(count, 0u);
}

}  // namespace
}  // namespace rpc::mpc
