#include "rpc/planner/plan_builder.hpp"

#include <cmath>
#include <cstdio>

#include "rpc/planning/yaw.hpp"

namespace rpc::planner {

using rpc::planning::DcmState;
using rpc::planning::FootSide;
using rpc::planning::Footstep;
using rpc::planning::LocomotionPlan;
using rpc::planning::PlanRequest;
using rpc::planning::WalkCommand;

namespace {

bool unit(const Eigen::Quaterniond& q) { return q.coeffs().allFinite() && std::abs(q.norm() - 1.0) < 1e-3; }

/// Mid-feet frame: midpoint of the soles, mean yaw.
Eigen::Isometry3d mid_feet(const Footstep& l, const Footstep& r) {
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  M.translation() = 0.5 * (l.position + r.position);
  M.linear() =
      rpc::planning::yaw_quaternion(rpc::planning::mean_yaw(rpc::planning::yaw_of(l.orientation),
                                                            rpc::planning::yaw_of(r.orientation)))
          .toRotationMatrix();
  return M;
}

Footstep left_of(const PlanRequest& r) { return Footstep(r.left_pos, r.left_quat.normalized(), FootSide::Left); }
Footstep right_of(const PlanRequest& r) { return Footstep(r.right_pos, r.right_quat.normalized(), FootSide::Right); }

}  // namespace

PlanBuilder::PlanBuilder(const PlannerConfig& cfg)
    : cfg_(cfg), generator_(cfg.footsteps), dcm_(cfg.dcm) {
  dcm_.reserve(cfg_.max_steps + 1);
  steps_.reserve(static_cast<std::size_t>(cfg_.max_steps + 1));
}

bool PlanBuilder::validate(const PlanRequest& req, std::string& reason) const {
  char buf[160];
  if (req.num_steps < 0 || req.num_steps > cfg_.max_steps) {
    std::snprintf(buf, sizeof buf, "num_steps %d outside [0, %d]", req.num_steps, cfg_.max_steps);
    return (reason = buf, false);
  }
  if (!req.left_pos.allFinite() || !req.right_pos.allFinite() || !req.com.allFinite() ||
      !req.com_vel.allFinite() || !req.dcm.allFinite() || !req.base_pos.allFinite()) {
    return (reason = "non-finite stance, CoM, DCM or base position", false);
  }
  if (!unit(req.left_quat) || !unit(req.right_quat) || !unit(req.base_quat)) {
    return (reason = "stance or base quaternion is not a finite unit quaternion", false);
  }
  const double d = (req.left_pos - req.right_pos).head<2>().norm();
  if (d > cfg_.max_stance_width || d < cfg_.min_stance_width) {
    std::snprintf(buf, sizeof buf, "stance feet %.3f m apart, outside [%.3f, %.3f] m", d,
                  cfg_.min_stance_width, cfg_.max_stance_width);
    return (reason = buf, false);
  }
  if (std::abs(req.left_pos.z() - req.right_pos.z()) > cfg_.max_stance_height_diff) {
    std::snprintf(buf, sizeof buf, "stance feet %.3f m apart in height, more than max_stance_height_diff %.3f m",
                  std::abs(req.left_pos.z() - req.right_pos.z()), cfg_.max_stance_height_diff);
    return (reason = buf, false);
  }
  if (!req.ground_normal.allFinite() ||
      (!req.ground_normal.isZero(0.0) && !(req.ground_normal.z() > cfg_.min_ground_normal_z * req.ground_normal.norm()))) {
    std::snprintf(buf, sizeof buf, "ground normal (%.3f, %.3f, %.3f): a slope beyond max_slope", req.ground_normal.x(),
                  req.ground_normal.y(), req.ground_normal.z());
    return (reason = buf, false);
  }
  if (!std::isfinite(req.t_start) || !std::isfinite(req.t_request) || req.t_start < req.t_request) {
    return (reason = "plan start before the request time", false);
  }
  if (!req.dcm_vel.allFinite() || !req.velocity.allFinite() || !std::isfinite(req.t_transfer) ||
      req.t_transfer < 0.0) {
    return (reason = "non-finite DCM velocity or walk velocity, or negative transfer time", false);
  }
  if (req.continue_from < PlanRequest::kStanding || req.continue_from > PlanRequest::kRightLanded) {
    return (reason = "continue_from must be 0 (standing), 1 (left landed) or 2 (right landed)", false);
  }
  if (req.command == WalkCommand::Stop && req.continue_from == PlanRequest::kStanding) {
    return (reason = "walk-stop continues a walk: continue_from must name the foot that landed", false);
  }
  if (req.command == WalkCommand::Velocity) {
    const double T = cfg_.dcm.t_ss + cfg_.dcm.t_ds;
    const double lateral = cfg_.footsteps.step_width - cfg_.footsteps.min_separation;
    if (std::abs(req.velocity.x()) * T > cfg_.max_step_length + 1e-9 ||
        std::abs(req.velocity.y()) * T > lateral + 1e-9 || std::abs(req.velocity.z()) * T > cfg_.max_step_turn + 1e-9) {
      std::snprintf(buf, sizeof buf,
                    "walk velocity (%.3f, %.3f, %.3f) needs steps beyond (%.3f m, %.3f m, %.3f rad) per %.2f s",
                    req.velocity.x(), req.velocity.y(), req.velocity.z(), cfg_.max_step_length, lateral,
                    cfg_.max_step_turn, T);
      return (reason = buf, false);
    }
  }
  return true;
}

bool PlanBuilder::build(const PlanRequest& req, LocomotionPlan& out) {
  out = LocomotionPlan();
  out.request_id = req.request_id;
  out.seq = req.seq;
  out.t_start = req.t_start;
  std::string reason;
  out.accepted = validate(req, reason);
  if (out.accepted) fill_plan(req, out);
  if (!out.accepted) {
    out.reason = reason.empty() ? dcm_.error() : reason;
    out.footsteps.clear();
    out.phases.clear();
    out.dcm.clear();
    out.com.clear();
    out.duration = 0.0;
  }
  return out.accepted;
}

void PlanBuilder::increments(const PlanRequest& req, double& dx, double& dy, double& dyaw, int& n) const {
  generator_.increment(req.command, dx, dy, dyaw);
  n = req.num_steps > 0 ? req.num_steps : cfg_.footsteps.num_steps;
  if (req.command == WalkCommand::InPlace && req.num_steps == 0 && cfg_.in_place_steps > 0) n = cfg_.in_place_steps;
  if (req.command == WalkCommand::Velocity) {
    const double T = cfg_.dcm.t_ss + cfg_.dcm.t_ds;
    dx = req.velocity.x() * T;
    dy = req.velocity.y() * T;
    dyaw = req.velocity.z() * T;
    n = req.num_steps > 0 ? req.num_steps : cfg_.velocity_horizon;
  }
  if (req.command == WalkCommand::Stop) n = 0;
}

void PlanBuilder::fill_plan(const PlanRequest& req, LocomotionPlan& out) {
  const WalkCommand cmd = req.command;
  const Footstep left = left_of(req), right = right_of(req);
  double dx, dy, dyaw;
  int n;
  increments(req, dx, dy, dyaw, n);
  if (req.continue_from != PlanRequest::kStanding) {  // continuing a walk from the foot that landed last
    generator_.generate_continuation(dx, dy, dyaw, n, req.continue_from == PlanRequest::kLeftLanded ? left : right,
                                     req.ground_normal, steps_);
  } else {
    const rpc::planning::FootSide first = cmd == WalkCommand::Velocity ? generator_.first_swing(dx, dy, dyaw, left, right)
                                                                       : generator_.first_swing(cmd, left, right);
    generator_.generate_increments(dx, dy, dyaw, n, first, left, right, steps_);
  }
  DcmState s;
  s.com = req.com;
  s.dcm = req.dcm;
  s.dcm_vel = req.dcm_vel;
  if (!dcm_.plan(0.0, s, left, right, steps_, req.t_transfer)) {
    out.accepted = false;
    return;
  }
  out.duration = dcm_.total_duration();
  out.omega = dcm_.omega();
  out.footsteps = steps_;
  out.phases.clear();
  for (const auto& ph : dcm_.phases()) {
    rpc::planning::ContactPhase c = ph;
    if (!c.is_swing()) c.step_index = -1;
    out.phases.push_back(c);
  }
  dcm_.export_dcm_segments(cfg_.segment_resolution, out.dcm);
  dcm_.export_com_segments(cfg_.segment_resolution, out.com);
  fill_final_pelvis(req, out);
}

void PlanBuilder::fill_final_pelvis(const PlanRequest& req, LocomotionPlan& out) const {
  const Eigen::Isometry3d M0 = mid_feet(left_of(req), right_of(req));
  const Eigen::Isometry3d M1 = mid_feet(dcm_.final_left(), dcm_.final_right());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = req.base_pos;
  X.linear() = req.base_quat.normalized().toRotationMatrix();
  const Eigen::Isometry3d Xf = M1 * M0.inverse() * X;
  out.final_pelvis_pos = Xf.translation();
  out.final_pelvis_quat = Eigen::Quaterniond(Xf.linear());
}

}  // namespace rpc::planner
