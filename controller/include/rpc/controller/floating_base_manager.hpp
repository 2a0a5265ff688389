// FloatingBaseManager: moves the CoM task and the torso orientation task along
// smooth trajectories — a minimum-jerk CoM curve (world frame) and a cubic
// Hermite quaternion curve for the torso, both from rest to rest — and holds
// their final values afterwards.
// Real-time safety: plan(), update(), hold() do not allocate (fixed-size curves).
#pragma once

#include <Eigen/Geometry>

#include "rpc/interp/hermite_quaternion_curve.hpp"
#include "rpc/interp/min_jerk_curve_vec.hpp"
#include "rpc/wbc/task.hpp"

namespace rpc::controller {

class FloatingBaseManager {
 public:
  /// `ori` may be null (robots without a torso orientation task).
  FloatingBaseManager(rpc::wbc::Task& com, rpc::wbc::Task* ori) : com_(com), ori_(ori) {}

  void plan(double t0, double duration, const Eigen::Vector3d& com_from, const Eigen::Vector3d& com_to,
            const Eigen::Quaterniond& ori_from, const Eigen::Quaterniond& ori_to) {
    com_curve_ = rpc::interp::MinJerkCurveVec<3>(t0, t0 + duration, com_from, com_to);
    ori_curve_ = rpc::interp::HermiteQuaternionCurve(t0, t0 + duration, ori_from, Eigen::Vector3d::Zero(), ori_to,
                                                     Eigen::Vector3d::Zero());
  }
  /// Sets the tasks' desired values at time t (after the end: the final values).
  void update(double t) {
    Eigen::Vector3d p, v, a;
    com_curve_.evaluate(t, p, v, a);
    set_com(p, v, a);
    if (ori_ != nullptr) {
      Eigen::Quaterniond q;
      Eigen::Vector3d w, dw;
      ori_curve_.evaluate(t, q, w, dw);
      set_ori(q, w, dw);
    }
  }
  void set_com(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Vector3d& a) {
    const int d = com_.dim();  // 3, or 2 for an xy-only CoM task
    com_.set_desired_pos(p.head(d));
    com_.set_desired_vel(v.head(d));
    com_.set_desired_acc(a.head(d));
  }
  void set_ori(const Eigen::Quaterniond& q, const Eigen::Vector3d& w, const Eigen::Vector3d& dw) {
    if (ori_ == nullptr) return;
    Eigen::Vector4d wxyz(q.w(), q.x(), q.y(), q.z());
    ori_->set_desired_pos(wxyz);
    ori_->set_desired_vel(w);
    ori_->set_desired_acc(dw);
  }
  const rpc::interp::MinJerkCurveVec<3>& com_curve() const { return com_curve_; }
  const rpc::wbc::Task& com_task() const { return com_; }
  Eigen::Vector3d com_target() const { return com_curve_.position(com_curve_.t1()); }
  Eigen::Quaterniond ori_target() const { return ori_curve_.orientation(ori_curve_.t1()); }

 private:
  rpc::wbc::Task& com_;
  rpc::wbc::Task* ori_;
  rpc::interp::MinJerkCurveVec<3> com_curve_;
  rpc::interp::HermiteQuaternionCurve ori_curve_;
};

}  // namespace rpc::controller
