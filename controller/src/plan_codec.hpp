// Conversions between the controller's plain walking data and the LCM messages
// (process-shell side only: the rpc_controller library never sees LCM types).
//   to_message(PlanRequest)   -> plan_request_t   (poses as pose_t, quaternions w,x,y,z)
//   from_message(locomotion_plan_t, LocomotionPlan&)  (into reserved storage; times
//   stay relative to t_plan_start, which becomes LocomotionPlan::t_start in s)
#pragma once

#include "rpc/controller/locomotion_plan.hpp"
#include "rpc/controller/plan_request.hpp"
#include "rpc/locomotion_plan_t.hpp"
#include "rpc/plan_request_t.hpp"

namespace rpc::controller {

inline void to_pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, rpc::pose_t& out) {
  for (int k = 0; k < 3; ++k) out.pos[k] = p[k];
  out.quat[0] = q.w();
  out.quat[1] = q.x();
  out.quat[2] = q.y();
  out.quat[3] = q.z();
}

inline rpc::plan_request_t to_message(const PlanRequest& r, int64_t seq) {
  rpc::plan_request_t m;
  m.utime = static_cast<int64_t>(std::llround(r.t_request * 1e6));
  m.seq = seq;
  m.request_id = r.request_id;
  m.command = r.command;
  m.num_steps = static_cast<int16_t>(r.num_steps);
  to_pose(r.left_pos, r.left_quat, m.left_sole);
  to_pose(r.right_pos, r.right_quat, m.right_sole);
  for (int k = 0; k < 3; ++k) {
    m.com_pos[k] = r.com[k];
    m.com_vel[k] = r.com_vel[k];
    m.dcm[k] = r.dcm[k];
    m.base_pos[k] = r.base_pos[k];
  }
  m.base_quat[0] = r.base_quat.w();
  m.base_quat[1] = r.base_quat.x();
  m.base_quat[2] = r.base_quat.y();
  m.base_quat[3] = r.base_quat.z();
  m.t_plan_start_utime = static_cast<int64_t>(std::llround(r.t_start * 1e6));
  return m;
}

inline void from_segments(const std::vector<rpc::hermite_segment_t>& in, int n,
                          std::vector<rpc::planning::HermiteSegment>& out) {
  out.clear();
  for (int i = 0; i < n && i < static_cast<int>(in.size()); ++i) {
    const auto& s = in[static_cast<std::size_t>(i)];
    rpc::planning::HermiteSegment h;
    h.t0 = s.t0;
    h.t1 = s.t1;
    h.p0 = Eigen::Vector3d(s.p0[0], s.p0[1], s.p0[2]);
    h.v0 = Eigen::Vector3d(s.v0[0], s.v0[1], s.v0[2]);
    h.p1 = Eigen::Vector3d(s.p1[0], s.p1[1], s.p1[2]);
    h.v1 = Eigen::Vector3d(s.v1[0], s.v1[1], s.v1[2]);
    out.push_back(h);
  }
}

inline void from_message(const rpc::locomotion_plan_t& m, LocomotionPlan& p) {
  p.request_id = m.request_id;
  p.t_start = static_cast<double>(m.t_plan_start_utime) * 1e-6;
  p.duration = m.duration;
  p.omega = m.omega;
  p.footsteps.clear();
  for (int i = 0; i < m.num_footsteps; ++i) {
    const auto& f = m.footsteps[static_cast<std::size_t>(i)];
    p.footsteps.emplace_back(
        Eigen::Vector3d(f.sole.pos[0], f.sole.pos[1], f.sole.pos[2]),
        Eigen::Quaterniond(f.sole.quat[0], f.sole.quat[1], f.sole.quat[2], f.sole.quat[3])
            .normalized(),
        f.side == rpc::footstep_t::SIDE_LEFT ? rpc::planning::FootSide::Left
                                             : rpc::planning::FootSide::Right);
  }
  p.phases.clear();
  for (int i = 0; i < m.num_phases; ++i) {
    const auto& ph = m.phases[static_cast<std::size_t>(i)];
    rpc::planning::ContactPhase c;
    c.type = static_cast<rpc::planning::PhaseType>(ph.type);
    c.t_start = ph.t_start;
    c.duration = ph.duration;
    c.step_index = ph.footstep_index;
    p.phases.push_back(c);
  }
  from_segments(m.dcm, m.num_dcm_segments, p.dcm);
  from_segments(m.com, m.num_com_segments, p.com);
  p.final_pelvis_pos =
      Eigen::Vector3d(m.final_pelvis.pos[0], m.final_pelvis.pos[1], m.final_pelvis.pos[2]);
  p.final_pelvis_quat = Eigen::Quaterniond(m.final_pelvis.quat[0], m.final_pelvis.quat[1],
                                           m.final_pelvis.quat[2], m.final_pelvis.quat[3]);
}

}  // namespace rpc::controller
