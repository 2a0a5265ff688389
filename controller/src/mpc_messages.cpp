#include "rpc/controller/mpc_messages.hpp"

#include <cmath>

namespace rpc::controller {

namespace {

using V = std::vector<double>;

bool finite(const V& v) {
  for (const double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

template <std::size_t N>
bool finite(const double (&v)[N]) {
  for (const double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

}  // namespace

void size_mpc_plan(rpc::mpc_plan_t& p, int horizon, double dt, int nc) {
  const auto N = static_cast<std::size_t>(horizon), n = static_cast<std::size_t>(nc);
  p.horizon = horizon;
  p.dt = dt;
  p.num_contacts = static_cast<int8_t>(nc);
  p.force.assign(N, std::vector<V>(n, V(3, 0.0)));
  p.moment.assign(N, std::vector<V>(n, V(3, 0.0)));
  p.contact.assign(N, std::vector<int8_t>(n, 0));
  p.com_pos.assign(N, V(3, 0.0));
  p.com_vel.assign(N, V(3, 0.0));
  p.base_rpy.assign(N, V(3, 0.0));
  p.foot_target.assign(n, V(3, 0.0));
}

void fill_mpc_plan(const rpc::mpc::LocomotionMpc& loco, const Eigen::Vector3d& command, rpc::mpc_plan_t& p) {
  const rpc::mpc::MpcSolution& sol = loco.solution();
  const rpc::mpc::MpcProblem& pb = loco.problem();
  for (int k = 0; k < p.horizon; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    for (int c = 0; c < p.num_contacts; ++c) {
      const auto cu = static_cast<std::size_t>(c);
      const auto w = sol.wrench_at(k, c);
      for (int a = 0; a < 3; ++a) {
        p.force[ku][cu][static_cast<std::size_t>(a)] = w[a];
        p.moment[ku][cu][static_cast<std::size_t>(a)] = w[3 + a];
      }
      p.contact[ku][cu] = pb.contact(k, c) ? 1 : 0;
    }
    for (int a = 0; a < 3; ++a) {
      const auto au = static_cast<std::size_t>(a);
      p.com_pos[ku][au] = sol.states(rpc::mpc::kPos + a, k + 1);
      p.com_vel[ku][au] = sol.states(rpc::mpc::kVel + a, k + 1);
      p.base_rpy[ku][au] = sol.states(rpc::mpc::kTheta + a, k + 1);
    }
  }
  for (int c = 0; c < p.num_contacts; ++c) {
    for (int a = 0; a < 3; ++a) p.foot_target[static_cast<std::size_t>(c)][static_cast<std::size_t>(a)] = loco.foot_target(c)[a];
  }
  for (int a = 0; a < 3; ++a) p.velocity_command[a] = command[a];
  p.solve_time_us = loco.mpc().last_solve_us();
  p.build_time_us = loco.mpc().last_build_us();
  p.status = static_cast<int8_t>(sol.status);
}

const char* plan_from_msg(const rpc::mpc_plan_t& m, int horizon, int nc, MpcPlanView& out) {
  if (m.horizon != horizon || m.num_contacts != nc) return "MPC_PLAN refused: horizon or contact count is not the config's";
  if (horizon < 2) return "MPC_PLAN refused: horizon < 2";
  const auto N = static_cast<std::size_t>(horizon), n = static_cast<std::size_t>(nc);
  if (m.force.size() != N || m.moment.size() != N || m.com_pos.size() != N || m.com_vel.size() != N ||
      m.foot_target.size() != n) {
    return "MPC_PLAN refused: array sizes do not match the counts";
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (m.force[0].size() != n || m.moment[0].size() != n || m.force[0][c].size() != 3 || m.moment[0][c].size() != 3 ||
        m.foot_target[c].size() != 3 || !finite(m.force[0][c]) || !finite(m.moment[0][c]) || !finite(m.foot_target[c])) {
      return "MPC_PLAN refused: malformed or non-finite first-step wrench or foot target";
    }
    for (int a = 0; a < 3; ++a) {
      out.wrench(a, static_cast<int>(c)) = m.force[0][c][static_cast<std::size_t>(a)];
      out.wrench(3 + a, static_cast<int>(c)) = m.moment[0][c][static_cast<std::size_t>(a)];
      out.foot_target(a, static_cast<int>(c)) = m.foot_target[c][static_cast<std::size_t>(a)];
    }
  }
  for (std::size_t k = 0; k < 2; ++k) {
    if (m.com_pos[k].size() != 3 || m.com_vel[k].size() != 3 || !finite(m.com_pos[k]) || !finite(m.com_vel[k])) {
      return "MPC_PLAN refused: malformed or non-finite predicted CoM";
    }
    for (int a = 0; a < 3; ++a) {
      out.com_pos(a, static_cast<int>(k)) = m.com_pos[k][static_cast<std::size_t>(a)];
      out.com_vel(a, static_cast<int>(k)) = m.com_vel[k][static_cast<std::size_t>(a)];
    }
  }
  if (!std::isfinite(m.build_time_us) || !std::isfinite(m.solve_time_us)) return "MPC_PLAN refused: non-finite times";
  out.status = m.status;
  out.ok = m.status == 0;
  out.build_us = m.build_time_us;
  out.solve_us = m.solve_time_us;
  return nullptr;
}

void size_mpc_request(rpc::mpc_request_t& m, int nc, int num_joints, int num_samples) {
  const auto n = static_cast<std::size_t>(nc);
  m.num_contacts = static_cast<int8_t>(nc);
  m.foot_pos.assign(n, V(3, 0.0));
  m.foot_yaw.assign(n, 0.0);
  m.measured_contact.assign(n, 0);
  m.num_joints = static_cast<int16_t>(num_joints > 0 ? num_joints : 0);
  m.num_samples = static_cast<int16_t>(num_joints > 0 ? num_samples : 0);
  m.joint_plan.assign(static_cast<std::size_t>(m.num_samples), V(static_cast<std::size_t>(m.num_joints), 0.0));
}

void request_to_msg(const MpcCoordinator& mpc, rpc::mpc_request_t& m) {
  const rpc::mpc::LocomotionInput& in = mpc.input();
  m.request_id = mpc.request_id();
  m.reset = mpc.request_reset();
  m.gait = static_cast<int8_t>(mpc.request_gait());
  m.time = in.time;
  for (int i = 0; i < 12; ++i) m.x0[i] = in.x0[i];
  for (int c = 0; c < m.num_contacts; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    for (int a = 0; a < 3; ++a) m.foot_pos[cu][static_cast<std::size_t>(a)] = in.foot_pos(a, c);
    m.foot_yaw[cu] = in.foot_yaw(c);
    m.measured_contact[cu] = in.measured_contact[cu] != 0;
  }
  m.velocity_command[0] = in.command.vx;
  m.velocity_command[1] = in.command.vy;
  m.velocity_command[2] = in.command.yaw_rate;
  if (in.joint_plan != nullptr && m.num_joints > 0) {
    const Eigen::MatrixXd& J = *in.joint_plan;
    for (int k = 0; k < m.num_samples && k < J.cols(); ++k) {
      for (int j = 0; j < m.num_joints && j < J.rows(); ++j) {
        m.joint_plan[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] = J(j, k);
      }
    }
  }
}

const char* request_from_msg(const rpc::mpc_request_t& m, int nc, int num_joints, int horizon,
                             rpc::mpc::LocomotionInput& in, Eigen::MatrixXd& joint_plan, bool* has_joints) {
  *has_joints = false;
  if (m.request_id <= 0) return "MPC_REQUEST refused: request_id must be > 0";
  if (m.num_contacts != nc) return "MPC_REQUEST refused: contact count is not the config's";
  const auto n = static_cast<std::size_t>(nc);
  if (m.foot_pos.size() != n || m.foot_yaw.size() != n || m.measured_contact.size() != n) {
    return "MPC_REQUEST refused: array sizes do not match num_contacts";
  }
  if (m.gait != 0 && m.gait != 1) return "MPC_REQUEST refused: gait must be 0 (stand) or 1 (the configured gait)";
  if (m.num_joints < 0 || m.num_samples < 0 || m.joint_plan.size() != static_cast<std::size_t>(m.num_samples)) {
    return "MPC_REQUEST refused: joint plan sizes do not match its counts";
  }
  if (m.num_joints > 0 && num_joints > 0) {
    if (m.num_joints != num_joints || m.num_samples != horizon + 1) {
      return "MPC_REQUEST refused: joint plan is not (nq - 7) x (horizon + 1)";
    }
    for (const V& col : m.joint_plan) {
      if (col.size() != static_cast<std::size_t>(num_joints) || !finite(col)) {
        return "MPC_REQUEST refused: malformed or non-finite joint plan";
      }
    }
  }
  if (!std::isfinite(m.time) || !finite(m.x0) || !finite(m.velocity_command)) {
    return "MPC_REQUEST refused: non-finite time, x0 or command";
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (m.foot_pos[c].size() != 3 || !finite(m.foot_pos[c]) || !std::isfinite(m.foot_yaw[c])) {
      return "MPC_REQUEST refused: malformed or non-finite foot";
    }
  }
  in.time = m.time;
  for (int i = 0; i < 12; ++i) in.x0[i] = m.x0[i];
  for (int c = 0; c < nc; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    for (int a = 0; a < 3; ++a) in.foot_pos(a, c) = m.foot_pos[cu][static_cast<std::size_t>(a)];
    in.foot_yaw(c) = m.foot_yaw[cu];
    in.measured_contact[cu] = m.measured_contact[cu] ? 1 : 0;
  }
  in.command = rpc::mpc::VelocityCommand{m.velocity_command[0], m.velocity_command[1], m.velocity_command[2]};
  if (m.num_joints > 0 && num_joints > 0) {
    for (int k = 0; k <= horizon; ++k) {
      for (int j = 0; j < num_joints; ++j) joint_plan(j, k) = m.joint_plan[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)];
    }
    *has_joints = true;
  }
  return nullptr;
}

}  // namespace rpc::controller
