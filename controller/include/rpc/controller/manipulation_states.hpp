// Manipulation states, independent of locomotion:
//   Hold  — every hand holds its last target (in its reference frame);
//           accepts Reach.
//   Reach — hand trajectories planned by reach_to() run; back to Hold when
//           all are done; accepts Reach again (re-targeting).
#pragma once

#include <Eigen/Geometry>

#include "rpc/controller/state_machine.hpp"

namespace rpc::controller {

class ControlArchitecture;

class HandHoldState : public State {
 public:
  explicit HandHoldState(ControlArchitecture& arch);
  void first_visit(double now) override;
  void one_step(double now) override;
  bool end_of_state(double) const override { return false; }
  bool accepts_interrupt(const std::string& target) const override { return target == "Reach"; }

 private:
  ControlArchitecture& arch_;
  bool initialized_ = false;
};

class HandReachState : public State {
 public:
  explicit HandReachState(ControlArchitecture& arch);
  void first_visit(double) override {}
  void one_step(double now) override;
  bool end_of_state(double now) const override;
  const std::string& next_state() const override { return next_; }
  bool accepts_interrupt(const std::string& target) const override { return target == "Reach"; }

 private:
  ControlArchitecture& arch_;
  std::string next_ = "Hold";
};

/// Plans hand `index` from its current target to (p, q) in its reference frame
/// over `duration` and requests Reach. Returns false with a reason when refused.
bool reach_to(ControlArchitecture& arch, int index, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
              double duration, double now, const char** reason);

/// Current pose of hand `index` in its reference frame.
void hand_pose(const ControlArchitecture& arch, int index, Eigen::Vector3d& p, Eigen::Quaterniond& q);
/// A pose in the torso frame to the world at the current torso pose (in place), and back.
void torso_to_world(const ControlArchitecture& arch, Eigen::Vector3d& p, Eigen::Quaterniond& q);
void world_to_torso(const ControlArchitecture& arch, Eigen::Vector3d& p, Eigen::Quaterniond& q);

}  // namespace rpc::controller
