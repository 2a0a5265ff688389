// Manipulation states, independent of locomotion:
//   Hold  — every hand holds its last target (in its reference frame);
//           accepts Reach.
//   Reach — hand trajectories planned by reach_to() run; back to Hold when
//           all are done; accepts Reach again (re-targeting) and Teleop.
//   Teleop — the paper's teleoperation state: a stream of targets (each within
//           HandTrajectoryManager::kStreamWindow of the previous one, e.g. 50 Hz from a
//           tracking device), every one retargeted from the current reference; it stays
//           between targets and goes back to Hold when the last curve is done and no target
//           has come for kStreamWindow (a target after a longer gap is a Reach).
//   Posture — operator `posture-<name>` (manipulation.postures): the named joints' targets of
//           the joint task move to the posture (min-jerk, ControlArchitecture::request_posture)
//           and the hands' tasks are off, so the arms follow the joint task; it stays until a
//           hand target (Reach / Teleop, from the hand's current pose: the hands' references
//           follow the hands while in Posture) or another posture.
//   Hold, Reach and Teleop accept Posture.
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
  bool accepts_interrupt(const std::string& target) const override {
    return target == "Reach" || target == "Teleop" || target == "Posture";
  }

 private:
  ControlArchitecture& arch_;
  bool initialized_ = false;
};

class PostureState : public State {
 public:
  explicit PostureState(ControlArchitecture& arch);
  void first_visit(double now) override;
  void one_step(double now) override;
  bool end_of_state(double) const override { return false; }
  void last_visit(double now) override;
  bool accepts_interrupt(const std::string& target) const override {
    return target == "Reach" || target == "Teleop" || target == "Posture";
  }

 private:
  ControlArchitecture& arch_;
};

/// Reach, or with `stream` Teleop (see above): the same hand update, different ends.
class HandReachState : public State {
 public:
  explicit HandReachState(ControlArchitecture& arch, bool stream = false);
  void first_visit(double) override {}
  void one_step(double now) override;
  bool end_of_state(double now) const override;
  const std::string& next_state() const override { return next_; }
  bool accepts_interrupt(const std::string& target) const override {
    return target == "Reach" || target == "Teleop" || target == "Posture";
  }

 private:
  ControlArchitecture& arch_;
  bool stream_;
  std::string next_ = "Hold";
};

/// Plans hand `index` from its current reference to (p, q) in its reference frame over
/// `duration` and requests Reach, or Teleop when the target continues a stream. Returns false
/// with a reason when refused.
bool reach_to(ControlArchitecture& arch, int index, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
              double duration, double now, const char** reason);

/// Current pose of hand `index` in its reference frame.
void hand_pose(const ControlArchitecture& arch, int index, Eigen::Vector3d& p, Eigen::Quaterniond& q);
/// A pose in the torso frame to the world at the current torso pose (in place), and back.
void torso_to_world(const ControlArchitecture& arch, Eigen::Vector3d& p, Eigen::Quaterniond& q);
void world_to_torso(const ControlArchitecture& arch, Eigen::Vector3d& p, Eigen::Quaterniond& q);

}  // namespace rpc::controller
