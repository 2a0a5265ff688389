#include "rpc/codec/codec.hpp"

#include <cmath>

namespace rpc::codec {
namespace {

using rpc::interface::GroundTruth;
using rpc::interface::JointCommand;
using rpc::interface::RobotState;
using rpc::interface::SensorData;

void put3(const Eigen::Vector3d& v, double* out) {
  for (int k = 0; k < 3; ++k) out[k] = v[k];
}
Eigen::Vector3d get3(const double* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
void put_quat(const Eigen::Quaterniond& q, double* out) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}
Eigen::Quaterniond get_quat(const double* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

// `n` entries of `v` (a wire array) into `out` (already of size n).
bool copy_in(const std::vector<double>& v, int n, Eigen::VectorXd& out) {
  if (n < 0 || static_cast<int>(v.size()) < n || out.size() != n) return false;
  for (int i = 0; i < n; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return true;
}
void copy_out(const Eigen::VectorXd& in, std::vector<double>& v) {
  v.resize(static_cast<std::size_t>(in.size()));
  for (Eigen::Index i = 0; i < in.size(); ++i) v[static_cast<std::size_t>(i)] = in[i];
}

void put_pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, rpc::pose_t& out) {
  put3(p, out.pos);
  put_quat(q, out.quat);
}

void put_segments(const std::vector<rpc::planning::HermiteSegment>& in, std::vector<rpc::hermite_segment_t>& out) {
  out.resize(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    out[i].t0 = in[i].t0;
    out[i].t1 = in[i].t1;
    put3(in[i].p0, out[i].p0);
    put3(in[i].v0, out[i].v0);
    put3(in[i].p1, out[i].p1);
    put3(in[i].v1, out[i].v1);
  }
}

bool get_segments(const std::vector<rpc::hermite_segment_t>& in, int n, std::vector<rpc::planning::HermiteSegment>& out) {
  if (n < 0 || static_cast<int>(in.size()) < n) return false;
  out.clear();
  for (int i = 0; i < n; ++i) {
    const auto& s = in[static_cast<std::size_t>(i)];
    rpc::planning::HermiteSegment h;
    h.t0 = s.t0;
    h.t1 = s.t1;
    h.p0 = get3(s.p0);
    h.v0 = get3(s.v0);
    h.p1 = get3(s.p1);
    h.v1 = get3(s.v1);
    out.push_back(h);
  }
  return true;
}

}  // namespace

int64_t utime_of(double s) { return static_cast<int64_t>(std::llround(s * 1e6)); }

// ---- SENSORS --------------------------------------------------------------------------------
bool from_msg(const rpc::sensors_t& m, SensorData& out) {
  const int nj = m.num_joints, nf = m.num_feet;
  if (nj != out.num_joints() || nf != out.num_feet() || static_cast<int>(m.foot_wrench.size()) < nf) return false;
  if (!copy_in(m.q, nj, out.q) || !copy_in(m.qd, nj, out.qd) || !copy_in(m.tau, nj, out.tau)) return false;
  for (int f = 0; f < nf; ++f) {
    const auto& w = m.foot_wrench[static_cast<std::size_t>(f)];
    if (w.size() != 6) return false;
    for (int k = 0; k < 6; ++k) out.foot_wrench_S(k, f) = w[static_cast<std::size_t>(k)];
  }
  out.utime = m.utime;
  out.seq = m.seq;
  out.imu_quat_WI = get_quat(m.imu_quat);
  out.imu_gyro_I = get3(m.imu_gyro);
  out.imu_accel_I = get3(m.imu_accel);
  if (!rpc::interface::valid_bridge_mode(m.bridge_mode)) return false;
  out.bridge_mode = static_cast<rpc::interface::BridgeMode>(m.bridge_mode);
  return true;
}

void to_msg(const SensorData& in, rpc::sensors_t& m) {
  m.utime = in.utime;
  m.seq = in.seq;
  m.num_joints = static_cast<int16_t>(in.num_joints());
  copy_out(in.q, m.q);
  copy_out(in.qd, m.qd);
  copy_out(in.tau, m.tau);
  put_quat(in.imu_quat_WI, m.imu_quat);
  put3(in.imu_gyro_I, m.imu_gyro);
  put3(in.imu_accel_I, m.imu_accel);
  m.num_feet = static_cast<int8_t>(in.num_feet());
  m.foot_wrench.resize(static_cast<std::size_t>(in.num_feet()));
  for (int f = 0; f < in.num_feet(); ++f) {
    auto& w = m.foot_wrench[static_cast<std::size_t>(f)];
    w.resize(6);
    for (int k = 0; k < 6; ++k) w[static_cast<std::size_t>(k)] = in.foot_wrench_S(k, f);
  }
  m.bridge_mode = static_cast<int8_t>(in.bridge_mode);
}

// ---- STATE ----------------------------------------------------------------------------------
bool from_msg(const rpc::state_t& m, RobotState& out) {
  const int nj = m.num_joints, nf = m.num_feet;
  if (nj != out.num_joints() || nf != out.num_feet() || static_cast<int>(m.foot_contact.size()) < nf) return false;
  if (!copy_in(m.q, nj, out.q) || !copy_in(m.qd, nj, out.qd)) return false;
  for (int f = 0; f < nf; ++f) out.foot_contact[static_cast<std::size_t>(f)] = m.foot_contact[static_cast<std::size_t>(f)] ? 1 : 0;
  out.utime = m.utime;
  out.seq = m.seq;
  out.base_pos_W = get3(m.base_pos);
  out.base_quat_WB = get_quat(m.base_quat);
  out.base_lin_vel_W = get3(m.base_lin_vel);
  out.base_ang_vel_W = get3(m.base_ang_vel);
  out.com_W = get3(m.com_pos);
  out.com_vel_W = get3(m.com_vel);
  out.dcm_W = get3(m.dcm);
  out.estimator = static_cast<rpc::interface::EstimatorKind>(m.estimator);
  out.rejected_inputs = m.rejected_inputs;
  return true;
}

void to_msg(const RobotState& in, rpc::state_t& m) {
  m.utime = in.utime;
  m.seq = in.seq;
  put3(in.base_pos_W, m.base_pos);
  put_quat(in.base_quat_WB, m.base_quat);
  put3(in.base_lin_vel_W, m.base_lin_vel);
  put3(in.base_ang_vel_W, m.base_ang_vel);
  m.num_joints = static_cast<int16_t>(in.num_joints());
  copy_out(in.q, m.q);
  copy_out(in.qd, m.qd);
  m.num_feet = static_cast<int8_t>(in.num_feet());
  m.foot_contact.resize(in.foot_contact.size());
  for (std::size_t f = 0; f < in.foot_contact.size(); ++f) m.foot_contact[f] = in.foot_contact[f] != 0;
  put3(in.com_W, m.com_pos);
  put3(in.com_vel_W, m.com_vel);
  put3(in.dcm_W, m.dcm);
  m.estimator = static_cast<int8_t>(in.estimator);
  m.rejected_inputs = in.rejected_inputs;
}

// ---- GROUND_TRUTH ---------------------------------------------------------------------------
bool from_msg(const rpc::ground_truth_t& m, GroundTruth& out) {
  const int nf = m.num_feet;
  if (nf != out.num_feet() || static_cast<int>(m.foot_contact.size()) < nf ||
      static_cast<int>(m.foot_force_world.size()) < nf) {
    return false;
  }
  for (int f = 0; f < nf; ++f) {
    const auto i = static_cast<std::size_t>(f);
    out.foot_contact[i] = m.foot_contact[i] ? 1 : 0;
    if (m.foot_force_world[i].size() != 3) return false;
    for (int k = 0; k < 3; ++k) out.foot_force_W(k, f) = m.foot_force_world[i][static_cast<std::size_t>(k)];
  }
  out.utime = m.utime;
  out.seq = m.seq;
  out.base_pos_W = get3(m.base_pos);
  out.base_quat_WB = get_quat(m.base_quat);
  out.base_lin_vel_W = get3(m.base_lin_vel);
  out.base_ang_vel_W = get3(m.base_ang_vel);
  out.com_W = get3(m.com_pos);
  out.com_vel_W = get3(m.com_vel);
  out.num_other_contacts = m.num_other_contacts;
  return true;
}

void to_msg(const GroundTruth& in, rpc::ground_truth_t& m) {
  m.utime = in.utime;
  m.seq = in.seq;
  put3(in.base_pos_W, m.base_pos);
  put_quat(in.base_quat_WB, m.base_quat);
  put3(in.base_lin_vel_W, m.base_lin_vel);
  put3(in.base_ang_vel_W, m.base_ang_vel);
  put3(in.com_W, m.com_pos);
  put3(in.com_vel_W, m.com_vel);
  const int nf = in.num_feet();
  m.num_feet = static_cast<int8_t>(nf);
  m.foot_contact.resize(static_cast<std::size_t>(nf));
  m.foot_force_world.resize(static_cast<std::size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const auto i = static_cast<std::size_t>(f);
    m.foot_contact[i] = in.foot_contact[i] != 0;
    m.foot_force_world[i].resize(3);
    for (int k = 0; k < 3; ++k) m.foot_force_world[i][static_cast<std::size_t>(k)] = in.foot_force_W(k, f);
  }
  m.num_other_contacts = static_cast<int16_t>(in.num_other_contacts);
}

// ---- JOINT_COMMAND --------------------------------------------------------------------------
bool from_msg(const rpc::joint_command_t& m, JointCommand& out) {
  const int n = m.num_joints;
  if (n != out.num_joints()) return false;
  if (!copy_in(m.q_des, n, out.q_des) || !copy_in(m.qd_des, n, out.qd_des) || !copy_in(m.kp, n, out.kp) ||
      !copy_in(m.kd, n, out.kd) || !copy_in(m.tau_ff, n, out.tau_ff)) {
    return false;
  }
  if (m.mode != rpc::joint_command_t::MODE_RUN && m.mode != rpc::joint_command_t::MODE_DAMPING) return false;
  out.utime = m.utime;
  out.seq = m.seq;
  out.damping = m.mode == rpc::joint_command_t::MODE_DAMPING;
  return true;
}

void to_msg(const JointCommand& in, rpc::joint_command_t& m) {
  m.utime = in.utime;
  m.seq = in.seq;
  m.num_joints = static_cast<int16_t>(in.num_joints());
  copy_out(in.q_des, m.q_des);
  copy_out(in.qd_des, m.qd_des);
  copy_out(in.kp, m.kp);
  copy_out(in.kd, m.kd);
  copy_out(in.tau_ff, m.tau_ff);
  m.mode = in.damping ? rpc::joint_command_t::MODE_DAMPING : rpc::joint_command_t::MODE_RUN;
}

// ---- PLAN_REQUEST ---------------------------------------------------------------------------
bool from_msg(const rpc::plan_request_t& m, rpc::planning::PlanRequest& out) {
  if (!rpc::planning::parse_walk_command(m.command.c_str(), out.command)) return false;
  out.request_id = m.request_id;
  out.seq = m.seq;
  out.num_steps = m.num_steps;
  out.t_request = seconds(m.utime);
  out.t_start = seconds(m.t_plan_start_utime);
  out.left_pos = get3(m.left_sole.pos);
  out.left_quat = get_quat(m.left_sole.quat);
  out.right_pos = get3(m.right_sole.pos);
  out.right_quat = get_quat(m.right_sole.quat);
  out.com = get3(m.com_pos);
  out.com_vel = get3(m.com_vel);
  out.dcm = get3(m.dcm);
  out.base_pos = get3(m.base_pos);
  out.base_quat = get_quat(m.base_quat);
  out.continue_from = m.continue_from;
  out.t_transfer = m.t_transfer;
  out.dcm_vel = get3(m.dcm_vel);
  out.velocity = get3(m.velocity);
  out.ground_normal = get3(m.ground_normal);
  return true;
}

void to_msg(const rpc::planning::PlanRequest& in, rpc::plan_request_t& m) {
  m.utime = utime_of(in.t_request);
  m.seq = in.seq;
  m.request_id = in.request_id;
  m.command = rpc::planning::to_string(in.command);
  m.num_steps = static_cast<int16_t>(in.num_steps);
  put_pose(in.left_pos, in.left_quat, m.left_sole);
  put_pose(in.right_pos, in.right_quat, m.right_sole);
  put3(in.com, m.com_pos);
  put3(in.com_vel, m.com_vel);
  put3(in.dcm, m.dcm);
  put3(in.base_pos, m.base_pos);
  put_quat(in.base_quat, m.base_quat);
  m.t_plan_start_utime = utime_of(in.t_start);
  m.continue_from = static_cast<int8_t>(in.continue_from);
  m.t_transfer = in.t_transfer;
  put3(in.dcm_vel, m.dcm_vel);
  put3(in.velocity, m.velocity);
  put3(in.ground_normal, m.ground_normal);
}

// ---- LOCOMOTION_PLAN ------------------------------------------------------------------------
bool from_msg(const rpc::locomotion_plan_t& m, rpc::planning::LocomotionPlan& p) {
  if (m.num_footsteps < 0 || static_cast<int>(m.footsteps.size()) < m.num_footsteps || m.num_phases < 0 ||
      static_cast<int>(m.phases.size()) < m.num_phases) {
    return false;
  }
  p.request_id = m.request_id;
  p.seq = m.seq;
  p.accepted = m.accepted;
  p.reason = m.reason;
  p.t_start = seconds(m.t_plan_start_utime);
  p.duration = m.duration;
  p.omega = m.omega;
  p.footsteps.clear();
  for (int i = 0; i < m.num_footsteps; ++i) {
    const auto& f = m.footsteps[static_cast<std::size_t>(i)];
    p.footsteps.emplace_back(get3(f.sole.pos), get_quat(f.sole.quat).normalized(),
                             f.side == rpc::footstep_t::SIDE_LEFT ? rpc::planning::FootSide::Left
                                                                  : rpc::planning::FootSide::Right);
  }
  p.phases.clear();
  for (int i = 0; i < m.num_phases; ++i) {
    const auto& ph = m.phases[static_cast<std::size_t>(i)];
    if (ph.type < rpc::contact_phase_t::INITIAL_TRANSFER || ph.type > rpc::contact_phase_t::FINAL_SETTLE) return false;
    rpc::planning::ContactPhase c;
    c.type = static_cast<rpc::planning::PhaseType>(ph.type);
    c.t_start = ph.t_start;
    c.duration = ph.duration;
    c.step_index = ph.footstep_index;
    p.phases.push_back(c);
  }
  if (!get_segments(m.dcm, m.num_dcm_segments, p.dcm) || !get_segments(m.com, m.num_com_segments, p.com)) return false;
  p.final_pelvis_pos = get3(m.final_pelvis.pos);
  p.final_pelvis_quat = get_quat(m.final_pelvis.quat);
  return true;
}

void to_msg(const rpc::planning::LocomotionPlan& p, rpc::locomotion_plan_t& m) {
  m.utime = utime_of(p.t_start);
  m.seq = p.seq;
  m.request_id = p.request_id;
  m.accepted = p.accepted;
  m.reason = p.reason;
  m.t_plan_start_utime = utime_of(p.t_start);
  m.duration = p.duration;
  m.omega = p.omega;
  m.num_footsteps = static_cast<int16_t>(p.footsteps.size());
  m.footsteps.resize(p.footsteps.size());
  for (std::size_t i = 0; i < p.footsteps.size(); ++i) {
    m.footsteps[i].side =
        p.footsteps[i].side == rpc::planning::FootSide::Left ? rpc::footstep_t::SIDE_LEFT : rpc::footstep_t::SIDE_RIGHT;
    put_pose(p.footsteps[i].position, p.footsteps[i].orientation, m.footsteps[i].sole);
  }
  m.num_phases = static_cast<int16_t>(p.phases.size());
  m.phases.resize(p.phases.size());
  for (std::size_t i = 0; i < p.phases.size(); ++i) {
    m.phases[i].t_start = p.phases[i].t_start;
    m.phases[i].duration = p.phases[i].duration;
    m.phases[i].type = static_cast<int8_t>(p.phases[i].type);
    m.phases[i].footstep_index = static_cast<int16_t>(p.phases[i].step_index);
  }
  put_segments(p.dcm, m.dcm);
  m.num_dcm_segments = static_cast<int16_t>(m.dcm.size());
  put_segments(p.com, m.com);
  m.num_com_segments = static_cast<int16_t>(m.com.size());
  put_pose(p.final_pelvis_pos, p.final_pelvis_quat, m.final_pelvis);
}

}  // namespace rpc::codec
