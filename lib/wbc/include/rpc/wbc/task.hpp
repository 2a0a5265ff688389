// Task: an operational-space motion objective of the whole-body controllers.
//
// Every task of dimension d exposes, after update(robot, q, v):
//   J        (d x nv)   task Jacobian, xdot = J v
//   Jdot_v   (d)        bias acceleration, xddot = J qddot + Jdot_v
//   pos_err  (d)        position error (x_des - x; orientation: rotation vector,
//                       see rotation_error.hpp; zero for momentum tasks)
//   vel_err  (d)        velocity error xdot_des - J v
//   xddot_cmd (d)       xddot_des + kp .* pos_err + kd .* vel_err   (element-wise)
// and a per-dimension weight vector (diagonal cost weight used by IHWBC; WBIC uses
// the list order as priority and ignores the weight).
// Desired values: set_desired_pos (size pos_dim(): d for Euclidean tasks, 4 =
// quaternion (w,x,y,z) for orientation tasks, 0 for momentum tasks),
// set_desired_vel (d), set_desired_acc (d). Frames and units are those of the
// concrete task (world frame, SI).
//
// Adding a task: derive, call Task(name, dim, pos_dim, nv) and implement
// compute(robot, q, v), which must fill J_, Jdot_v_, pos_, pos_err_, vel_
// (current task velocity J v) from the current RobotSystem state; the base
// class forms vel_err_ and xddot_cmd_.
//
// Real-time safety: update(), setters and getters never allocate (sizes are checked
// with assert inside the loop; the constructor sizes everything). Gains may be
// changed at any time from the control thread (TaskGainHandler).
#pragma once

#include <Eigen/Core>
#include <string>

#include "rpc/model/robot_system.hpp"

namespace rpc::wbc {

using rpc::model::RobotSystem;
using VecRef = Eigen::Ref<const Eigen::VectorXd>;

class Task {
 public:
  /// dim >= 1, pos_dim >= 0, nv >= 1. Gains default to 0, weights to 1.
  Task(std::string name, int dim, int pos_dim, int nv);
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  /// Recomputes J, Jdot_v, errors and xddot_cmd. Precondition: robot.update(q, v)
  /// ran on the same q (nq) and v (nv).
  void update(const RobotSystem& robot, const VecRef& q, const VecRef& v);

  const std::string& name() const { return name_; }
  int dim() const { return dim_; }
  int pos_dim() const { return pos_dim_; }
  bool enabled() const { return enabled_; }
  /// Disabled tasks are skipped by the WBCs (no allocation, no resize).
  void set_enabled(bool on) { enabled_ = on; }

  // Gains: vectors of size dim(), or one scalar for every dimension. The vector
  // setters return false (and change nothing) on a size mismatch.
  bool set_kp(const VecRef& kp);
  bool set_kd(const VecRef& kd);
  bool set_weight(const VecRef& w);
  void set_kp(double kp) { kp_.setConstant(kp); }
  void set_kd(double kd) { kd_.setConstant(kd); }
  void set_weight(double w) { w_.setConstant(w); }
  const Eigen::VectorXd& kp() const { return kp_; }
  const Eigen::VectorXd& kd() const { return kd_; }
  const Eigen::VectorXd& weight() const { return w_; }

  // Desired trajectory point; false (nothing changed) on a size mismatch.
  bool set_desired_pos(const VecRef& pos);
  bool set_desired_vel(const VecRef& vel);
  bool set_desired_acc(const VecRef& acc);
  const Eigen::VectorXd& desired_pos() const { return pos_des_; }
  const Eigen::VectorXd& desired_vel() const { return vel_des_; }
  const Eigen::VectorXd& desired_acc() const { return acc_des_; }

  // Results of update().
  const Eigen::MatrixXd& jacobian() const { return J_; }
  const Eigen::VectorXd& jdot_v() const { return Jdot_v_; }
  const Eigen::VectorXd& pos() const { return pos_; }  ///< current position (pos_dim)
  const Eigen::VectorXd& vel() const { return vel_; }  ///< current velocity J v (dim)
  const Eigen::VectorXd& pos_err() const { return pos_err_; }
  const Eigen::VectorXd& vel_err() const { return vel_err_; }
  const Eigen::VectorXd& xddot_cmd() const { return xddot_cmd_; }

 protected:
  /// Fills J_, Jdot_v_, pos_, pos_err_ and vel_ (see the file comment).
  virtual void compute(const RobotSystem& robot, const VecRef& q, const VecRef& v) = 0;

  Eigen::MatrixXd J_;
  Eigen::VectorXd Jdot_v_, pos_, vel_, pos_err_, vel_err_, xddot_cmd_;
  Eigen::VectorXd pos_des_, vel_des_, acc_des_;

 private:
  std::string name_;
  int dim_ = 0;
  int pos_dim_ = 0;
  bool enabled_ = true;
  Eigen::VectorXd kp_, kd_, w_;
};

}  // namespace rpc::wbc
