// DcmPlanner: continuity, boundary values, LIPM dynamics, schedule, pelvis, export, no-alloc.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "rpc/interp/hermite_curve_vec.hpp"
#include "rpc/planning/dcm_planner.hpp"
#include "rpc/planning/footstep_generator.hpp"
#include "rpc/planning/yaw.hpp"

namespace rpc::planning {
namespace {

using Eigen::Vector3d;

// Continuity is checked with one-sided limits t_b - eps vs t_b (eps = 1e-9 s): a continuous
// signal differs by |derivative| * eps (< 1e-8 here), a jump of the kind a wrong boundary
// value would produce is >= 1e-4 (DCM positions are cm-scale, velocities dm/s-scale).
constexpr double kEps = 1e-9;
constexpr double kContTol = 1e-7;

struct Scenario {
  Footstep left, right;
  std::vector<Footstep> steps;
  DcmState init;
};

Scenario make_scenario(WalkCommand cmd, const DcmPlannerConfig& pc, int n = 4) {
  FootstepConfig fc;
  fc.num_steps = n;
  fc.turn_angle = 0.3;
  Scenario s;
  s.left = Footstep(Vector3d(0.02, 0.1, 0.0), yaw_quaternion(0.0), FootSide::Left);
  s.right = Footstep(Vector3d(0.0, -0.1, 0.0), yaw_quaternion(0.0), FootSide::Right);
  s.steps = FootstepGenerator(fc).generate(cmd, s.left, s.right);
  // Standing still above the feet midpoint (DCM = CoM, at rest).
  s.init = DcmState::from_com(Vector3d(0.01, 0.0, pc.z_vrp), Vector3d::Zero(), pc.omega());
  return s;
}

DcmPlanner make_plan(const Scenario& s, const DcmPlannerConfig& pc, double t0 = 2.0) {
  DcmPlanner p(pc);
  EXPECT_TRUE(p.plan(t0, s.init, s.left, s.right, s.steps)) << p.error();
  return p;
}

void expect_continuous(const DcmPlanner& p) {
  for (std::size_t k = 1; k < p.phases().size(); ++k) {
    const double tb = p.phases()[k].t_start;
    EXPECT_LE((p.dcm(tb - kEps) - p.dcm(tb)).norm(), kContTol) << "phase " << k;
    EXPECT_LE((p.dcm_vel(tb - kEps) - p.dcm_vel(tb)).norm(), kContTol) << "phase " << k;
    EXPECT_LE((p.com(tb - kEps) - p.com(tb)).norm(), kContTol) << "phase " << k;
    EXPECT_LE((p.com_vel(tb - kEps) - p.com_vel(tb)).norm(), kContTol) << "phase " << k;
  }
}

TEST(DcmPlanner, ContinuityAtEveryBoundaryForSeveralAlphas) {
  for (const double alpha : {0.0, 0.3, 0.5, 1.0}) {
    DcmPlannerConfig pc;
    pc.alpha_ds = alpha;
    for (const WalkCommand cmd : {WalkCommand::Forward, WalkCommand::StrafeLeft,
                                  WalkCommand::TurnRight, WalkCommand::InPlace}) {
      const Scenario s = make_scenario(cmd, pc);
      const DcmPlanner p = make_plan(s, pc);
      SCOPED_TRACE("alpha " + std::to_string(alpha) + " cmd " + std::to_string(int(cmd)));
      expect_continuous(p);
      // The plan starts from the given state.
      EXPECT_LE((p.dcm(p.start_time()) - s.init.dcm).norm(), 1e-12);
      EXPECT_LE((p.com(p.start_time()) - s.init.com).norm(), 1e-12);
    }
  }
}

TEST(DcmPlanner, FinalDcmIsFinalVrpAndCoMConverges) {
  DcmPlannerConfig pc;
  pc.t_settle = 1.5;
  const Scenario s = make_scenario(WalkCommand::Forward, pc);
  const DcmPlanner p = make_plan(s, pc);
  const Vector3d r_final =
      0.5 * (p.final_left().position + p.final_right().position) + Vector3d(0, 0, pc.z_vrp);
  EXPECT_LE((p.final_vrp() - r_final).norm(), 1e-12);
  EXPECT_LE((p.dcm(p.end_time()) - r_final).norm(), 1e-12);
  EXPECT_LE(p.dcm_vel(p.end_time()).norm(), 1e-12);
  // The DCM already sits at the final VRP when the last double support ends.
  const ContactPhase& settle = p.phases().back();
  ASSERT_EQ(settle.type, PhaseType::FinalSettle);
  EXPECT_LE((p.dcm(settle.t_start) - r_final).norm(), 1e-12);
  // CoM: |x - xi| decays exactly as e^{-omega tau} in the settle phase.
  const double gap0 = (p.com(settle.t_start) - r_final).norm();
  double prev = gap0;
  for (double tau = 0.1; tau <= settle.duration + 1e-12; tau += 0.1) {
    const double gap = (p.com(settle.t_start + tau) - p.dcm(settle.t_start + tau)).norm();
    EXPECT_NEAR(gap, gap0 * std::exp(-p.omega() * tau), 1e-12);
    EXPECT_LT(gap, prev);
    prev = gap;
  }
  EXPECT_LT((p.com(p.end_time()) - p.dcm(p.end_time())).norm(), 2e-3);  // 4 cm gap * e^{-5.4}
  // The robot actually walked: final CoM about num_steps * step_length ahead.
  EXPECT_NEAR(p.com(p.end_time()).x(), 4 * 0.15 + 0.01, 0.01);
}

TEST(DcmPlanner, VrpEqualsStanceFootInSingleSupport) {
  DcmPlannerConfig pc;
  const Scenario s = make_scenario(WalkCommand::TurnLeft, pc, 3);
  const DcmPlanner p = make_plan(s, pc);
  Footstep l = s.left, r = s.right;
  int swings = 0;
  for (const ContactPhase& ph : p.phases()) {
    if (!ph.is_swing()) continue;
    const Footstep& f = s.steps[std::size_t(ph.step_index)];
    EXPECT_EQ(ph.type, f.side == FootSide::Left ? PhaseType::LeftSwing : PhaseType::RightSwing);
    const Footstep& stance = f.side == FootSide::Left ? r : l;
    const Vector3d vrp_ref = stance.position + Vector3d(0, 0, pc.z_vrp);
    for (double u = 0.0; u <= 1.0; u += 0.125) {
      EXPECT_LE((p.vrp(ph.t_start + u * ph.duration) - vrp_ref).norm(), 1e-9) << ph.step_index;
    }
    (f.side == FootSide::Left ? l : r) = f;
    ++swings;
  }
  EXPECT_EQ(swings, int(s.steps.size()));
}

TEST(DcmPlanner, LipmDynamicsHoldEverywhere) {
  // xdot = -omega (x - xi) (closed-form CoM), and analytic derivatives match finite
  // differences (h = 1e-6: error ~ h^2 omega^3 |xi - r| ~ 1e-12, round-off ~ 1e-10).
  DcmPlannerConfig pc;
  const Scenario s = make_scenario(WalkCommand::Forward, pc);
  const DcmPlanner p = make_plan(s, pc);
  const double w = p.omega(), h = 1e-6;
  for (double t = p.start_time() + 0.013; t < p.end_time() - 0.01; t += 0.0371) {
    EXPECT_LE((p.com_vel(t) + w * (p.com(t) - p.dcm(t))).norm(), 1e-10) << t;
    EXPECT_LE((p.dcm_vel(t) - (p.dcm(t + h) - p.dcm(t - h)) / (2 * h)).norm(), 1e-6) << t;
    EXPECT_LE((p.com_vel(t) - (p.com(t + h) - p.com(t - h)) / (2 * h)).norm(), 1e-6) << t;
  }
}

TEST(DcmPlanner, ClosedFormCoMMatchesNumericalIntegration) {
  // Independent oracle: RK4 on xdot = -omega (x - xi(t)) with the planner's DCM, dt = 1 ms.
  // All phase boundaries are multiples of dt, so no step straddles a DCM acceleration jump;
  // RK4 global error ~ (omega dt)^4 |x - xi| ~ 1e-11 m (observed 1.4e-13). Tolerance 1e-9 m;
  // a wrong CoM coefficient or a CoM restart at a boundary gives >= 1e-4 m.
  DcmPlannerConfig pc;
  const Scenario s = make_scenario(WalkCommand::StrafeLeft, pc, 4);
  const DcmPlanner p = make_plan(s, pc);
  const double w = p.omega(), dt = 1e-3;
  Vector3d x = s.init.com;
  double worst = 0.0;
  for (double t = p.start_time(); t + dt <= p.end_time() + 1e-12; t += dt) {
    const auto f = [&](double tt, const Vector3d& xx) -> Vector3d { return -w * (xx - p.dcm(tt)); };
    const Vector3d k1 = f(t, x), k2 = f(t + dt / 2, x + dt / 2 * k1);
    const Vector3d k3 = f(t + dt / 2, x + dt / 2 * k2), k4 = f(t + dt, x + dt * k3);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    worst = std::max(worst, (x - p.com(t + dt)).norm());
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(DcmPlanner, ScheduleDurationsSumToTotal) {
  DcmPlannerConfig pc;
  pc.t_transfer = 0.7;
  pc.t_ds = 0.15;
  pc.t_ss = 0.45;
  pc.t_settle = 0.8;
  const Scenario s = make_scenario(WalkCommand::StrafeRight, pc, 5);
  const DcmPlanner p = make_plan(s, pc, 10.0);
  const auto& ph = p.phases();
  const std::size_t n = s.steps.size();
  ASSERT_EQ(ph.size(), 2 * n + 2);
  EXPECT_EQ(ph.front().type, PhaseType::InitialTransfer);
  EXPECT_EQ(ph.back().type, PhaseType::FinalSettle);
  double sum = 0.0;
  for (std::size_t k = 0; k < ph.size(); ++k) {
    sum += ph[k].duration;
    if (k > 0) {
      EXPECT_DOUBLE_EQ(ph[k].t_start, ph[k - 1].t_end());
    }
    if (k >= 1 && k <= 2 * n) {
      EXPECT_EQ(ph[k].is_swing(), k % 2 == 1) << k;
      EXPECT_DOUBLE_EQ(ph[k].duration, ph[k].is_swing() ? pc.t_ss : pc.t_ds);
    }
    EXPECT_EQ(&p.phase(ph[k].t_start + 0.5 * ph[k].duration), &ph[k]);
  }
  EXPECT_NEAR(sum, p.total_duration(), 1e-12);
  EXPECT_NEAR(p.total_duration(), pc.t_transfer + n * (pc.t_ss + pc.t_ds) + pc.t_settle, 1e-12);
  EXPECT_DOUBLE_EQ(p.start_time(), 10.0);
}

TEST(DcmPlanner, PelvisYawFollowsTheTurn) {
  DcmPlannerConfig pc;
  const Scenario s = make_scenario(WalkCommand::TurnLeft, pc, 3);
  const DcmPlanner p = make_plan(s, pc);
  EXPECT_NEAR(yaw_of(p.pelvis_orientation(p.start_time())), 0.0, 1e-12);
  EXPECT_NEAR(yaw_of(p.pelvis_orientation(p.end_time())), 3 * 0.3, 1e-12);
  double prev = -1.0;
  for (double t = p.start_time(); t <= p.end_time(); t += 0.01) {
    const double yaw = yaw_of(p.pelvis_orientation(t));
    EXPECT_GE(yaw, prev - 1e-12);  // monotone for a left turn
    prev = yaw;
    // Outside swings the pelvis holds its heading.
    const ContactPhase& ph = p.phase(t);
    if (!ph.is_swing()) {
      EXPECT_NEAR(p.pelvis_angular_velocity(t).norm(), 0.0, 1e-12);
    }
  }
  // At the end of each swing the pelvis heading is the mean of the two feet.
  Footstep l = s.left, r = s.right;
  for (const ContactPhase& ph : p.phases()) {
    if (!ph.is_swing()) continue;
    const Footstep& f = s.steps[std::size_t(ph.step_index)];
    (f.side == FootSide::Left ? l : r) = f;
    EXPECT_NEAR(yaw_of(p.pelvis_orientation(ph.t_end())),
                mean_yaw(yaw_of(l.orientation), yaw_of(r.orientation)), 1e-12);
  }
}

TEST(DcmPlanner, ExportedSegmentsReproduceTheTrajectories) {
  DcmPlannerConfig pc;
  const Scenario s = make_scenario(WalkCommand::Forward, pc, 6);
  const DcmPlanner p = make_plan(s, pc);
  for (const double res : {0.02, 0.1}) {
    std::vector<HermiteSegment> dcm_segs, com_segs;
    p.export_dcm_segments(res, dcm_segs);
    p.export_com_segments(res, com_segs);
    ASSERT_FALSE(dcm_segs.empty());
    EXPECT_DOUBLE_EQ(dcm_segs.front().t0, p.start_time());
    EXPECT_DOUBLE_EQ(dcm_segs.back().t1, p.end_time());
    double worst_dcm = 0.0, worst_com = 0.0;
    for (std::size_t k = 0; k < dcm_segs.size(); ++k) {
      const HermiteSegment& d = dcm_segs[k];
      const HermiteSegment& c = com_segs[k];
      EXPECT_LE(d.t1 - d.t0, res + 1e-12);
      if (k > 0) {
        EXPECT_DOUBLE_EQ(d.t0, dcm_segs[k - 1].t1);
      }
      const rpc::interp::HermiteCurveVec<3> hd(d.t0, d.t1, d.p0, d.v0, d.p1, d.v1);
      const rpc::interp::HermiteCurveVec<3> hc(c.t0, c.t1, c.p0, c.v0, c.p1, c.v1);
      for (double u = 0.0; u <= 1.0; u += 0.1) {
        const double t = d.t0 + u * (d.t1 - d.t0);
        worst_dcm = std::max(worst_dcm, (hd.position(t) - p.dcm(t)).norm());
        worst_com = std::max(worst_com, (hc.position(t) - p.com(t)).norm());
      }
    }
    EXPECT_LT(worst_dcm, 1e-3) << "resolution " << res;
    EXPECT_LT(worst_com, 1e-3) << "resolution " << res;
  }
}

TEST(DcmPlanner, NoFootstepsTransfersToMidFeet) {
  DcmPlannerConfig pc;
  Scenario s = make_scenario(WalkCommand::Forward, pc);
  s.steps.clear();
  const DcmPlanner p = make_plan(s, pc);
  ASSERT_EQ(p.phases().size(), 2u);
  const Vector3d mid = 0.5 * (s.left.position + s.right.position) + Vector3d(0, 0, pc.z_vrp);
  EXPECT_LE((p.dcm(p.end_time()) - mid).norm(), 1e-12);
  expect_continuous(p);
}

TEST(DcmPlanner, RejectsBadInputAndConfig) {
  DcmPlannerConfig pc;
  Scenario s = make_scenario(WalkCommand::Forward, pc);
  s.steps[1].position.x() = std::nan("");
  DcmPlanner p(pc);
  EXPECT_FALSE(p.plan(0.0, s.init, s.left, s.right, s.steps));
  EXPECT_STRNE(p.error(), "");
  pc.alpha_ds = 1.5;
  EXPECT_THROW(DcmPlanner{pc}, std::invalid_argument);
  pc = DcmPlannerConfig();
  pc.t_ss = 0.0;
  EXPECT_THROW(DcmPlanner{pc}, std::invalid_argument);
}

TEST(DcmPlanner, PlanAndQueriesDoNotAllocateAfterReserve) {
  DcmPlannerConfig pc;
  const Scenario s = make_scenario(WalkCommand::Forward, pc, 10);
  DcmPlanner p(pc);
  p.reserve(20);
  std::vector<HermiteSegment> out;
  out.reserve(1000);
  ASSERT_TRUE(p.plan(0.0, s.init, s.left, s.right, s.steps));  // warm-up
  rpc::test::AllocGuard guard;
  const bool ok = p.plan(1.0, s.init, s.left, s.right, s.steps);
  double sum = 0.0;
  for (double t = 0.0; t < 12.0; t += 0.05) {
    sum += p.dcm(t).x() + p.com_vel(t).y() + p.vrp(t).z() + p.pelvis_orientation(t).w() +
           double(p.phase_index(t));
  }
  p.export_dcm_segments(0.02, out);
  const std::size_t allocations = guard.count();
  EXPECT_TRUE(ok);
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace rpc::planning
