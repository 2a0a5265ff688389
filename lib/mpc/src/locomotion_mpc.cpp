#include "rpc/mpc/locomotion_mpc.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace rpc::mpc {

void LocomotionMpcConfig::validate() const {
  mpc.validate();
  if (!(height > 0.0)) throw std::invalid_argument("LocomotionMpcConfig.height must be > 0");
  if (static_cast<int>(hip_H.size()) != mpc.num_contacts()) {
    throw std::invalid_argument("LocomotionMpcConfig.hip_H needs one entry per contact");
  }
  foot_placement.validate();
  if (foot_placement.rule == FootholdRule::kCapturePoint && mpc.num_contacts() != 2) {
    throw std::invalid_argument("LocomotionMpcConfig.foot_placement: the capture_point rule needs 2 feet (a biped)");
  }
  contact_events.validate();
}

LocomotionInput::LocomotionInput(int num_contacts)
    : foot_pos(Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, num_contacts)),
      foot_yaw(Eigen::VectorXd::Zero(num_contacts)),
      measured_contact(static_cast<std::size_t>(num_contacts), 1) {}

namespace {
const LocomotionMpcConfig& validated(const LocomotionMpcConfig& config, const GaitTable& gait) {
  config.validate();
  if (gait.num_feet() != config.mpc.num_contacts()) {
    throw std::invalid_argument("rpc::mpc::LocomotionMpc: gait '" + gait.name() + "' has " +
                                std::to_string(gait.num_feet()) + " feet, the MPC " +
                                std::to_string(config.mpc.num_contacts()) + " contacts");
  }
  return config;
}
}  // namespace

LocomotionMpc::LocomotionMpc(const LocomotionMpcConfig& config, const GaitTable& gait)
    : config_(validated(config, gait)),
      gait_(gait),
      mpc_(config_.mpc),
      problem_(config_.mpc),
      events_(config_.hip_H.size(), ContactEventDetector(config_.contact_events)),
      target_(config_.hip_H.size(), Eigen::Vector3d::Zero()),
      t_touchdown_(config_.hip_H.size(), 0.0),
      foot_ground_(config_.hip_H.size(), 0.0) {}

void LocomotionMpc::set_gait(const GaitTable& gait) {
  if (gait.num_feet() != config_.mpc.num_contacts()) {
    throw std::invalid_argument("rpc::mpc::LocomotionMpc::set_gait: wrong number of feet");
  }
  gait_ = gait;
}

void LocomotionMpc::reset(double t) {
  for (std::size_t c = 0; c < events_.size(); ++c) {
    events_[c].reset(gait_.in_stance(static_cast<int>(c), t));
  }
  have_ground_ = false;
  have_plan_ = false;
  mpc_.reset_warm_start();
}

void LocomotionMpc::update_events(const LocomotionInput& in) {
  double z_sum = 0.0;
  int touching = 0;
  for (int c = 0; c < problem_.num_contacts(); ++c) {
    ContactEventDetector& e = events_[static_cast<std::size_t>(c)];
    e.update(in.time, gait_.in_stance(c, in.time), gait_.progress(c, in.time),
             in.measured_contact[static_cast<std::size_t>(c)] != 0);
    if (!have_ground_ || e.in_contact())
      foot_ground_[static_cast<std::size_t>(c)] = in.foot_pos(2, c);
    if (e.in_contact()) {
      z_sum += in.foot_pos(2, c);
      ++touching;
    }
  }
  if (touching > 0) {
    ground_z_ = z_sum / touching;
  } else if (!have_ground_) {
    ground_z_ = in.foot_pos.row(2).minCoeff();
  }
  have_ground_ = true;
}

double LocomotionMpc::current_stance_end(int c, double t) const {
  const ContactEventDetector& e = events_[static_cast<std::size_t>(c)];
  if (!e.in_contact()) return t;
  if (e.state() == ContactState::EarlyTouchdown) {
    return gait_.next_touchdown(c, t) + gait_.stance_duration(c);
  }
  return t + gait_.time_to_liftoff(c, t);
}

void LocomotionMpc::update_schedule(const LocomotionInput& in) {
  gait_.fill_schedule(in.time, problem_);
  const double dt = problem_.dt();
  for (int c = 0; c < problem_.num_contacts(); ++c) {
    const ContactState s = contact_state(c);
    if (s == ContactState::LateTouchdown) problem_.set_contact(0, c, false);
    if (s != ContactState::EarlyTouchdown) continue;
    const double t_td = gait_.next_touchdown(c, in.time);
    for (int k = 0; k < problem_.horizon() && in.time + (k + 0.5) * dt < t_td; ++k) {
      problem_.set_contact(k, c, true);
    }
  }
}

Eigen::Vector3d LocomotionMpc::foothold(const LocomotionInput& in, int c, double t_td) const {
  if (config_.foot_placement.rule == FootholdRule::kCapturePoint && gait_.swing_duration(c) > 0.0) {
    return capture_point_target(in, c, t_td);
  }
  const double tau = std::max(0.0, t_td - in.time), yaw0 = in.x0(kTheta + 2);
  const VelocityCommand& cmd = in.command;
  // The hip at touchdown moves with the measured velocity (turning at the commanded rate).
  const Eigen::Vector3d v_H = rotation_z(yaw0).transpose() * in.x0.segment<3>(kVel);
  const VelocityCommand moving{v_H.x(), v_H.y(), cmd.yaw_rate};
  const Eigen::Vector3d hip =
      in.x0.segment<3>(kPos) + heading_displacement(moving, yaw0, tau) +
      rotation_z(yaw0 + cmd.yaw_rate * tau) * config_.hip_H[static_cast<std::size_t>(c)];
  const Eigen::Vector3d v_des = rotation_z(yaw0) * Eigen::Vector3d(cmd.vx, cmd.vy, 0.0);
  return raibert_foothold(config_.foot_placement, hip, in.x0.segment<3>(kVel), v_des, cmd.yaw_rate,
                          gait_.stance_duration(c), foot_ground_[static_cast<std::size_t>(c)]);
}

// The CoM state at the touchdown t_td from the last plan (states at t_plan_ + k dt, linear in
// between, moving on with the last predicted velocity beyond its horizon); without a good
// plan, from the measured state moving on with the command.
Eigen::Vector3d LocomotionMpc::capture_point_target(const LocomotionInput& in, int c, double t_td) const {
  const double t = in.time, yaw0 = in.x0(kTheta + 2);
  const MpcSolution& plan = mpc_.solution();
  const int n = static_cast<int>(plan.states.cols());
  Eigen::Vector2d com, vel;
  if (have_plan_ && plan.ok() && n >= 2) {
    const double h = problem_.dt();
    const double a = std::clamp((t_td - t_plan_) / h, 0.0, static_cast<double>(n - 1));
    const int k = std::min(static_cast<int>(a), n - 2);
    const double w = a - k;
    com = (1.0 - w) * plan.states.col(k).segment<2>(kPos) + w * plan.states.col(k + 1).segment<2>(kPos);
    vel = (1.0 - w) * plan.states.col(k).segment<2>(kVel) + w * plan.states.col(k + 1).segment<2>(kVel);
    com += std::max(0.0, t_td - (t_plan_ + (n - 1) * h)) * vel;
  } else {
    com = in.x0.segment<2>(kPos) + heading_displacement(in.command, yaw0, std::max(0.0, t_td - t)).head<2>();
    vel = in.x0.segment<2>(kVel);
  }
  const Eigen::Matrix3d R = rotation_z(yaw0 + in.command.yaw_rate * (t_td - t));
  const Eigen::Vector2d offset = (R * config_.hip_H[static_cast<std::size_t>(c)]).head<2>();
  // The commanded velocity averaged over the coming step: the chord of the commanded arc / T.
  const double T = 0.5 * gait_.period();
  const Eigen::Vector2d v_des = heading_displacement(in.command, yaw0 + in.command.yaw_rate * (t_td - t), T).head<2>() / T;
  return capture_point_foothold(config_.foot_placement, com, vel, offset, v_des, T,
                                foot_ground_[static_cast<std::size_t>(c)], in.command.yaw_rate);
}

void LocomotionMpc::update_contact_points(const LocomotionInput& in) {
  const double t = in.time, dt = problem_.dt(), yaw0 = in.x0(kTheta + 2);
  for (int c = 0; c < problem_.num_contacts(); ++c) {
    const auto cu = static_cast<std::size_t>(c);
    const ContactState s = events_[cu].state();
    // Next touchdown target (for the swing trajectory): a late foot keeps its target.
    if (s == ContactState::EarlyTouchdown) {
      target_[cu] = in.foot_pos.col(c);
      t_touchdown_[cu] = t;
    } else if (s != ContactState::LateTouchdown) {
      t_touchdown_[cu] = gait_.in_stance(c, t)
                             ? t + gait_.time_to_liftoff(c, t) + gait_.swing_duration(c)
                             : gait_.next_touchdown(c, t);
      target_[cu] = foothold(in, c, t_touchdown_[cu]);
    }
    const double stance_end = current_stance_end(c, t);
    for (int k = 0; k < problem_.horizon(); ++k) {
      if (!problem_.contact(k, c)) continue;
      const double tk = t + (k + 0.5) * dt;
      const int i = problem_.idx(k, c);
      double yaw = in.foot_yaw(c);
      if (events_[cu].in_contact() && tk < stance_end) {
        problem_.contact_pos.col(i) = in.foot_pos.col(c);
      } else if (s == ContactState::LateTouchdown && tk < t + gait_.stance_duration(c)) {
        problem_.contact_pos.col(i) = target_[cu];
      } else {
        const double t_td = std::max(t, tk - gait_.progress(c, tk) * gait_.stance_duration(c));
        problem_.contact_pos.col(i) = foothold(in, c, t_td);
        yaw = yaw0 + in.command.yaw_rate * (t_td - t);
      }
      problem_.contact_rot[static_cast<std::size_t>(i)] = rotation_z(yaw);
    }
  }
}

const MpcSolution& LocomotionMpc::update(const LocomotionInput& in) {
  update_events(in);
  problem_.time = in.time;
  problem_.x0 = in.x0;
  update_schedule(in);
  fill_velocity_reference(in.command, ground_z_ + config_.height, problem_);
  update_contact_points(in);
  variable_inertia_ = predictor_ != nullptr && in.joint_plan != nullptr &&
                      predictor_->fill(*in.joint_plan, problem_);
  if (!variable_inertia_) {
    fill_fixed_inertia(config_.mpc.body_inertia, problem_);
  }
  if (config_.weight_sharing) {
    fill_weight_sharing(config_.mpc, problem_);
  } else {
    problem_.input_ref.setZero();
  }
  const MpcSolution& solution = mpc_.update(problem_);
  t_plan_ = in.time;
  have_plan_ = true;
  return solution;
}

}  // namespace rpc::mpc
