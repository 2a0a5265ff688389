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
#include "rpc/model/kinematics.hpp"
#include "rpc/codec/codec.hpp"
#include "rpc/planner/plan_builder.hpp"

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
}  // namespace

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
  rpc::planner::PlanBuilder b(planner_config());
  rpc::plan_request_t req_msg{};
  rpc::codec::to_msg(req, req_msg);
  rpc::locomotion_plan_t msg{};
  ASSERT_TRUE(build(b, req_msg, msg)) << msg.reason;
  LocomotionPlan plan;
  plan.reserve(32, 64 * 32 + 64);
  ASSERT_TRUE(rpc::codec::from_msg(msg, plan));
  ASSERT_TRUE(arch.walking()->deliver(plan, &reason)) << reason;
  std::set<std::string> visited;
  std::size_t allocations = 0;
  const double t_end = plan.t_end() + 0.1;
  for (; t < t_end; t += 0.001) {
    rpc::test::AllocGuard guard;
    const bool ok = arch.update(t, q, v);
    allocations += guard.count();
    if (guard.count() > 0)
      ADD_FAILURE() << "allocation at t = " << t << " in " << arch.locomotion().current_name();
    ASSERT_TRUE(ok) << "WBC failed at t = " << t << " in " << arch.locomotion().current_name();
    visited.insert(arch.locomotion().current_name());
  }
  EXPECT_EQ(allocations, 0u) << "walking ticks, transitions included";
  for (const char* s :
       {"LeftContactTransitionStart", "RightContactTransitionStart", "LeftSingleSupportSwing",
        "RightSingleSupportSwing", "LeftContactTransitionEnd", "RightContactTransitionEnd"}) {
    EXPECT_EQ(visited.count(s), 1u) << s;
  }
  EXPECT_EQ(arch.locomotion().current_name(), "Balance");
  EXPECT_EQ(arch.walking()->plans_completed(), 1);
  for (const auto& c : arch.tci().contacts()) EXPECT_TRUE(c->active());
}
