#include "rpc/controller/walking_states.hpp"

#include "rpc/controller/control_architecture.hpp"
#include "rpc/controller/walking_coordinator.hpp"
#include "rpc/planning/yaw.hpp"

namespace rpc::controller {

namespace {
std::string side_name(bool left, const char* kind) {
  return std::string(left ? "Left" : "Right") + kind;
}
}  // namespace

ContactTransitionStartState::ContactTransitionStartState(ControlArchitecture&,
                                                         WalkingCoordinator& walk, bool left)
    : State(side_name(left, "ContactTransitionStart")),
      walk_(walk),
      left_(left),
      next_(side_name(left, "SingleSupportSwing")) {}

void ContactTransitionStartState::first_visit(double now) {
  t_end_ = walk_.swing_start(walk_.step());
  MaxNormalForceManager& f = walk_.force(left_);
  f.ramp(now, t_end_ - now, f.contact().max_normal_force(), 0.0);
}

void ContactTransitionStartState::one_step(double now) {
  walk_.update_dcm(now);
  walk_.foot(!left_).update(now);  // the other foot's landing ramp, if it is still running
}

SingleSupportSwingState::SingleSupportSwingState(ControlArchitecture&, WalkingCoordinator& walk,
                                                 bool left)
    : State(side_name(left, "SingleSupportSwing")),
      walk_(walk),
      left_(left),
      next_(side_name(left, "ContactTransitionEnd")) {}

void SingleSupportSwingState::first_visit(double now) {
  const int i = walk_.step();
  t_end_ = walk_.swing_end(i);
  const rpc::planning::Footstep& target = walk_.footstep(i);
  walk_.force(left_).ramp(now, 1e-3, 0.0, 0.0);
  walk_.foot(left_).lift_off(now, t_end_, target, walk_.config().swing_height);
  using rpc::planning::yaw_of;
  const double stance_yaw = yaw_of(walk_.foot(!left_).sole_orientation());
  const double yaw = rpc::planning::mean_yaw(stance_yaw, yaw_of(target.orientation));
  walk_.dcm().plan_torso(now, t_end_, rpc::planning::yaw_quaternion(yaw));
}

void SingleSupportSwingState::one_step(double now) {
  walk_.update_dcm(now);
  walk_.foot(left_).update(now);
}

bool SingleSupportSwingState::end_of_state(double now) const {
  return walk_.swing_done(left_, now);
}

void SingleSupportSwingState::last_visit(double now) {
  if (now < t_end_ - 1e-7) ++early_;
  if (now > t_end_ + 1e-7) ++late_;
  walk_.foot(left_).touch_down(now);
}

ContactTransitionEndState::ContactTransitionEndState(ControlArchitecture&, WalkingCoordinator& walk,
                                                     bool left)
    : State(side_name(left, "ContactTransitionEnd")), walk_(walk), left_(left) {}

void ContactTransitionEndState::first_visit(double now) {
  const int i = walk_.step();
  const bool last = i + 1 >= walk_.num_steps();
  const double ds_end = walk_.ds_end(i);
  const double t_ramp = last ? ds_end : 0.5 * (walk_.swing_end(i) + ds_end);
  MaxNormalForceManager& f = walk_.force(left_);
  f.ramp(now, std::max(t_ramp - now, 1e-3), 0.0, f.full());
  if (last) {
    t_end_ = walk_.plan_end();
    next_ = &to_balance_;
  } else {
    t_end_ = std::max(t_ramp, now);
    next_ = walk_.step_is_left(i + 1) ? &to_left_ : &to_right_;
    walk_.on_touchdown(i, now, t_end_);  // continuous walking: ask for the continuation
  }
}

void ContactTransitionEndState::one_step(double now) {
  walk_.update_dcm(now);
  walk_.foot(left_).update(now);  // the landed foot's task weights ramp down
}

void ContactTransitionEndState::last_visit(double now) {
  walk_.advance(now);
  if (walk_.step() >= walk_.num_steps()) walk_.finish(now);
}

}  // namespace rpc::controller
