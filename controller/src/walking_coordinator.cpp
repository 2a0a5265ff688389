#include "rpc/controller/walking_coordinator.hpp"

#include <algorithm>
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
    feet_[k] = std::make_unique<SwingFootManager>(arch.robot(), c->tracked_frame(), *p, *o, *c, cfg_.weight_ramp);
    feet_[k]->set_search(cfg_.search_speed, cfg_.max_search_depth);
    for (auto& m : arch.force_managers()) {
      if (&m->contact() == c) force_[k] = m.get();
    }
  }
  plan_.reserve(cfg_.max_steps, 64 * cfg_.max_steps + 64);
  next_.reserve(cfg_.max_steps, 64 * cfg_.max_steps + 64);
}

void WalkingCoordinator::fill_stance(PlanRequest& r) const {
  r.left_pos = feet_[0]->sole_position();
  r.left_quat = feet_[0]->sole_orientation();
  r.right_pos = feet_[1]->sole_position();
  r.right_quat = feet_[1]->sole_orientation();
  r.base_pos = arch_.q().head<3>();
  r.base_quat = Eigen::Quaterniond(arch_.q()[3], arch_.q()[4], arch_.q()[5], arch_.q()[6]);
}

void WalkingCoordinator::start_request(rpc::planning::WalkCommand command, double now) {
  PlanRequest& r = pending_;
  r.request_id = next_id_++;
  r.command = command;
  r.num_steps = 0;
  r.t_request = now;
  r.t_start = now + cfg_.plan_margin;
  fill_stance(r);
  r.com = arch_.robot().com();
  r.com_vel = arch_.robot().com_velocity();
  const double z =
      arch_.config().com_height > 0.0 ? arch_.config().com_height : r.com.z() - r.left_pos.z();
  r.dcm = r.com + r.com_vel / std::sqrt(arch_.config().gravity / z);
  r.dcm_vel.setZero();
  r.continue_from = PlanRequest::kStanding;
  r.t_transfer = 0.0;
  r.velocity = command == rpc::planning::WalkCommand::Velocity ? vel_step_ : Eigen::Vector3d::Zero();
  outgoing_ = true;
  awaiting_ = true;
  last_reason_ = "";
}

bool WalkingCoordinator::request(rpc::planning::WalkCommand command, double now, const char** reason) {
  if (walking_) {  // continue the walk with the command's footsteps from the next touchdown
    discrete_ = command;
    discrete_pending_ = true;
    velocity_mode_ = stop_requested_ = false;
    *reason = "continues the walk from the next touchdown";
    return true;
  }
  if (arch_.locomotion().current_name() != "Balance") {
    *reason = "walking starts from Balance only";
    return false;
  }
  if (awaiting_ || has_plan_) {
    *reason = "a walking plan is already pending";
    return false;
  }
  velocity_mode_ = stop_requested_ = discrete_pending_ = false;
  start_request(command, now);
  *reason = "plan requested";
  return true;
}

namespace {
/// v moved towards target by at most step (per component).
Eigen::Vector3d ramp_towards(const Eigen::Vector3d& v, const Eigen::Vector3d& target, const Eigen::Vector3d& step) {
  return v + (target - v).cwiseMax(-step).cwiseMin(step);
}
}  // namespace

bool WalkingCoordinator::set_velocity(const double* v, int n, double now, const char** reason, bool increment) {
  if (n != 3 || v == nullptr) {
    *reason = "walk-velocity needs 3 values: vx vy yaw_rate";
    return false;
  }
  Eigen::Vector3d want(v[0], v[1], v[2]);
  if (increment) want += velocity_mode_ ? vel_target_ : Eigen::Vector3d::Zero();
  if (!want.allFinite()) {
    *reason = "walk-velocity values must be finite";
    return false;
  }
  const Eigen::Vector3d t = want.cwiseMax(-cfg_.max_velocity).cwiseMin(cfg_.max_velocity);
  const bool clamped = (t - want).cwiseAbs().maxCoeff() > 1e-12;
  const bool start = !walking_ && !awaiting_ && !has_plan_;
  if (start && arch_.locomotion().current_name() != "Balance") {
    *reason = "walking starts from Balance only";
    return false;
  }
  if (!start && !walking_ && !velocity_mode_) {
    *reason = "a walking plan is already pending";
    return false;
  }
  vel_target_ = t;
  velocity_mode_ = true;
  stop_requested_ = discrete_pending_ = false;
  if (start) {
    vel_step_ = ramp_towards(Eigen::Vector3d::Zero(), vel_target_, cfg_.velocity_ramp * step_period_);
    start_request(rpc::planning::WalkCommand::Velocity, now);
    *reason = clamped ? "clamped to walking.max_velocity; plan requested" : "plan requested";
  } else {
    *reason = clamped ? "clamped to walking.max_velocity; from the next touchdown" : "from the next touchdown";
  }
  return true;
}

bool WalkingCoordinator::stop(const char** reason) {
  if (!walking_ && !awaiting_ && !has_plan_) {
    *reason = "not walking";
    return false;
  }
  velocity_mode_ = discrete_pending_ = false;
  stop_requested_ = true;
  *reason = "feet together from the next touchdown";
  return true;
}

void WalkingCoordinator::on_touchdown(int i, double now, double t_splice) {
  if (awaiting_ || has_next_ || !walking_) return;
  if (!(velocity_mode_ || stop_requested_ || discrete_pending_)) return;
  using rpc::planning::WalkCommand;
  PlanRequest& r = pending_;
  r.request_id = next_id_++;
  r.command = stop_requested_ ? WalkCommand::Stop : discrete_pending_ ? discrete_ : WalkCommand::Velocity;
  r.num_steps = 0;
  r.t_request = now;
  r.t_start = t_splice;
  fill_stance(r);
  // The soles where the plan put them (the landed foot at its footstep): the continuation keeps
  // the plan's geometry; the measured soles differ by the tracking error (and, right after a
  // push, by a foot that is not flat yet).
  // On terrain the ground decides: a foot that landed more than touchdown_height from its
  // footstep's height re-bases the continuation at the measured height, and the stance sole (on
  // the ground through the swing) gives the plane the next footsteps lie on.
  const std::size_t k = step_is_left(i) ? 0 : 1;
  planned_sole_[k] = footstep(i);
  r.ground_normal.setZero();
  if (has_contact_meas_) {
    const double z = feet_[k]->sole_position().z();
    if (std::abs(z - planned_sole_[k].position.z()) > cfg_.touchdown_height) planned_sole_[k].position.z() = z;
    // A tilted stance sole is a slope only if its plane also carries the landed sole (a foot on a
    // step's edge is tilted too).
    const Eigen::Vector3d n = feet_[1 - k]->sole_orientation() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d d = planned_sole_[k].position - planned_sole_[1 - k].position;
    if (std::acos(std::min(1.0, n.z())) > cfg_.slope_tolerance && std::abs(n.dot(d)) / n.z() < cfg_.plane_tolerance) {
      r.ground_normal = n;
    }
  }
  r.left_pos = planned_sole_[0].position;
  r.left_quat = planned_sole_[0].orientation;
  r.right_pos = planned_sole_[1].position;
  r.right_quat = planned_sole_[1].orientation;
  r.continue_from = step_is_left(i) ? PlanRequest::kLeftLanded : PlanRequest::kRightLanded;
  r.t_transfer = std::max(ds_end(i) - t_splice, 1e-3);
  r.com = dcm_->com(t_splice);
  r.com_vel = dcm_->com_vel(t_splice);
  r.dcm = dcm_->dcm(t_splice);
  r.dcm_vel = dcm_->dcm_vel(t_splice);
  if (r.command == WalkCommand::Velocity) {
    vel_step_ = ramp_towards(vel_step_, vel_target_, cfg_.velocity_ramp * step_period_);
  } else {
    vel_step_.setZero();
  }
  r.velocity = vel_step_;
  stop_requested_ = discrete_pending_ = false;
  splice_step_ = i;
  outgoing_ = true;
  awaiting_ = true;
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
  velocity_mode_ = false;  // a refused start or continuation ends velocity mode (defined, visible)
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

void WalkingCoordinator::index_swings() {
  int k = 0;
  for (std::size_t i = 0; i < plan_.phases.size(); ++i) {
    if (plan_.phases[i].is_swing()) swing_phase_[static_cast<std::size_t>(k++)] = static_cast<int>(i);
  }
  if (k > 0) {  // step period: the first swing and the double support after it
    const std::size_t s0 = static_cast<std::size_t>(swing_phase_[0]);
    step_period_ = plan_.phases[s0].duration + (s0 + 1 < plan_.phases.size() ? plan_.phases[s0 + 1].duration : 0.0);
  }
}

bool WalkingCoordinator::deliver(const LocomotionPlan& p, const char** reason) {
  if (!check_plan(p, reason)) return false;
  if (pending_.continue_from != PlanRequest::kStanding) {  // a continuation: swapped in by advance()
    const bool landed_left = pending_.continue_from == PlanRequest::kLeftLanded;
    if (!walking_ || step_ != splice_step_) return (*reason = "the continuation arrived after its splice time", false);
    if ((p.footsteps.front().side == rpc::planning::FootSide::Left) == landed_left)
      return (*reason = "the continuation must swing the other foot first", false);
    next_ = p;
    has_next_ = true;
    awaiting_ = false;
    *reason = "";
    return true;
  }
  plan_ = p;
  index_swings();
  awaiting_ = false;
  has_plan_ = true;
  *reason = "";
  return true;
}

void WalkingCoordinator::advance(double now) {
  if (has_next_) {
    has_next_ = false;
    if (step_ == splice_step_ && now >= next_.t_start - 1e-6) {
      std::swap(plan_, next_);  // no allocation: the two plans exchange their buffers
      index_swings();
      step_ = 0;
      dcm_->restart();
      ++continuations_;
      return;
    }
    last_reason_ = "continuation dropped: not at its splice time";
    velocity_mode_ = false;
  }
  ++step_;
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
  planned_sole_[0] = rpc::planning::Footstep(pending_.left_pos, pending_.left_quat, rpc::planning::FootSide::Left);
  planned_sole_[1] = rpc::planning::Footstep(pending_.right_pos, pending_.right_quat, rpc::planning::FootSide::Right);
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

bool WalkingCoordinator::swing_done(bool left, double now) const {
  const SwingFootManager& f = *feet_[left ? 0 : 1];
  const double T = f.swing_end() - f.swing_start();
  if (now - f.swing_start() < cfg_.touchdown_min_phase * T) return false;
  if (has_contact_meas_) return contact_meas_[left ? 0 : 1] || f.search_exhausted(now);
  return now >= f.swing_end() - 1e-7 || f.height_above_target() < cfg_.touchdown_height;
}

void WalkingCoordinator::finish(double now) {
  FloatingBaseManager* fb = arch_.floating_base();
  const Eigen::Vector3d c = dcm_->com(plan_.t_end());
  const Eigen::Quaterniond q = dcm_->torso_target();
  fb->plan(now, 1e-3, c, c, q, q);
  dcm_->stop();
  walking_ = false;
  has_plan_ = false;
  has_next_ = false;
  velocity_mode_ = stop_requested_ = discrete_pending_ = false;
  vel_step_.setZero();
  ++plans_completed_;
}

}  // namespace rpc::controller
