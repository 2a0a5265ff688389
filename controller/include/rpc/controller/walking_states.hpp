// Walking states of the locomotion machine (paper's names), one small class
// per kind, instantiated for each foot. X = Left or Right, "the foot" = X.
// Every state tracks the DCM plan (DcmManager) each tick.
//   XContactTransitionStart — both feet in contact; the foot's max normal force
//       ramps from its current value to 0 until the foot's planned lift-off
//       (end of the initial transfer / of the double support).  -> XSingleSupportSwing
//   XSingleSupportSwing — the foot's contact is off and its pose tasks follow the
//       swing trajectory to the planned footstep; the torso yaw turns to the mean
//       of the stance and landing yaws. Ends at the planned touchdown or earlier
//       on a detected touchdown (after touchdown_min_phase of the swing: STATE
//       foot contact or sole below footstep z + touchdown_height).  -> XContactTransitionEnd
//   XContactTransitionEnd — the foot's contact is on again; its max normal force
//       ramps 0 -> full until the middle of the double support (the end of the
//       plan after the last step). -> the next step's YContactTransitionStart at
//       the middle of the double support, or Balance at the end of the plan.
// Real-time safety: no callback allocates.
#pragma once

#include <string>

#include "rpc/controller/state_machine.hpp"

namespace rpc::controller {

class ControlArchitecture;
class WalkingCoordinator;

class ContactTransitionStartState : public State {
 public:
  ContactTransitionStartState(ControlArchitecture& arch, WalkingCoordinator& walk, bool left);
  void first_visit(double now) override;
  void one_step(double now) override;
  bool end_of_state(double now) const override { return now >= t_end_ - 1e-7; }
  const std::string& next_state() const override { return next_; }

 private:
  WalkingCoordinator& walk_;
  bool left_;
  std::string next_;
  double t_end_ = 0.0;
};

class SingleSupportSwingState : public State {
 public:
  SingleSupportSwingState(ControlArchitecture& arch, WalkingCoordinator& walk, bool left);
  void first_visit(double now) override;
  void one_step(double now) override;
  bool end_of_state(double now) const override;
  void last_visit(double now) override;
  const std::string& next_state() const override { return next_; }
  int early_touchdowns() const { return early_; }
  int late_touchdowns() const { return late_; }

 private:
  WalkingCoordinator& walk_;
  bool left_;
  std::string next_;
  double t_end_ = 0.0;
  int early_ = 0, late_ = 0;
};

class ContactTransitionEndState : public State {
 public:
  ContactTransitionEndState(ControlArchitecture& arch, WalkingCoordinator& walk, bool left);
  void first_visit(double now) override;
  void one_step(double now) override;
  bool end_of_state(double now) const override { return now >= t_end_ - 1e-7; }
  void last_visit(double now) override;
  const std::string& next_state() const override { return *next_; }

 private:
  WalkingCoordinator& walk_;
  bool left_;
  std::string to_left_ = "LeftContactTransitionStart", to_right_ = "RightContactTransitionStart",
              to_balance_ = "Balance";
  const std::string* next_ = &to_balance_;
  double t_end_ = 0.0;
};

}  // namespace rpc::controller
