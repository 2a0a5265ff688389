// Walking in process (no LCM):
//   PlanBuilder (the planner's algorithm, fed PLAN_REQUEST messages through rpc::codec as the
//   PlannerNode does): an accepted forward plan has the
//   footsteps, one swing phase per footstep, continuous DCM/CoM pieces covering
//   the plan, and a final pelvis moved by the body displacement; requests it
//   cannot satisfy are rejected with a reason (unknown command, NaN stance,
//   feet too far apart, too many steps).
//   Controller: walk commands are refused outside Balance with a reason; in
//   Balance a walk command yields a PLAN_REQUEST; the delivered plan runs the
//   walking states (ContactTransitionStart -> SingleSupportSwing ->
//   ContactTransitionEnd for each footstep) back to Balance, and every walking
//   tick (transitions included) is allocation-free.
#include <gtest/gtest.h>

#include <set>

#include "alloc_counter.hpp"
#include "rpc/controller/control_architecture.hpp"
#include "rpc/controller/interrupt_handler.hpp"
#include "rpc/controller/walking_states.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/codec/codec.hpp"
#include "rpc/interp/hermite_curve_vec.hpp"
#include "rpc/planner/plan_builder.hpp"
#include "rpc/planning/yaw.hpp"

using namespace rpc::controller;
using rpc::planning::LocomotionPlan;
using rpc::planning::PlanRequest;

namespace {
const std::string kRoot = RPC_SOURCE_DIR;

// PLAN_REQUEST -> LOCOMOTION_PLAN as the PlannerNode does it (an unknown command is refused by
// the codec with that reason).
bool build(rpc::planner::PlanBuilder& b, const rpc::plan_request_t& m, rpc::locomotion_plan_t& out) {
  rpc::planning::PlanRequest req;
  rpc::planning::LocomotionPlan plan;
  bool ok = false;
  if (rpc::codec::from_msg(m, req)) {
    ok = b.build(req, plan);
  } else {
    plan.request_id = m.request_id;
    plan.accepted = false;
    plan.reason = "unknown command '" + m.command + "'";
  }
  rpc::codec::to_msg(plan, out);
  return ok;
}

rpc::planner::PlannerConfig planner_config() {
  return rpc::planner::load_planner_config(kRoot + "/config/planner/humanoid.yaml");
}

rpc::plan_request_t standing_request(const char* command) {
  rpc::plan_request_t r{};
  r.utime = 1000000;
  r.seq = 1000;
  r.request_id = 7;
  r.command = command;
  r.num_steps = 0;
  const double l[3] = {0.0, 0.09, 0.0}, rr[3] = {0.0, -0.09, 0.0};
  for (int k = 0; k < 3; ++k) {
    r.left_sole.pos[k] = l[k];
    r.right_sole.pos[k] = rr[k];
    r.com_pos[k] = r.dcm[k] = 0.0;
    r.com_vel[k] = 0.0;
    r.base_pos[k] = 0.0;
  }
  r.com_pos[2] = r.dcm[2] = 0.69;
  r.base_pos[2] = 0.75;
  for (auto* q : {r.left_sole.quat, r.right_sole.quat, r.base_quat}) {
    q[0] = 1.0;
    q[1] = q[2] = q[3] = 0.0;
  }
  r.t_plan_start_utime = r.utime + 50000;
  return r;
}

ControllerConfig humanoid_config() {
  return load_controller_config(kRoot + "/config/controller/humanoid.yaml");
}

void standing_state(const ControlArchitecture& arch, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  const auto& model = arch.robot().model();
  q = rpc::model::neutral_configuration(model);
  for (const auto& [name, value] : arch.config().nominal_posture) {
    q[model.joints()[static_cast<std::size_t>(model.joint_index(name))].idx_q] = value;
  }
  for (const char* p : {"l_knee_proximal", "r_knee_proximal"}) {
    q[model.joints()[static_cast<std::size_t>(model.joint_index(p))].idx_q] = 0.35;
  }
  rpc::model::Data d(model);
  rpc::model::forward_kinematics(model, d, q);
  q[2] = -d.X_WF[static_cast<std::size_t>(model.frame_index("l_foot_contact"))].p.z();
  v = Eigen::VectorXd::Zero(model.nv());
}
/// A plan's Hermite pieces at plan time tau: position and velocity.
void eval_plan(const std::vector<rpc::planning::HermiteSegment>& segs, double tau, Eigen::Vector3d& p,
               Eigen::Vector3d& v) {
  std::size_t k = 0;
  while (k + 1 < segs.size() && tau >= segs[k].t1) ++k;
  const auto& s = segs[k];
  Eigen::Vector3d a;
  rpc::interp::HermiteCurveVec<3>(s.t0, s.t1, s.p0, s.v0, s.p1, s.v1).evaluate(tau, p, v, a);
}

PlanRequest standing_plan_request(rpc::planning::WalkCommand cmd) {
  rpc::plan_request_t m = standing_request("walk-forward");
  PlanRequest r;
  EXPECT_TRUE(rpc::codec::from_msg(m, r));
  r.command = cmd;
  return r;
}

/// The request the controller sends at the touchdown of step i of `plan` (the landed foot at its
/// footstep, the other where it stands), splicing at the middle of the double support after it.
PlanRequest continuation_of(const LocomotionPlan& plan, const PlanRequest& first, int i,
                            rpc::planning::WalkCommand cmd, const Eigen::Vector3d& velocity, double& t_splice) {
  using rpc::planning::FootSide;
  std::size_t swing = 0;
  for (int k = 0; swing < plan.phases.size(); ++swing) {
    if (plan.phases[swing].is_swing() && k++ == i) break;
  }
  const auto& ds = plan.phases[swing + 1];
  const double tau = ds.t_start + 0.5 * ds.duration;
  t_splice = tau;
  PlanRequest r = first;
  r.request_id = first.request_id + 1;
  r.command = cmd;
  r.velocity = velocity;
  r.t_request = plan.t_start + plan.phases[swing].t_end();
  r.t_start = plan.t_start + tau;
  r.t_transfer = ds.t_end() - tau;
  // soles after step i: every footstep up to i placed
  for (int k = 0; k <= i; ++k) {
    const auto& f = plan.footsteps[static_cast<std::size_t>(k)];
    (f.side == FootSide::Left ? r.left_pos : r.right_pos) = f.position;
    (f.side == FootSide::Left ? r.left_quat : r.right_quat) = f.orientation;
  }
  r.continue_from = plan.footsteps[static_cast<std::size_t>(i)].side == FootSide::Left ? PlanRequest::kLeftLanded
                                                                                       : PlanRequest::kRightLanded;
  eval_plan(plan.com, tau, r.com, r.com_vel);
  eval_plan(plan.dcm, tau, r.dcm, r.dcm_vel);
  return r;
}
}  // namespace

TEST(PlanBuilder, WalkVelocityContinuationIsC1AndRepeatsTheFootstepsOfTheSameVelocity) {
  using rpc::planning::WalkCommand;
  const auto cfg = planner_config();
  rpc::planner::PlanBuilder b(cfg);
  const double T = cfg.dcm.t_ss + cfg.dcm.t_ds;
  const Eigen::Vector3d vel(0.2, 0.0, 0.1);
  PlanRequest first = standing_plan_request(WalkCommand::Velocity);
  first.velocity = vel;
  LocomotionPlan p0;
  ASSERT_TRUE(b.build(first, p0)) << p0.reason;
  ASSERT_EQ(static_cast<int>(p0.footsteps.size()), cfg.velocity_horizon + 1);
  // the body advances v T per footstep: footstep 1 is footstep 0's frame moved by (vx T, 0, wz T)
  const double d01 = (p0.footsteps[1].position - p0.footsteps[0].position).head<2>().norm();
  EXPECT_GT(d01, vel.x() * T);  // diagonal: forward v T and across the stance width
  double tau = 0.0;
  const PlanRequest c = continuation_of(p0, first, 0, WalkCommand::Velocity, vel, tau);
  LocomotionPlan p1;
  ASSERT_TRUE(b.build(c, p1)) << p1.reason;
  ASSERT_EQ(static_cast<int>(p1.footsteps.size()), cfg.velocity_horizon + 1);
  // Same velocity: the continuation's footsteps are the first plan's next ones.
  for (int k = 0; k + 2 < static_cast<int>(p0.footsteps.size()); ++k) {
    const auto& a = p1.footsteps[static_cast<std::size_t>(k)];
    const auto& e = p0.footsteps[static_cast<std::size_t>(k + 1)];
    EXPECT_EQ(a.side, e.side) << k;
    EXPECT_LT((a.position - e.position).norm(), 1e-9) << k;
    EXPECT_LT(a.orientation.angularDistance(e.orientation), 1e-9) << k;
  }
  // The reference is C1 across the splice: DCM and CoM positions and velocities.
  Eigen::Vector3d x0, v0, x1, v1;
  eval_plan(p0.dcm, tau, x0, v0);
  eval_plan(p1.dcm, 0.0, x1, v1);
  EXPECT_LT((x1 - x0).norm(), 1e-9);
  EXPECT_LT((v1 - v0).norm(), 1e-9);
  eval_plan(p0.com, tau, x0, v0);
  eval_plan(p1.com, 0.0, x1, v1);
  EXPECT_LT((x1 - x0).norm(), 1e-9);
  // CoM velocity: the exported pieces are cubic Hermite fits of the exponential CoM (exact at
  // their ends, ~1e-6 m/s inside a 50 ms piece); the continuation takes the CoM position and
  // DCM, and its CoM velocity is omega (xi - x).
  EXPECT_LT((v1 - v0).norm(), 1e-4);
  // The continuation's first swing starts when the first plan's next swing did.
  ASSERT_TRUE(p1.phases.size() > 1 && p1.phases[1].is_swing());
  const auto& next_swing = p0.phases[3];
  ASSERT_TRUE(next_swing.is_swing());
  EXPECT_NEAR(p1.t_start + p1.phases[1].t_start, p0.t_start + next_swing.t_start, 1e-9);

  // walk-stop: one closing footstep beside the landed foot, at the stance width in its frame.
  const PlanRequest s = continuation_of(p0, first, 1, WalkCommand::Stop, Eigen::Vector3d::Zero(), tau);
  LocomotionPlan ps;
  ASSERT_TRUE(b.build(s, ps)) << ps.reason;
  ASSERT_EQ(ps.footsteps.size(), 1u);
  const auto& landed = p0.footsteps[1];
  const auto& closing = ps.footsteps[0];
  EXPECT_NE(closing.side, landed.side);
  const Eigen::Vector3d d = landed.orientation.conjugate() * (closing.position - landed.position);
  EXPECT_NEAR(d.x(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(d.y()), cfg.footsteps.step_width, 1e-9);
  EXPECT_LT(closing.orientation.angularDistance(landed.orientation), 1e-9);

  // Limits: beyond velocity.max_step_length per step is refused with the reason.
  PlanRequest fast = first;
  fast.velocity = Eigen::Vector3d(cfg.max_step_length / T + 0.05, 0.0, 0.0);
  EXPECT_FALSE(b.build(fast, p1));
  EXPECT_NE(p1.reason.find("beyond"), std::string::npos) << p1.reason;
  PlanRequest orphan = first;
  orphan.command = WalkCommand::Stop;
  EXPECT_FALSE(b.build(orphan, p1));
  EXPECT_NE(p1.reason.find("continue_from"), std::string::npos) << p1.reason;
}

TEST(PlanBuilder, ForwardPlanIsConsistent) {
  const auto cfg = planner_config();
  rpc::planner::PlanBuilder b(cfg);
  rpc::locomotion_plan_t p{};
  ASSERT_TRUE(build(b, standing_request("walk-forward"), p)) << p.reason;
  EXPECT_EQ(p.request_id, 7);
  EXPECT_EQ(p.num_footsteps, cfg.footsteps.num_steps + 1);
  int swings = 0;
  for (const auto& ph : p.phases) {
    if (ph.type == rpc::contact_phase_t::LEFT_SWING ||
        ph.type == rpc::contact_phase_t::RIGHT_SWING) {
      EXPECT_EQ(ph.footstep_index, swings++);
    } else {
      EXPECT_EQ(ph.footstep_index, -1);
    }
  }
  EXPECT_EQ(swings, p.num_footsteps);
  for (const auto* segs : {&p.dcm, &p.com}) {
    ASSERT_FALSE(segs->empty());
    EXPECT_NEAR(segs->front().t0, 0.0, 1e-12);
    EXPECT_NEAR(segs->back().t1, p.duration, 1e-9);
    for (std::size_t i = 1; i < segs->size(); ++i) {
      EXPECT_NEAR((*segs)[i].t0, (*segs)[i - 1].t1, 1e-12);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR((*segs)[i].p0[k], (*segs)[i - 1].p1[k], 1e-9);
    }
  }
  const double L = cfg.footsteps.num_steps * cfg.footsteps.step_length;
  EXPECT_NEAR(p.final_pelvis.pos[0], L, 1e-9);
  EXPECT_NEAR(p.final_pelvis.pos[1], 0.0, 1e-9);
  EXPECT_NEAR(p.final_pelvis.pos[2], 0.75, 1e-9);
}

// The planner's answer to a controller request, through the codec both ways (as PLAN_REQUEST
// and LOCOMOTION_PLAN carry them).
void answer(const PlanRequest& req, LocomotionPlan& plan) {
  rpc::planner::PlanBuilder b(planner_config());
  rpc::plan_request_t req_msg{};
  rpc::codec::to_msg(req, req_msg);
  rpc::locomotion_plan_t msg{};
  ASSERT_TRUE(build(b, req_msg, msg)) << msg.reason;
  plan.reserve(32, 64 * 32 + 64);
  ASSERT_TRUE(rpc::codec::from_msg(msg, plan));
}

TEST(PlanBuilder, RejectsWhatItCannotPlanWithAReason) {
  rpc::planner::PlanBuilder b(planner_config());
  rpc::locomotion_plan_t p{};
  auto r = standing_request("moonwalk");
  EXPECT_FALSE(build(b, r, p));
  EXPECT_NE(p.reason.find("unknown command"), std::string::npos) << p.reason;
  EXPECT_EQ(p.num_footsteps, 0);
  r = standing_request("walk-forward");
  r.left_sole.pos[0] = std::nan("");
  EXPECT_FALSE(build(b, r, p));
  EXPECT_NE(p.reason.find("non-finite"), std::string::npos) << p.reason;
  r = standing_request("walk-forward");
  r.left_sole.pos[1] = 0.8;
  EXPECT_FALSE(build(b, r, p));
  EXPECT_NE(p.reason.find("apart"), std::string::npos) << p.reason;
  r = standing_request("walk-forward");
  r.num_steps = 99;
  EXPECT_FALSE(build(b, r, p));
  EXPECT_NE(p.reason.find("num_steps"), std::string::npos) << p.reason;
  r = standing_request("walk-forward");
  r.base_quat[0] = 2.0;
  EXPECT_FALSE(build(b, r, p));
  EXPECT_NE(p.reason.find("quaternion"), std::string::npos) << p.reason;
  // Terrain: stance feet 3 cm apart in height are planned (max_stance_height_diff 5 cm), 6 cm are
  // not; a ground normal steeper than max_slope (20 deg) is refused.
  r = standing_request("walk-forward");
  r.left_sole.pos[2] += 0.03;
  EXPECT_TRUE(build(b, r, p)) << p.reason;
  r.left_sole.pos[2] += 0.03;
  EXPECT_FALSE(build(b, r, p));
  EXPECT_NE(p.reason.find("max_stance_height_diff"), std::string::npos) << p.reason;
  r = standing_request("walk-forward");
  r.ground_normal[0] = std::sin(0.3);
  r.ground_normal[2] = std::cos(0.3);
  EXPECT_TRUE(build(b, r, p)) << p.reason;
  r.ground_normal[0] = std::sin(0.4);
  r.ground_normal[2] = std::cos(0.4);
  EXPECT_FALSE(build(b, r, p));
  EXPECT_NE(p.reason.find("max_slope"), std::string::npos) << p.reason;
}

TEST(WalkingController, PlanRunsTheWalkingStatesWithoutAllocating) {
  ControlArchitecture arch(humanoid_config());
  InterruptHandler ih(arch);
  ASSERT_NE(arch.walking(), nullptr);
  Eigen::VectorXd q, v;
  standing_state(arch, q, v);
  const char* reason = "";
  double t = 0.0;
  for (int k = 0; k < 50; ++k, t += 0.001) ASSERT_TRUE(arch.update(t, q, v));
  EXPECT_FALSE(ih.handle("walk-forward", t, &reason));
  EXPECT_STREQ(reason, "walking starts from Balance only");
  for (int k = 0; k < 1100; ++k, t += 0.001) ASSERT_TRUE(arch.update(t, q, v));
  ASSERT_EQ(arch.locomotion().current_name(), "Balance");
  ASSERT_TRUE(ih.handle("walk-forward", t, &reason)) << reason;
  EXPECT_FALSE(ih.handle("walk-forward", t, &reason)) << "one plan at a time";
  PlanRequest req;
  ASSERT_TRUE(arch.walking()->take_request(req));
  EXPECT_FALSE(arch.walking()->take_request(req)) << "published once";
  LocomotionPlan plan;
  ASSERT_NO_FATAL_FAILURE(answer(req, plan));
  ASSERT_TRUE(arch.walking()->deliver(plan, &reason)) << reason;
  std::set<std::string> visited;
  std::size_t allocations = 0;
  const double t_end = plan.t_end() + 0.1;
  // Task-weight ramps at the contact switches (walking.weight_ramp): the left foot's position
  // task weight never changes by more than nominal * dt / weight_ramp in a tick, reaches its
  // nominal value in every swing, and the task is off again at the end.
  rpc::wbc::Task* foot_task = arch.tci().find_task("l_foot_pos");
  ASSERT_NE(foot_task, nullptr);
  const double w_nominal = foot_task->weight()[0], ramp = arch.config().walking.weight_ramp;
  ASSERT_GT(ramp, 0.0);
  double w_last = 0.0, worst_dw = 0.0, w_max = 0.0;
  bool was_enabled = false;
  for (; t < t_end; t += 0.001) {
    rpc::test::AllocGuard guard;
    const bool ok = arch.update(t, q, v);
    allocations += guard.count();
    const double w = foot_task->enabled() ? foot_task->weight()[0] : 0.0;
    if (foot_task->enabled() || was_enabled) worst_dw = std::max(worst_dw, std::abs(w - w_last));
    w_max = std::max(w_max, w);
    w_last = w;
    was_enabled = foot_task->enabled();
    if (guard.count() > 0)
      ADD_FAILURE() << "allocation at t = " << t << " in " << arch.locomotion().current_name();
    ASSERT_TRUE(ok) << "WBC failed at t = " << t << " in " << arch.locomotion().current_name();
    visited.insert(arch.locomotion().current_name());
  }
  EXPECT_EQ(allocations, 0u) << "walking ticks, transitions included";
  EXPECT_NEAR(w_max, w_nominal, 1e-12);
  // a switch on or off at 1 % of the nominal weight is the ramp's ends (kMinWeightScale)
  EXPECT_LT(worst_dw, w_nominal * (0.001 / ramp + 1.01 * SwingFootManager::kMinWeightScale)) << "weight jump";
  EXPECT_FALSE(foot_task->enabled());
  EXPECT_NEAR(foot_task->weight()[0], w_nominal, 1e-12) << "nominal weight restored";
  for (const char* s :
       {"LeftContactTransitionStart", "RightContactTransitionStart", "LeftSingleSupportSwing",
        "RightSingleSupportSwing", "LeftContactTransitionEnd", "RightContactTransitionEnd"}) {
    EXPECT_EQ(visited.count(s), 1u) << s;
  }
  EXPECT_EQ(arch.locomotion().current_name(), "Balance");
  EXPECT_EQ(arch.walking()->plans_completed(), 1);
  for (const auto& c : arch.tci().contacts()) EXPECT_TRUE(c->active());
}

// Terrain (issue 17), late contact: with measured contacts a swing does not end at its planned
// end; the foot's target keeps descending at walking.search_speed below the footstep (1 cm after
// 50 ms at 0.2 m/s), down to max_search_depth, and the swing ends at the tick the contact is
// measured. (The robot is frozen here: only the references move.)
TEST(WalkingController, LateContactSearchesDownAndEndsOnContact) {
  ControlArchitecture arch(humanoid_config());
  InterruptHandler ih(arch);
  WalkingCoordinator& walk = *arch.walking();
  const WalkingConfig& wc = arch.config().walking;
  ASSERT_GT(wc.search_speed, 0.0);
  Eigen::VectorXd q, v;
  standing_state(arch, q, v);
  const char* reason = "";
  double t = 0.0;
  for (int k = 0; k < 1150; ++k, t += 0.001) ASSERT_TRUE(arch.update(t, q, v));
  ASSERT_TRUE(ih.handle("walk-forward", t, &reason)) << reason;
  PlanRequest req;
  ASSERT_TRUE(walk.take_request(req));
  LocomotionPlan plan;
  ASSERT_NO_FATAL_FAILURE(answer(req, plan));
  ASSERT_TRUE(walk.deliver(plan, &reason)) << reason;
  // Run to the first swing with both feet measured in contact.
  for (; arch.locomotion().current_name().find("SingleSupportSwing") == std::string::npos; t += 0.001) {
    walk.set_measured_contacts(true, true);
    ASSERT_TRUE(arch.update(t, q, v));
    ASSERT_LT(t, 5.0);
  }
  const bool left = arch.locomotion().current_name()[0] == 'L';
  const std::string swing = arch.locomotion().current_name();
  const double t_end = walk.swing_end(walk.step());
  const double z_step = walk.footstep(walk.step()).position.z();
  const rpc::wbc::Task& task = *arch.tci().find_task(left ? "l_foot_pos" : "r_foot_pos");
  const double late = 0.05;
  for (; t < t_end + late - 1e-9; t += 0.001) {  // the swinging foot finds no ground
    walk.set_measured_contacts(!left, left);
    ASSERT_TRUE(arch.update(t, q, v));
    ASSERT_EQ(arch.locomotion().current_name(), swing) << "t = " << t;
  }
  const double searched = z_step - task.desired_pos()[2];
  EXPECT_NEAR(searched, wc.search_speed * (t - 0.001 - t_end), 1.5 * wc.search_speed * 0.001);
  EXPECT_NEAR(task.desired_vel()[2], -wc.search_speed, 1e-12);
  walk.set_measured_contacts(true, true);  // the ground, at last
  ASSERT_TRUE(arch.update(t, q, v));
  EXPECT_NE(arch.locomotion().current_name(), swing) << "the contact ends the swing";
  const auto* st = dynamic_cast<const SingleSupportSwingState*>(arch.locomotion().find(swing));
  ASSERT_NE(st, nullptr);
  EXPECT_EQ(st->late_touchdowns(), 1);
}

// Continuous walking in the controller (the planner answered in the same tick, as the lockstep
// handshake makes it): walk-velocity from Balance, a continuation at every touchdown swapped in
// at its splice time, the DCM reference continuous across the splices, walk-stop ends in Balance,
// and every tick (transitions and swaps included) allocation-free.
TEST(WalkingController, WalkVelocityContinuesAtEveryTouchdownAndStopsWithoutAllocating) {
  ControlArchitecture arch(humanoid_config());
  InterruptHandler ih(arch);
  WalkingCoordinator& walk = *arch.walking();
  Eigen::VectorXd q, v;
  standing_state(arch, q, v);
  rpc::planner::PlanBuilder b(planner_config());
  const char* reason = "";
  double t = 0.0;
  for (int k = 0; k < 1100; ++k, t += 0.001) ASSERT_TRUE(arch.update(t, q, v));
  EXPECT_FALSE(ih.handle("walk-stop", t, &reason));
  EXPECT_STREQ(reason, "not walking");
  const double bad[3] = {std::nan(""), 0.0, 0.0};
  EXPECT_FALSE(ih.handle("walk-velocity", bad, 3, t, &reason));
  EXPECT_FALSE(ih.handle("walk-velocity", bad, 2, t, &reason));
  const double vel[3] = {0.2, 0.0, 1.0};  // yaw rate above walking.max_velocity: clamped
  ASSERT_TRUE(ih.handle("walk-velocity", vel, 3, t, &reason)) << reason;
  EXPECT_NE(std::string(reason).find("clamped"), std::string::npos) << reason;
  EXPECT_NEAR(walk.velocity_target().z(), arch.config().walking.max_velocity.z(), 1e-12);
  const double up[3] = {0.02, 0.0, 0.0};  // the console's walk-vx-up adds to the target
  ASSERT_TRUE(ih.handle("walk-vx-up", up, 3, t, &reason)) << reason;
  EXPECT_NEAR(walk.velocity_target().x(), 0.22, 1e-12);
  PlanRequest req;
  LocomotionPlan plan;
  plan.reserve(32, 64 * 32 + 64);
  std::size_t allocations = 0;
  int requests = 0;
  bool stopped = false;
  Eigen::Vector3d last_dcm = Eigen::Vector3d::Zero();
  double worst_jump = 0.0;
  bool had_dcm = false;
  for (; t < 20.0; t += 0.001) {
    if (walk.take_request(req)) {  // the planner, answering at once
      ++requests;
      ASSERT_TRUE(b.build(req, plan)) << plan.reason;
      ASSERT_TRUE(walk.deliver(plan, &reason)) << reason;
    }
    if (!stopped && t > 4.0) {
      ASSERT_TRUE(ih.handle("walk-stop", t, &reason)) << reason;
      stopped = true;
    }
    rpc::test::AllocGuard guard;
    const bool ok = arch.update(t, q, v);
    allocations += guard.count();
    if (guard.count() > 0) ADD_FAILURE() << "allocation at t = " << t << " in " << arch.locomotion().current_name();
    ASSERT_TRUE(ok) << "WBC failed at t = " << t;
    if (walk.walking()) {
      const Eigen::Vector3d x = walk.dcm_des(t);
      if (had_dcm) worst_jump = std::max(worst_jump, (x - last_dcm).norm());
      last_dcm = x;
      had_dcm = true;
    } else {
      had_dcm = false;
    }
    if (stopped && arch.locomotion().current_name() == "Balance" && !walk.walking()) break;
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(arch.locomotion().current_name(), "Balance");
  EXPECT_GE(walk.continuations(), 4) << "one per touchdown over ~2.9 s of walking, then the stop";
  EXPECT_EQ(walk.continuations() + 1, requests) << "every request but the first continued the walk";
  EXPECT_EQ(req.command, rpc::planning::WalkCommand::Stop);
  // the reference moves at most a DCM speed of ~1 m/s per 1 ms tick: no jump at a splice
  EXPECT_LT(worst_jump, 1e-3) << "DCM reference jump";
  EXPECT_FALSE(walk.velocity_mode());
}
