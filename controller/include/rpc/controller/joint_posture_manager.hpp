// JointPostureManager: minimum-jerk trajectory of every joint of a joint task
// from its current positions to a target posture (the Initialize state), then
// holds the target.
// Real-time safety: no allocation after construction (one scalar curve per joint).
#pragma once

#include <vector>

#include "rpc/interp/min_jerk_curve.hpp"
#include "rpc/wbc/task.hpp"

namespace rpc::controller {

class JointPostureManager {
 public:
  explicit JointPostureManager(rpc::wbc::Task& task)
      : task_(task), curves_(static_cast<std::size_t>(task.dim())), p_(task.dim()), v_(task.dim()), a_(task.dim()) {}

  /// `from` and `to` in the task's joint order (size dim()).
  void plan(double t0, double duration, const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
    for (int i = 0; i < task_.dim(); ++i) {
      curves_[static_cast<std::size_t>(i)] = rpc::interp::MinJerkCurve(t0, t0 + duration, from[i], 0.0, 0.0, to[i], 0.0, 0.0);
    }
  }
  void update(double t) {
    for (int i = 0; i < task_.dim(); ++i) {
      const auto s = curves_[static_cast<std::size_t>(i)].evaluate(t);
      p_[i] = s.pos;
      v_[i] = s.vel;
      a_[i] = s.acc;
    }
    task_.set_desired_pos(p_);
    task_.set_desired_vel(v_);
    task_.set_desired_acc(a_);
  }
  /// Target position of joint `index` at time t (past or future).
  double position(int index, double t) const { return curves_[static_cast<std::size_t>(index)].evaluate(t).pos; }
  /// Sets one joint's final value (e.g. the gripper) from now on.
  void set_target(double t0, double duration, int index, double from, double to) {
    curves_[static_cast<std::size_t>(index)] = rpc::interp::MinJerkCurve(t0, t0 + duration, from, 0.0, 0.0, to, 0.0, 0.0);
  }

 private:
  rpc::wbc::Task& task_;
  std::vector<rpc::interp::MinJerkCurve> curves_;
  Eigen::VectorXd p_, v_, a_;
};

}  // namespace rpc::controller
