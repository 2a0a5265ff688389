#include "rpc/controller/locomotion_states.hpp"

#include <cmath>

#include "rpc/controller/control_architecture.hpp"

namespace rpc::controller {

InitializeState::InitializeState(ControlArchitecture& arch) : State("Initialize"), arch_(arch) {}

void InitializeState::first_visit(double now) {
  const double T = arch_.config().initialize_duration;
  arch_.posture()->plan(now, T, arch_.current_posture(), arch_.nominal_posture());
  if (FloatingBaseManager* fb = arch_.floating_base()) {
    const Eigen::Vector3d c = arch_.robot().com();
    const Eigen::Quaterniond o = arch_.torso_orientation();
    fb->plan(now, T, c, c, o, o);
  }
  for (auto& f : arch_.force_managers()) f->ramp_to_full(now, arch_.config().contact_ramp_duration);
}

void InitializeState::one_step(double now) {
  if (FloatingBaseManager* fb = arch_.floating_base()) fb->update(now);
}

bool InitializeState::end_of_state(double now) const {
  return arch_.floating_base() != nullptr && elapsed(now) >= arch_.config().initialize_duration;
}

StandUpState::StandUpState(ControlArchitecture& arch) : State("StandUp"), arch_(arch) {}

void StandUpState::first_visit(double now) {
  FloatingBaseManager* fb = arch_.floating_base();
  const Eigen::Vector3d from = fb->com_target();
  Eigen::Vector3d to = arch_.support_center();
  to.z() = arch_.config().com_height > 0.0 ? to.z() + arch_.config().com_height : from.z();
  fb->plan(now, arch_.config().stand_up_duration, from, to, fb->ori_target(), arch_.level_heading());
}

void StandUpState::one_step(double now) { arch_.floating_base()->update(now); }

bool StandUpState::end_of_state(double now) const { return elapsed(now) >= arch_.config().stand_up_duration; }

BalanceState::BalanceState(ControlArchitecture& arch) : State("Balance"), arch_(arch) {}

void BalanceState::first_visit(double now) {
  // Back to the balance target from wherever the CoM command is now (e.g. a sway).
  FloatingBaseManager* fb = arch_.floating_base();
  const Eigen::Vector3d target = fb->com_target();
  Eigen::Vector3d from = target;
  from.head(fb->com_task().dim()) = fb->com_task().desired_pos();
  fb->plan(now, 0.5, from, target, fb->ori_target(), fb->ori_target());
}

void BalanceState::one_step(double now) { arch_.floating_base()->update(now); }

SwayingState::SwayingState(ControlArchitecture& arch) : State("Swaying"), arch_(arch) {}

void SwayingState::first_visit(double now) {
  center_ = arch_.floating_base()->com_target();
  t0_ = now;
}

Eigen::Vector3d SwayingState::commanded_com(double t) const {
  const double w = 2.0 * M_PI * arch_.config().sway_frequency;
  return center_ + arch_.config().sway_amplitude * std::sin(w * (t - t0_));
}

void SwayingState::one_step(double now) {
  const double w = 2.0 * M_PI * arch_.config().sway_frequency;
  const double s = w * (now - t0_);
  const Eigen::Vector3d& A = arch_.config().sway_amplitude;
  arch_.floating_base()->set_com(center_ + A * std::sin(s), A * (w * std::cos(s)), A * (-w * w * std::sin(s)));
}

}  // namespace rpc::controller
