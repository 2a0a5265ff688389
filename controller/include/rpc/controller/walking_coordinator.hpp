// WalkingCoordinator: the walking side of the ControlArchitecture. It owns the
// DCM manager, one SwingFootManager per foot, the plan-request outbox and the
// received plan, and tells the walking states where they are in the plan.
//
// Plan handshake (the process shell moves the messages, this class has no LCM):
//   1. request(command, now): accepted only in Balance with no request pending;
//      fills a PlanRequest with the current stance soles, CoM, DCM and base pose
//      and t_start = now + walking.plan_margin; the shell take_request()s it and
//      publishes PLAN_REQUEST.
//   2. deliver(plan): the shell converts the LOCOMOTION_PLAN with the request's id
//      (accepted ones only; rejected -> reject(reason)). The plan must start at the
//      requested t_start and be consistent (phases, segments, footsteps).
//   3. pre_step(t) (every tick, before the locomotion machine steps): at the first
//      tick with t >= t_start, the locomotion machine is asked to enter the first
//      walking state (Left/RightContactTransitionStart).
//   In lockstep the shell does not run the tick at t >= t_start until the plan is
//   delivered or walking.plan_timeout (wall) has passed (then reject()), so a run
//   is reproducible; plan_due(t) tells it when to wait.
// Continuous walking (walk-velocity / walk-stop, and a discrete command issued while walking):
//   the target velocity is held here; at every touchdown of step i that is not the plan's last,
//   on_touchdown() asks for a continuation: a plan that starts at the splice time t_s (the
//   middle of the double support after step i, where ContactTransitionEnd hands over to the
//   next ContactTransitionStart), from the current plan's CoM / DCM / DCM velocity at t_s (so
//   the reference stays C1), with the soles where the plans put them, continue_from = the landed foot, the rest
//   of the double support as its initial transfer, and the per-step velocity ramped towards the
//   target (velocity_ramp * T). The continuation is kept apart (next plan) and swapped in by
//   advance() at t_s; the locomotion machine then counts its steps from 0. A continuation that
//   is refused or late leaves the current plan, which ends with its closing step (feet
//   together), and ends velocity mode. walk-stop asks for a continuation of one closing step.
// Walking-state bookkeeping: step() is the footstep being prepared / swung /
// landed; swing_start/swing_end/transfer_end give plan times (robot time, s).
// Real-time safety: pre_step(), the queries and update_dcm() do not allocate;
// request() and deliver() are called from message handlers (deliver copies into
// storage reserved for walking.max_steps).
#pragma once

#include <array>
#include <memory>
#include <string>

#include "rpc/controller/dcm_manager.hpp"
#include "rpc/planning/locomotion_plan.hpp"
#include "rpc/controller/max_normal_force_manager.hpp"
#include "rpc/planning/plan_request.hpp"
#include "rpc/controller/swing_foot_manager.hpp"
#include "rpc/controller/walking_config.hpp"

namespace rpc::controller {

using rpc::planning::LocomotionPlan;
using rpc::planning::PlanRequest;

class ControlArchitecture;

class WalkingCoordinator {
 public:
  /// Throws ConfigError when the configured tasks / contacts do not exist.
  WalkingCoordinator(ControlArchitecture& arch, const WalkingConfig& cfg);

  // ---- handshake ----
  /// A discrete command: from Balance it starts a walk; while walking it continues the walk
  /// from the next touchdown with the command's increments (and ends velocity mode).
  bool request(rpc::planning::WalkCommand command, double now, const char** reason);
  /// walk-velocity (vx, vy [m/s], yaw rate [rad/s]): starts walking from Balance or updates
  /// the target while walking; clamped to walking.max_velocity. increment: v is added to the
  /// current target (0 outside velocity mode): the console's walk-v*-up / -down keys.
  bool set_velocity(const double* v, int n, double now, const char** reason, bool increment = false);
  /// walk-stop: the next touchdown's continuation is a closing step; then Balance.
  bool stop(const char** reason);
  /// Called by ContactTransitionEnd at the touchdown of step i (not the plan's last); t_splice:
  /// when the state hands over to the next swing's ContactTransitionStart.
  void on_touchdown(int i, double now, double t_splice);
  bool velocity_mode() const { return velocity_mode_; }
  const Eigen::Vector3d& velocity_target() const { return vel_target_; }
  /// The velocity of the footsteps being walked (ramped), vx, vy, yaw rate.
  const Eigen::Vector3d& velocity_step() const { return vel_step_; }
  int continuations() const { return continuations_; }
  bool take_request(PlanRequest& out);
  bool awaiting_plan() const { return awaiting_; }
  /// True when the tick at time t must wait for the pending plan.
  bool plan_due(double t) const { return awaiting_ && t >= pending_.t_start - 1e-7; }
  int pending_id() const { return pending_.request_id; }
  bool deliver(const LocomotionPlan& plan, const char** reason);
  void reject(const char* reason);
  const char* last_reason() const { return last_reason_; }

  // ---- per tick ----
  void pre_step(double t);
  void update_dcm(double t);
  /// Measured foot contacts (from STATE), when the input has them.
  void set_measured_contacts(bool left, bool right) {
    contact_meas_[0] = left;
    contact_meas_[1] = right;
    has_contact_meas_ = true;
  }

  // ---- for the walking states ----
  const LocomotionPlan& plan() const { return plan_; }
  bool walking() const { return walking_; }
  int step() const { return step_; }
  int num_steps() const { return static_cast<int>(plan_.footsteps.size()); }
  const rpc::planning::Footstep& footstep(int i) const {
    return plan_.footsteps[static_cast<std::size_t>(i)];
  }
  bool step_is_left(int i) const { return footstep(i).side == rpc::planning::FootSide::Left; }
  double swing_start(int i) const;
  double swing_end(int i) const;
  /// End of the double support after swing i (robot time).
  double ds_end(int i) const;
  double plan_end() const { return plan_.t_end(); }
  /// End of a step's double support (ContactTransitionEnd's exit at `now`): the next step, or
  /// step 0 of the continuation that starts now.
  void advance(double now);
  SwingFootManager& foot(bool left) { return *feet_[left ? 0 : 1]; }
  MaxNormalForceManager& force(bool left) { return *force_[left ? 0 : 1]; }
  DcmManager& dcm() { return *dcm_; }
  /// The plan's DCM at robot time t (valid while walking()).
  Eigen::Vector3d dcm_des(double t) const { return dcm_->dcm(t); }
  /// The swing of that foot is over at `now`: with measured contacts, on contact (early or late;
  /// a late one searches down) or when the search ran out; without, at the swing's end or when the
  /// sole is within touchdown_height of its footstep.
  bool swing_done(bool left, double now) const;
  /// Ends the walk: holds the final CoM / torso in the floating-base manager.
  void finish(double now);
  const WalkingConfig& config() const { return cfg_; }
  int plans_completed() const { return plans_completed_; }

 private:
  int phase_of_swing(int i) const;
  bool check_plan(const LocomotionPlan& p, const char** reason) const;
  void fill_stance(PlanRequest& r) const;
  void index_swings();
  /// A start request from Balance (command, velocity).
  void start_request(rpc::planning::WalkCommand command, double now);

  ControlArchitecture& arch_;
  WalkingConfig cfg_;
  std::unique_ptr<DcmManager> dcm_;
  std::array<std::unique_ptr<SwingFootManager>, 2> feet_;  ///< [left, right]
  std::array<MaxNormalForceManager*, 2> force_{};
  PlanRequest pending_;
  LocomotionPlan plan_, next_;  ///< the plan walked; a continuation waiting for its splice time
  bool has_next_ = false;
  bool velocity_mode_ = false, stop_requested_ = false, discrete_pending_ = false;
  rpc::planning::WalkCommand discrete_ = rpc::planning::WalkCommand::Forward;
  Eigen::Vector3d vel_target_ = Eigen::Vector3d::Zero(), vel_step_ = Eigen::Vector3d::Zero();
  int continuations_ = 0, splice_step_ = -1;
  std::array<rpc::planning::Footstep, 2> planned_sole_;  ///< [left, right] where the plan put them
  double step_period_ = 0.5;  ///< s; from the plan walked (nominal until the first plan)
  std::array<int, 64> swing_phase_{};
  bool outgoing_ = false, awaiting_ = false, has_plan_ = false, walking_ = false;
  int next_id_ = 1, step_ = 0, plans_completed_ = 0;
  std::array<bool, 2> contact_meas_{};
  bool has_contact_meas_ = false;
  const char* last_reason_ = "";
  const std::string first_left_ = "LeftContactTransitionStart",
                    first_right_ = "RightContactTransitionStart";
};

}  // namespace rpc::controller
