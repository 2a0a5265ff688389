// Raibert foot placement, swing trajectories and contact events (unit level and through
// LocomotionMpc's schedule), plus closed-loop early / late touchdowns.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mpc_fixtures.hpp"
#include "rpc/mpc/contact_event.hpp"
#include "rpc/mpc/foot_placement.hpp"
#include "rpc/mpc/locomotion_mpc.hpp"
#include "rpc/mpc/swing_trajectory.hpp"
#include "srbd_sim.hpp"

namespace rpc::mpc {
namespace {

TEST(FootPlacement, RaibertTermsAndReachClamp) {
  FootPlacementConfig c;
  c.k_velocity = 0.03;
  c.k_capture = 0.5;
  c.k_centrifugal = 0.5;
  c.height = 0.3;
  c.max_reach = 0.2;
  const double tc = std::sqrt(0.3 / 9.81), T = 0.2;
  const Eigen::Vector3d hip(1.0, 2.0, 0.3), v(0.4, 0.1, 0.0);
  // On command, no turning: the neutral point hip + v T / 2 on the ground.
  Eigen::Vector3d p = raibert_foothold(c, hip, v, v, 0.0, T, 0.05);
  EXPECT_LE((p - Eigen::Vector3d(1.0 + 0.04, 2.0 + 0.01, 0.05)).norm(), 1e-12);
  // Faster than commanded: the foot goes further by (k_v + k_cp sqrt(h/g)) (v - v_des).
  const Eigen::Vector3d v_des(0.3, 0.1, 0.0);
  p = raibert_foothold(c, hip, v, v_des, 0.0, T, 0.0);
  EXPECT_NEAR(p.x(), 1.0 + 0.04 + (0.03 + 0.5 * tc) * 0.1, 1e-12);
  // Turning left while moving forward: the foot moves right (centripetal force to the left).
  p = raibert_foothold(c, hip, Eigen::Vector3d(0.4, 0, 0), Eigen::Vector3d(0.4, 0, 0), 1.0, T, 0.0);
  EXPECT_NEAR(p.y(), 2.0 - 0.5 * tc * 0.4, 1e-12);
  // Clamped to the reach.
  p = raibert_foothold(c, hip, Eigen::Vector3d(5, 5, 0), Eigen::Vector3d::Zero(), 0.0, T, 0.0);
  EXPECT_NEAR((p - hip).head<2>().norm(), 0.2, 1e-12);
  EXPECT_NEAR((p - hip).x(), (p - hip).y(), 1e-12);  // direction kept
}

TEST(FootPlacement, CapturePointTermsAndReachClamp) {
  FootPlacementConfig c;
  c.rule = FootholdRule::kCapturePoint;
  c.height = 0.69;
  c.max_reach = 0.3;
  const double w = std::sqrt(9.81 / 0.69), T = 0.5, E = std::exp(w * T);
  const Eigen::Vector2d com(1.0, 2.0), offset(0.0, 0.08), v_des(0.3, 0.0);
  // On command: the nominal offset beside the CoM, ahead by (1 / omega - T / (E - 1)) v_des.
  Eigen::Vector3d p = capture_point_foothold(c, com, v_des, offset, v_des, T, 0.05);
  EXPECT_LE((p - Eigen::Vector3d(1.0 + (1.0 / w - T / (E - 1.0)) * 0.3, 2.08, 0.05)).norm(), 1e-12);
  EXPECT_NEAR(p.x() - 1.0, 0.3 * (0.2652 - 0.0895), 1e-4);  // the humanoid's numbers: 5.3 cm
  // A lateral velocity error moves the foot by its capture-point offset (v - v_des) / omega.
  p = capture_point_foothold(c, com, Eigen::Vector2d(0.3, -0.1), offset, v_des, T, 0.0);
  EXPECT_NEAR(p.y(), 2.08 - 0.1 / w, 1e-12);
  // Clamped to the reach around the nominal foothold, direction kept.
  p = capture_point_foothold(c, com, Eigen::Vector2d(5.0, 5.0), offset, Eigen::Vector2d::Zero(), T, 0.0);
  EXPECT_NEAR((p.head<2>() - com - offset).norm(), 0.3, 1e-12);
  EXPECT_NEAR(p.x() - com.x(), p.y() - com.y() - offset.y(), 1e-12);
}

// Turning: the CoP offset that gives the commanded circular walk its centripetal acceleration,
// c'' = omega^2 (c - p) = -(v x omega_des) on the LIPM, i.e. p outward by v omega_des / omega^2.
TEST(FootPlacement, CapturePointTurningAddsTheCentripetalCopOffset) {
  FootPlacementConfig c;
  c.rule = FootholdRule::kCapturePoint;
  c.height = 0.69;
  const double w = std::sqrt(9.81 / 0.69), T = 0.5;
  const Eigen::Vector2d com(0.0, 0.0), offset(0.0, 0.08), v_des(0.3, 0.0);
  const Eigen::Vector3d straight = capture_point_foothold(c, com, v_des, offset, v_des, T, 0.0);
  const Eigen::Vector3d left = capture_point_foothold(c, com, v_des, offset, v_des, T, 0.0, 0.5);
  EXPECT_NEAR(left.x(), straight.x(), 1e-12);
  EXPECT_NEAR(left.y() - straight.y(), -0.3 * 0.5 / (w * w), 1e-12) << "outward (right) in a left turn";
  EXPECT_NEAR(left.y() - straight.y(), -0.0105, 1e-4);  // the humanoid's 0.3 m/s, 0.5 rad/s: 1 cm
}

// On the linear inverted pendulum (CoP on the stance foot for a step T, closed form), the
// capture-point rule is deadbeat: from any CoM velocity at the first touchdown, the first
// foothold absorbs the error, every step is v_des T long and the footholds repeat every two
// steps (mean velocity v_des, laterally 0).
TEST(FootPlacement, CapturePointIsDeadbeatOnTheLinearInvertedPendulum) {
  FootPlacementConfig c;
  c.rule = FootholdRule::kCapturePoint;
  c.height = 0.69;
  c.max_reach = 10.0;  // no clamp
  const double w = std::sqrt(9.81 / 0.69), T = 0.5;
  const Eigen::Vector2d v_des(0.3, 0.0);
  Eigen::Vector2d com(0.0, 0.0), vel(0.5, -0.2);  // faster than commanded, drifting right
  std::vector<Eigen::Vector2d> feet;
  for (int n = 0; n < 6; ++n) {
    const Eigen::Vector2d offset(0.0, n % 2 == 0 ? 0.08 : -0.08);
    const Eigen::Vector2d p = capture_point_foothold(c, com, vel, offset, v_des, T, 0.0).head<2>();
    feet.push_back(p);
    const Eigen::Vector2d d = com - p;
    const double ch = std::cosh(w * T), sh = std::sinh(w * T);
    const Eigen::Vector2d com1 = p + ch * d + (sh / w) * vel;
    vel = (w * sh) * d + ch * vel;
    com = com1;
  }
  // The first foothold takes the whole error: (v - v_des) / omega further than on command.
  const double E = std::exp(w * T);
  EXPECT_NEAR(feet[0].x(), 0.5 / w - T / (E - 1.0) * 0.3, 1e-12);
  EXPECT_NEAR(feet[0].y(), 0.08 - 0.2 / w, 1e-12);
  for (std::size_t n = 1; n < feet.size(); ++n) {
    EXPECT_NEAR(feet[n].x() - feet[n - 1].x(), 0.3 * T, 1e-9) << "step " << n;
    if (n >= 2) {
      EXPECT_NEAR(feet[n].y(), feet[n - 2].y(), 1e-9) << "step " << n;
    }
  }
}

// LocomotionMpc with the capture-point rule: the swing foot's target is the capture-point
// foothold of the CoM state the last plan predicts for its touchdown (biped, left swinging).
TEST(FootPlacement, LocomotionMpcPlacesTheSwingFootOnThePlannedCapturePoint) {
  const test::RobotFixture robot = test::humanoid();
  LocomotionMpcConfig cfg = test::humanoid_locomotion_config(robot);
  cfg.foot_placement.rule = FootholdRule::kCapturePoint;
  const GaitTable gait = GaitTable::biped_walk(0.4, 0.1);  // left swings in [0.1, 0.5)
  LocomotionMpc loco(cfg, gait);
  loco.reset(0.0);
  LocomotionInput in(2);
  in.command = VelocityCommand{0.3, 0.0, 0.0};
  const double dt = cfg.mpc.dt;
  Eigen::MatrixXd states;
  double t_plan = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double t = 0.1 + k * dt;
    in.time = t;
    in.x0.segment<3>(kPos) = robot.com + Eigen::Vector3d(0.3 * t, -0.01, 0.0);
    in.x0.segment<3>(kVel) << 0.3, -0.05, 0.0;
    for (int c = 0; c < 2; ++c) {
      in.foot_pos.col(c) = robot.foot[static_cast<std::size_t>(c)];
      in.foot_pos(2, c) = 0.0;
      in.measured_contact[static_cast<std::size_t>(c)] = gait.in_stance(c, t) ? 1 : 0;
    }
    ASSERT_TRUE(loco.update(in).ok());
    if (k > 0) {
      const double t_td = loco.next_touchdown(0), a = (t_td - t_plan) / dt;
      ASSERT_GT(a, 0.0);
      ASSERT_LT(a, states.cols() - 1.0);
      const int i = static_cast<int>(a);
      const double f = a - i;
      const Eigen::Vector2d com = (1 - f) * states.col(i).segment<2>(kPos) + f * states.col(i + 1).segment<2>(kPos);
      const Eigen::Vector2d vel = (1 - f) * states.col(i).segment<2>(kVel) + f * states.col(i + 1).segment<2>(kVel);
      const Eigen::Vector3d expected = capture_point_foothold(
          cfg.foot_placement, com, vel, cfg.hip_H[0].head<2>(), Eigen::Vector2d(0.3, 0.0), 0.5 * gait.period(), 0.0);
      EXPECT_LE((loco.foot_target(0) - expected).norm(), 1e-9) << "t " << t;
      EXPECT_FALSE(loco.in_contact(0));
    }
    states = loco.solution().states;
    t_plan = t;
  }
}

TEST(SwingTrajectory, EndsApexAndVelocities) {
  SwingConfig cfg;
  cfg.apex_height = 0.08;
  cfg.liftoff_speed = 0.3;
  cfg.touchdown_speed = 0.2;
  SwingTrajectory s(cfg);
  const Eigen::Vector3d p0(0.1, 0.2, 0.0), p1(0.3, 0.15, 0.02);
  ASSERT_TRUE(s.start(1.0, 1.2, p0, p1));
  Eigen::Vector3d p, v, a;
  s.evaluate(1.0, p, v, a);
  EXPECT_LE((p - p0).norm(), 1e-12);
  EXPECT_LE((v - Eigen::Vector3d(0, 0, 0.3)).norm(), 1e-12);
  s.evaluate(1.1, p, v, a);
  EXPECT_NEAR(p.z(), 0.02 + 0.08, 1e-12);  // apex above the higher end
  EXPECT_NEAR(v.z(), 0.0, 1e-12);
  EXPECT_LE((p.head<2>() - 0.5 * (p0 + p1).head<2>()).norm(), 1e-12);  // symmetric min-jerk
  s.evaluate(1.2, p, v, a);
  EXPECT_LE((p - p1).norm(), 1e-12);
  EXPECT_LE((v - Eigen::Vector3d(0, 0, -0.2)).norm(), 1e-12);
  EXPECT_FALSE(s.start(2.0, 2.0005, p0, p1));  // too short: refused, trajectory kept
  EXPECT_NEAR(s.t1(), 1.2, 1e-12);
}

TEST(SwingTrajectory, RetargetKeepsTheMotionContinuousAndLandsOnTheNewTarget) {
  SwingConfig cfg;
  SwingTrajectory s(cfg);
  ASSERT_TRUE(s.start(0.0, 0.2, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0)));
  for (const double t_re : {0.05, 0.14}) {  // before and after the apex
    Eigen::Vector3d p0, v0, a0, p1, v1, a1;
    s.evaluate(t_re, p0, v0, a0);
    ASSERT_TRUE(s.retarget(t_re, Eigen::Vector3d(0.15, 0.03, 0.01 + t_re)));
    s.evaluate(t_re, p1, v1, a1);
    EXPECT_LE((p1 - p0).norm(), 1e-12) << t_re;
    EXPECT_LE((v1 - v0).norm(), 1e-9) << t_re;
    EXPECT_LE((a1 - a0).norm(), 1e-6) << t_re;
    EXPECT_LE((s.position(0.2) - Eigen::Vector3d(0.15, 0.03, 0.01 + t_re)).norm(), 1e-12);
  }
  EXPECT_FALSE(s.retarget(0.1995, Eigen::Vector3d::Zero()));
}

TEST(SwingTrajectory, LateTouchdownKeepsDescendingToTheSearchDepth) {
  SwingConfig cfg;
  cfg.search_speed = 0.2;
  cfg.max_search_depth = 0.05;
  SwingTrajectory s(cfg);
  ASSERT_TRUE(s.start(0.0, 0.2, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0)));
  Eigen::Vector3d p, v, a;
  s.evaluate(0.3, p, v, a);
  EXPECT_NEAR(p.z(), -0.02, 1e-12);
  EXPECT_NEAR(v.z(), -0.2, 1e-12);
  s.evaluate(1.0, p, v, a);
  EXPECT_NEAR(p.z(), -0.05, 1e-12);
  EXPECT_NEAR(v.z(), 0.0, 1e-12);
}

TEST(ContactEvent, EarlyAndLateTouchdowns) {
  ContactEventConfig cfg;
  cfg.early_min_progress = 0.5;
  cfg.late_timeout = 0.05;
  ContactEventDetector d(cfg);
  d.reset(true);
  EXPECT_EQ(d.update(0.00, true, 0.0, true), ContactState::Stance);
  EXPECT_EQ(d.update(0.01, false, 0.1, true), ContactState::Swing);  // lift-off transient
  EXPECT_EQ(d.update(0.02, false, 0.3, true), ContactState::Swing);  // too early to believe
  EXPECT_EQ(d.update(0.03, false, 0.7, true), ContactState::EarlyTouchdown);
  EXPECT_TRUE(d.in_contact());
  EXPECT_EQ(d.update(0.04, false, 0.8, false), ContactState::EarlyTouchdown);  // sticky
  EXPECT_EQ(d.update(0.05, true, 0.0, true), ContactState::Stance);
  // Late: the scheduled stance starts without contact.
  EXPECT_EQ(d.update(0.10, false, 0.1, false), ContactState::Swing);
  EXPECT_EQ(d.update(0.20, true, 0.0, false), ContactState::LateTouchdown);
  EXPECT_FALSE(d.in_contact());
  EXPECT_EQ(d.update(0.22, true, 0.1, false), ContactState::LateTouchdown);
  EXPECT_EQ(d.update(0.23, true, 0.1, true), ContactState::Stance);
  // Late until the timeout.
  EXPECT_EQ(d.update(0.30, false, 0.1, false), ContactState::Swing);
  EXPECT_EQ(d.update(0.40, true, 0.0, false), ContactState::LateTouchdown);
  EXPECT_EQ(d.update(0.449, true, 0.1, false), ContactState::LateTouchdown);
  EXPECT_EQ(d.update(0.451, true, 0.1, false), ContactState::Stance);
  EXPECT_STREQ(to_string(ContactState::LateTouchdown), "LateTouchdown");
}

LocomotionInput standing_input(const test::RobotFixture& robot, double t) {
  LocomotionInput in(4);
  in.time = t;
  in.x0.segment<3>(kPos) = robot.com;
  for (int c = 0; c < 4; ++c) in.foot_pos.col(c) = robot.foot[static_cast<std::size_t>(c)];
  return in;
}

TEST(LocomotionMpcEvents, EarlyTouchdownCarriesForceAndLateTouchdownNone) {
  const test::RobotFixture robot = test::quadruped();
  LocomotionMpc loco(test::quadruped_locomotion_config(robot), GaitTable::trot(0.3));
  // Trot: fr (1) and hl (2) swing during [0, 0.15) of every period.
  loco.reset(0.0);
  LocomotionInput in = standing_input(robot, 0.0);
  in.measured_contact = {1, 0, 0, 1};
  loco.update(in);
  EXPECT_EQ(loco.contact_state(1), ContactState::Swing);
  EXPECT_FALSE(loco.problem().contact(0, 1));
  // At 70 % of the swing fr touches the ground (a step): force from step 0 until the
  // scheduled stance; the contact point is where it landed.
  in.time = 0.105;
  in.measured_contact = {1, 1, 0, 1};
  in.foot_pos.col(1) += Eigen::Vector3d(0.02, 0.0, 0.03);
  const MpcSolution& s = loco.update(in);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(loco.contact_state(1), ContactState::EarlyTouchdown);
  EXPECT_TRUE(loco.problem().contact(0, 1));
  EXPECT_GT(s.wrench_at(0, 1).z(), 1.0);
  EXPECT_LE((loco.problem().contact_pos.col(loco.problem().idx(0, 1)) - in.foot_pos.col(1)).norm(),
            1e-12);
  EXPECT_FALSE(loco.problem().contact(0, 2));  // hl is still scheduled in swing
  // hl misses its scheduled touchdown at 0.15: no force on it in step 0, planned after.
  in.time = 0.15;
  in.measured_contact = {1, 1, 0, 1};
  const MpcSolution& s2 = loco.update(in);
  ASSERT_TRUE(s2.ok());
  EXPECT_EQ(loco.contact_state(2), ContactState::LateTouchdown);
  EXPECT_FALSE(loco.problem().contact(0, 2));
  EXPECT_TRUE(loco.problem().contact(1, 2));
  EXPECT_EQ(s2.wrench_at(0, 2).norm(), 0.0);
  in.time = 0.18;
  in.measured_contact = {1, 1, 1, 1};
  loco.update(in);
  EXPECT_EQ(loco.contact_state(2), ContactState::Stance);
  EXPECT_TRUE(loco.problem().contact(0, 2));
}

// Closed loop over uneven ground: the ground under fr alternates between +3 cm and 0 at
// every lift-off, so fr steps up (lands early: the swing aims at its last contact height)
// and down (lands late: the swing ends above the ground and keeps descending). The MPC sees
// an early contact when it comes at least one MPC step (30 ms) before the scheduled
// touchdown.
struct UnevenRun {
  int lift_offs = 0, early = 0, late = 0, failed = 0;
  double max_tilt = 0.0, mean_vx = 0.0;
};

UnevenRun run_uneven(const ContactEventConfig& events) {
  const test::RobotFixture robot = test::quadruped();
  LocomotionMpcConfig cfg = test::quadruped_locomotion_config(robot);
  cfg.contact_events = events;
  SwingConfig swing;
  swing.apex_height = 0.08;
  swing.touchdown_speed = 0.2;
  swing.search_speed = 0.5;
  test::StandingRig rig(robot, cfg, GaitTable::trot(0.3), swing);
  const LocomotionMpc& loco = rig.loco;
  const test::SrbdPlant& plant = rig.plant;
  test::PlantFeet& feet = rig.feet;
  test::ClosedLoop loop{rig.plant, rig.feet, rig.loco, [](double) {
                          return VelocityCommand{0.3, 0.0, 0.0};
                        }};
  UnevenRun r;
  bool was_on_ground = true;
  int samples = 0;
  loop.run(0.0, 3.0, [&](double t) {
    if (was_on_ground && !feet.on_ground(1))
      feet.set_ground(1, (r.lift_offs++ % 2 == 0) ? 0.03 : 0.0);
    was_on_ground = feet.on_ground(1);
    r.early += loco.contact_state(1) == ContactState::EarlyTouchdown ? 1 : 0;
    r.late += loco.contact_state(1) == ContactState::LateTouchdown ? 1 : 0;
    r.max_tilt = std::max({r.max_tilt, std::abs(plant.rpy().x()), std::abs(plant.rpy().y())});
    if (t > 2.0) {
      r.mean_vx += plant.v().x();
      ++samples;
    }
  });
  r.mean_vx /= samples;
  r.failed = loop.failed_solves;
  return r;
}

TEST(LocomotionMpcEvents, ClosedLoopTrotOverUnevenGround) {
  const UnevenRun r = run_uneven(ContactEventConfig());
  // The same run with the handling switched off: early contacts ignored, a late foot taken
  // as in contact at the next MPC tick (late_timeout 0).
  ContactEventConfig off;
  off.early_min_progress = 1.0;
  off.late_timeout = 0.0;
  const UnevenRun blind = run_uneven(off);
  for (const auto& [name, x] :
       {std::pair<const char*, UnevenRun>{"events", r}, {"handling off", blind}}) {
    std::printf(
        "uneven ground under fr, %s: %d lift-offs, early ticks %d, late ticks %d, tilt "
        "%.3f rad, mean vx %.3f m/s\n",
        name, x.lift_offs, x.early, x.late, x.max_tilt, x.mean_vx);
  }
  EXPECT_EQ(r.failed, 0);
  EXPECT_GE(r.lift_offs, 9);
  EXPECT_GT(r.early, 0);
  EXPECT_GT(r.late, 0);
  EXPECT_LT(r.max_tilt, 0.15);
  EXPECT_LT(r.max_tilt, blind.max_tilt);
  EXPECT_NEAR(r.mean_vx, 0.3, 0.05);
}

}  // namespace
}  // namespace rpc::mpc
