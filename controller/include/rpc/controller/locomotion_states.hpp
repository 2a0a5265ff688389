// Locomotion states of the ControlArchitecture (one small class each):
//   Initialize — joint task along a minimum-jerk curve from the current
//                posture to the nominal one; CoM and torso held; contacts
//                ramped to full load.  -> StandUp
//   StandUp    — CoM to the centre of support at the configured height and the
//                torso level, minimum-jerk.  -> Balance
//   Balance    — holds the CoM target (after a sway, returns to it smoothly);
//                accepts Swaying, the walking states and MPCLocomotion (mpc-start).
//   Swaying    — CoM = centre + A sin(2 pi f t) per axis (A, f from config),
//                with the analytic velocity and acceleration; accepts Balance.
// Real-time safety: every callback is allocation-free.
#pragma once

#include <Eigen/Core>

#include "rpc/controller/state_machine.hpp"

namespace rpc::controller {

class ControlArchitecture;

class InitializeState : public State {
 public:
  explicit InitializeState(ControlArchitecture& arch);
  void first_visit(double now) override;
  void one_step(double now) override;
  bool end_of_state(double now) const override;
  const std::string& next_state() const override { return next_; }

 private:
  ControlArchitecture& arch_;
  std::string next_ = "StandUp";
};

class StandUpState : public State {
 public:
  explicit StandUpState(ControlArchitecture& arch);
  void first_visit(double now) override;
  void one_step(double now) override;
  bool end_of_state(double now) const override;
  const std::string& next_state() const override { return next_; }

 private:
  ControlArchitecture& arch_;
  std::string next_ = "Balance";
};

class BalanceState : public State {
 public:
  explicit BalanceState(ControlArchitecture& arch);
  void first_visit(double now) override;
  void one_step(double now) override;
  bool end_of_state(double) const override { return false; }
  /// Swaying, or the first walking state of a plan (requested by the WalkingCoordinator).
  bool accepts_interrupt(const std::string& target) const override {
    return target == "Swaying" || target == "LeftContactTransitionStart" || target == "RightContactTransitionStart" ||
           target == "MPCLocomotion";
  }

 private:
  ControlArchitecture& arch_;
};

class SwayingState : public State {
 public:
  explicit SwayingState(ControlArchitecture& arch);
  void first_visit(double now) override;
  void one_step(double now) override;
  bool end_of_state(double) const override { return false; }
  bool accepts_interrupt(const std::string& target) const override { return target == "Balance"; }
  /// The commanded CoM at time t (for tests and status).
  Eigen::Vector3d commanded_com(double t) const;

 private:
  ControlArchitecture& arch_;
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  double t0_ = 0.0;
};

}  // namespace rpc::controller
