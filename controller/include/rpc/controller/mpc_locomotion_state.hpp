// MPCLocomotion: convex-MPC locomotion (MpcCoordinator), entered from Balance by the operator's
// mpc-start; mpc-stop (or balance) makes the coordinator set the feet down and stand, and the
// state ends into Balance (which holds the CoM over the new support centre).
// Real-time safety: every callback is allocation-free.
#pragma once

#include "rpc/controller/state_machine.hpp"

namespace rpc::controller {

class ControlArchitecture;
class MpcCoordinator;

class MpcLocomotionState : public State {
 public:
  MpcLocomotionState(ControlArchitecture& arch, MpcCoordinator& mpc);
  void first_visit(double now) override;
  void one_step(double now) override;
  bool end_of_state(double now) const override;
  void last_visit(double now) override;
  const std::string& next_state() const override { return next_; }

 private:
  ControlArchitecture& arch_;
  MpcCoordinator& mpc_;
  std::string next_ = "Balance";
};

}  // namespace rpc::controller
