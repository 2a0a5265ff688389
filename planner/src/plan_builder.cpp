#include "rpc/planner/plan_builder.hpp"

#include <cmath>
#include <cstdio>

#include "rpc/planning/yaw.hpp"

namespace rpc::planner {

using rpc::planning::DcmState;
using rpc::planning::FootSide;
using rpc::planning::Footstep;
using rpc::planning::HermiteSegment;
using rpc::planning::WalkCommand;

namespace {

bool finite(const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

bool unit_quat(const double* q) {
  return finite(q, 4) &&
         std::abs(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) - 1.0) < 1e-3;
}

Footstep to_footstep(const rpc::pose_t& p, FootSide side) {
  return Footstep(Eigen::Vector3d(p.pos[0], p.pos[1], p.pos[2]),
                  Eigen::Quaterniond(p.quat[0], p.quat[1], p.quat[2], p.quat[3]).normalized(),
                  side);
}

void to_pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, rpc::pose_t& out) {
  for (int k = 0; k < 3; ++k) out.pos[k] = p[k];
  out.quat[0] = q.w();
  out.quat[1] = q.x();
  out.quat[2] = q.y();
  out.quat[3] = q.z();
}

void to_segments(const std::vector<HermiteSegment>& in, std::vector<rpc::hermite_segment_t>& out) {
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    out[i].t0 = in[i].t0;
    out[i].t1 = in[i].t1;
    for (int k = 0; k < 3; ++k) {
      out[i].p0[k] = in[i].p0[k];
      out[i].v0[k] = in[i].v0[k];
      out[i].p1[k] = in[i].p1[k];
      out[i].v1[k] = in[i].v1[k];
    }
  }
}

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

struct CommandName {
  const char* name;
  WalkCommand cmd;
};
constexpr CommandName kCommands[] = {
    {"walk-forward", WalkCommand::Forward},   {"walk-backward", WalkCommand::Backward},
    {"strafe-left", WalkCommand::StrafeLeft}, {"strafe-right", WalkCommand::StrafeRight},
    {"turn-left", WalkCommand::TurnLeft},     {"turn-right", WalkCommand::TurnRight},
    {"step-in-place", WalkCommand::InPlace},
};

}  // namespace

bool parse_walk_command(const std::string& s, WalkCommand& out) {
  for (const CommandName& e : kCommands) {
    if (s == e.name) {
      out = e.cmd;
      return true;
    }
  }
  return false;
}

PlanBuilder::PlanBuilder(const PlannerConfig& cfg)
    : cfg_(cfg), generator_(cfg.footsteps), dcm_(cfg.dcm) {
  dcm_.reserve(cfg_.max_steps + 1);
  steps_.reserve(static_cast<std::size_t>(cfg_.max_steps + 1));
}

bool PlanBuilder::validate(const rpc::plan_request_t& req, std::string& reason) const {
  char buf[160];
  WalkCommand cmd;
  if (!parse_walk_command(req.command, cmd))
    return (reason = "unknown command '" + req.command + "'", false);
  if (req.num_steps < 0 || req.num_steps > cfg_.max_steps) {
    std::snprintf(buf, sizeof buf, "num_steps %d outside [0, %d]", req.num_steps, cfg_.max_steps);
    return (reason = buf, false);
  }
  if (!finite(req.left_sole.pos, 3) || !finite(req.right_sole.pos, 3) || !finite(req.com_pos, 3) ||
      !finite(req.com_vel, 3) || !finite(req.dcm, 3) || !finite(req.base_pos, 3)) {
    return (reason = "non-finite stance, CoM, DCM or base position", false);
  }
  if (!unit_quat(req.left_sole.quat) || !unit_quat(req.right_sole.quat) ||
      !unit_quat(req.base_quat)) {
    return (reason = "stance or base quaternion is not a finite unit quaternion", false);
  }
  const double dx = req.left_sole.pos[0] - req.right_sole.pos[0],
               dy = req.left_sole.pos[1] - req.right_sole.pos[1];
  const double d = std::hypot(dx, dy);
  if (d > cfg_.max_stance_width || d < cfg_.min_stance_width) {
    std::snprintf(buf, sizeof buf, "stance feet %.3f m apart, outside [%.3f, %.3f] m", d,
                  cfg_.min_stance_width, cfg_.max_stance_width);
    return (reason = buf, false);
  }
  if (std::abs(req.left_sole.pos[2] - req.right_sole.pos[2]) > cfg_.max_stance_height_diff) {
    return (reason = "stance feet at different heights (flat ground only)", false);
  }
  if (req.t_plan_start_utime < req.utime)
    return (reason = "plan start before the request time", false);
  return true;
}

bool PlanBuilder::build(const rpc::plan_request_t& req, rpc::locomotion_plan_t& out) {
  out = rpc::locomotion_plan_t();
  out.utime = req.utime;
  out.seq = req.seq;
  out.request_id = req.request_id;
  out.t_plan_start_utime = req.t_plan_start_utime;
  std::string reason;
  out.accepted = validate(req, reason);
  if (out.accepted) fill_plan(req, out);
  if (!out.accepted) {
    out.reason = reason.empty() ? dcm_.error() : reason;
    out.num_footsteps = out.num_phases = out.num_dcm_segments = out.num_com_segments = 0;
    out.footsteps.clear();
    out.phases.clear();
    out.dcm.clear();
    out.com.clear();
  }
  if (!out.accepted)
    to_pose(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), out.final_pelvis);
  return out.accepted;
}

void PlanBuilder::fill_plan(const rpc::plan_request_t& req, rpc::locomotion_plan_t& out) {
  WalkCommand cmd;
  parse_walk_command(req.command, cmd);
  const Footstep left = to_footstep(req.left_sole, FootSide::Left);
  const Footstep right = to_footstep(req.right_sole, FootSide::Right);
  int n = req.num_steps;
  if (n == 0 && cmd == WalkCommand::InPlace && cfg_.in_place_steps > 0) n = cfg_.in_place_steps;
  if (n > 0 && n != cfg_.footsteps.num_steps) {
    rpc::planning::FootstepConfig fc = cfg_.footsteps;
    fc.num_steps = n;
    rpc::planning::FootstepGenerator(fc).generate(cmd, left, right, steps_);
  } else {
    generator_.generate(cmd, left, right, steps_);
  }
  DcmState s;
  s.com = Eigen::Vector3d(req.com_pos[0], req.com_pos[1], req.com_pos[2]);
  s.dcm = Eigen::Vector3d(req.dcm[0], req.dcm[1], req.dcm[2]);
  s.dcm_vel.setZero();
  if (!dcm_.plan(0.0, s, left, right, steps_)) {
    out.accepted = false;
    return;
  }
  out.duration = dcm_.total_duration();
  out.omega = dcm_.omega();
  out.num_footsteps = static_cast<int16_t>(steps_.size());
  out.footsteps.resize(steps_.size());
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    out.footsteps[i].side =
        steps_[i].side == FootSide::Left ? rpc::footstep_t::SIDE_LEFT : rpc::footstep_t::SIDE_RIGHT;
    to_pose(steps_[i].position, steps_[i].orientation, out.footsteps[i].sole);
  }
  const auto& ph = dcm_.phases();
  out.num_phases = static_cast<int16_t>(ph.size());
  out.phases.resize(ph.size());
  for (std::size_t i = 0; i < ph.size(); ++i) {
    out.phases[i].t_start = ph[i].t_start;
    out.phases[i].duration = ph[i].duration;
    out.phases[i].type = static_cast<int8_t>(ph[i].type);
    out.phases[i].footstep_index = static_cast<int16_t>(ph[i].is_swing() ? ph[i].step_index : -1);
  }
  dcm_.export_dcm_segments(cfg_.segment_resolution, segs_);
  to_segments(segs_, out.dcm);
  out.num_dcm_segments = static_cast<int16_t>(out.dcm.size());
  dcm_.export_com_segments(cfg_.segment_resolution, segs_);
  to_segments(segs_, out.com);
  out.num_com_segments = static_cast<int16_t>(out.com.size());
  fill_final_pelvis(req, out);
}

void PlanBuilder::fill_final_pelvis(const rpc::plan_request_t& req,
                                    rpc::locomotion_plan_t& out) const {
  const Eigen::Isometry3d M0 = mid_feet(to_footstep(req.left_sole, FootSide::Left),
                                        to_footstep(req.right_sole, FootSide::Right));
  const Eigen::Isometry3d M1 = mid_feet(dcm_.final_left(), dcm_.final_right());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(req.base_pos[0], req.base_pos[1], req.base_pos[2]);
  X.linear() =
      Eigen::Quaterniond(req.base_quat[0], req.base_quat[1], req.base_quat[2], req.base_quat[3])
          .normalized()
          .toRotationMatrix();
  const Eigen::Isometry3d Xf = M1 * M0.inverse() * X;
  to_pose(Xf.translation(), Eigen::Quaterniond(Xf.linear()), out.final_pelvis);
}

}  // namespace rpc::planner
