#include "rpc/controller/walking_coordinator.hpp"

#include <cmath>

#include "rpc/controller/control_architecture.hpp"
#include "rpc/config/config.hpp"

namespace rpc::controller {

using rpc::planning::ContactPhase;
using rpc::planning::PhaseType;
using rpc::config::ConfigError;

WalkingCoordinator::WalkingCoordinator(ControlArchitecture& arch, const WalkingConfig& cfg)
    : arch_(arch), cfg_(cfg) {
  const std::string& file = arch.config().file;
  if (arch.floating_base() == nullptr) throw ConfigError(file + ": walking: needs a com task");
  dcm_ = std::make_unique<DcmManager>(*arch.floating_base(), cfg_.dcm_feedback);
  for (const WalkingFootSpec& f : cfg_.feet) {
    rpc::wbc::Task* p = arch.tci().find_task(f.pos_task);
    rpc::wbc::Task* o = arch.tci().find_task(f.ori_task);
    rpc::wbc::Contact* c = arch.tci().find_contact(f.contact);
    if (p == nullptr || o == nullptr)
      throw ConfigError(file + ": walking.feet: pos_task/ori_task not among the tasks");
    if (c == nullptr)
      throw ConfigError(file + ": walking.feet: contact '" + f.contact +
                        "' not among the contacts");
    const std::size_t k = f.left ? 0 : 1;
    feet_[k] = std::make_unique<SwingFootManager>(arch.robot(), c->tracked_frame(), *p, *o, *c);
    for (auto& m : arch.force_managers()) {
      if (&m->contact() == c) force_[k] = m.get();
    }
  }
  plan_.reserve(cfg_.max_steps, 64 * cfg_.max_steps + 64);
}

bool WalkingCoordinator::request(rpc::planning::WalkCommand command, double now, const char** reason) {
  if (arch_.locomotion().current_name() != "Balance") {
    *reason = "walking starts from Balance only";
    return false;
  }
  if (awaiting_ || has_plan_) {
    *reason = "a walking plan is already pending";
    return false;
  }
  PlanRequest& r = pending_;
  r.request_id = next_id_++;
  r.command = command;
  r.num_steps = 0;
  r.t_request = now;
  r.t_start = now + cfg_.plan_margin;
  r.left_pos = foot(true).sole_position();
  r.left_quat = foot(true).sole_orientation();
  r.right_pos = foot(false).sole_position();
  r.right_quat = foot(false).sole_orientation();
  r.com = arch_.robot().com();
  r.com_vel = arch_.robot().com_velocity();
  const double z =
      arch_.config().com_height > 0.0 ? arch_.config().com_height : r.com.z() - r.left_pos.z();
  r.dcm = r.com + r.com_vel / std::sqrt(arch_.config().gravity / z);
  r.base_pos = arch_.q().head<3>();
  r.base_quat = Eigen::Quaterniond(arch_.q()[3], arch_.q()[4], arch_.q()[5], arch_.q()[6]);
  outgoing_ = true;
  awaiting_ = true;
  last_reason_ = "";
  *reason = "plan requested";
  return true;
}

bool WalkingCoordinator::take_request(PlanRequest& out) {
  if (!outgoing_) return false;
  out = pending_;
  outgoing_ = false;
  return true;
}

void WalkingCoordinator::reject(const char* reason) {
  awaiting_ = false;
  outgoing_ = false;
  last_reason_ = reason;
}

bool WalkingCoordinator::check_plan(const LocomotionPlan& p, const char** reason) const {
  if (!awaiting_ || p.request_id != pending_.request_id)
    return (*reason = "not the pending request", false);
  if (std::abs(p.t_start - pending_.t_start) > 1e-4)
    return (*reason = "plan does not start at the requested time", false);
  if (p.footsteps.empty() || static_cast<int>(p.footsteps.size()) > cfg_.max_steps) {
    return (*reason = "plan has no footsteps or more than walking.max_steps", false);
  }
  if (p.dcm.empty() || p.com.empty() || p.dcm.size() > plan_.dcm.capacity() ||
      p.com.size() > plan_.com.capacity()) {
    return (*reason = "plan has no or too many DCM/CoM segments", false);
  }
  for (const auto* segs : {&p.dcm, &p.com}) {
    for (const auto& s : *segs) {
      if (!(s.t1 > s.t0) || !s.p0.allFinite() || !s.p1.allFinite() || !s.v0.allFinite() ||
          !s.v1.allFinite()) {
        return (*reason = "plan has a degenerate or non-finite segment", false);
      }
    }
  }
  int swings = 0;
  for (const ContactPhase& ph : p.phases) {
    if (!ph.is_swing()) continue;
    const bool left = ph.type == PhaseType::LeftSwing;
    const auto& f = p.footsteps;
    if (ph.step_index != swings || ph.step_index >= static_cast<int>(f.size()) ||
        (f[static_cast<std::size_t>(ph.step_index)].side == rpc::planning::FootSide::Left) !=
            left) {
      return (*reason = "swing phases do not match the footsteps", false);
    }
    ++swings;
  }
  if (swings != static_cast<int>(p.footsteps.size()))
    return (*reason = "every footstep needs one swing phase", false);
  return true;
}

bool WalkingCoordinator::deliver(const LocomotionPlan& p, const char** reason) {
  if (!check_plan(p, reason)) return false;
  plan_ = p;
  int k = 0;
  for (std::size_t i = 0; i < plan_.phases.size(); ++i) {
    if (plan_.phases[i].is_swing())
      swing_phase_[static_cast<std::size_t>(k++)] = static_cast<int>(i);
  }
  awaiting_ = false;
  has_plan_ = true;
  *reason = "";
  return true;
}

void WalkingCoordinator::pre_step(double t) {
  if (!has_plan_ || walking_ || t < plan_.t_start - 1e-7) return;
  const std::string& first = step_is_left(0) ? first_left_ : first_right_;
  const char* reason = "";
  step_ = 0;
  if (!arch_.locomotion().request(first, &reason)) {  // no longer in Balance: drop the plan
    has_plan_ = false;
    last_reason_ = "plan dropped: the robot left Balance";
    return;
  }
  dcm_->start(plan_, arch_.floating_base()->ori_target());
  walking_ = true;
}

void WalkingCoordinator::update_dcm(double t) {
  dcm_->update(t, arch_.robot().com(), arch_.robot().com_velocity());
}

int WalkingCoordinator::phase_of_swing(int i) const {
  return swing_phase_[static_cast<std::size_t>(i)];
}

double WalkingCoordinator::swing_start(int i) const {
  return plan_.t_start + plan_.phases[static_cast<std::size_t>(phase_of_swing(i))].t_start;
}

double WalkingCoordinator::swing_end(int i) const {
  return plan_.t_start + plan_.phases[static_cast<std::size_t>(phase_of_swing(i))].t_end();
}

double WalkingCoordinator::ds_end(int i) const {
  const std::size_t k = static_cast<std::size_t>(phase_of_swing(i)) + 1;
  if (k >= plan_.phases.size()) return swing_end(i);
  return plan_.t_start + plan_.phases[k].t_end();
}

bool WalkingCoordinator::touchdown_detected(bool left, double now) const {
  const SwingFootManager& f = *feet_[left ? 0 : 1];
  const double T = f.swing_end() - f.swing_start();
  if (now - f.swing_start() < cfg_.touchdown_min_phase * T) return false;
  if (has_contact_meas_ && contact_meas_[left ? 0 : 1]) return true;
  return f.height_above_target() < cfg_.touchdown_height;
}

void WalkingCoordinator::finish(double now) {
  FloatingBaseManager* fb = arch_.floating_base();
  const Eigen::Vector3d c = dcm_->com(plan_.t_end());
  const Eigen::Quaterniond q = dcm_->torso_target();
  fb->plan(now, 1e-3, c, c, q, q);
  dcm_->stop();
  walking_ = false;
  has_plan_ = false;
  ++plans_completed_;
}

}  // namespace rpc::controller
