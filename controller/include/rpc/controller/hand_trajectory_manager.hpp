// HandTrajectoryManager: moves an end-effector (a LinkPosTask + LinkOriTask
// pair) to a target pose along a minimum-jerk position curve and a Hermite
// quaternion curve, then holds it. The target may be given in the world or in
// the torso frame; a torso-frame target is re-expressed in the world at every
// tick with the torso's current pose, so the hand stays put relative to the
// torso while the robot walks.
// Integral action (set_integral(ki, a_max)): the position task's acceleration gets
//   a += ki * I,  I += e dt (e: the task's world position error of the previous tick),
// |ki I| clamped to a_max per axis (anti-windup), so a constant unmodelled load on the hand (a
// payload: with kp = 400 1/s^2 a 2 kg payload sagged 2.5-2.8 cm) is held without a steady
// error. ki = 0 (default): no integral. Stable for ki < kp kd (Routh, double integrator).
// Real-time safety: plan() and update() do not allocate.
#pragma once

#include <Eigen/Geometry>

#include "rpc/interp/hermite_quaternion_curve.hpp"
#include "rpc/interp/quaternion_exp_log.hpp"
#include "rpc/interp/min_jerk_curve_vec.hpp"
#include "rpc/wbc/task.hpp"

namespace rpc::controller {

class HandTrajectoryManager {
 public:
  HandTrajectoryManager(rpc::wbc::Task& pos, rpc::wbc::Task& ori, bool torso_reference)
      : pos_(pos), ori_(ori), torso_ref_(torso_reference) {}

  void set_integral(double ki, double a_max) {
    ki_ = ki;
    i_max_ = ki > 0.0 ? a_max / ki : 0.0;
    integral_.setZero();
  }
  const Eigen::Vector3d& integral() const { return integral_; }

  /// Both tasks on or off (the manipulation Posture state turns them off); the integral restarts.
  void set_enabled(bool on) {
    pos_.set_enabled(on);
    ori_.set_enabled(on);
    integral_.setZero();
  }

  /// From (p0, q0) to (p1, q1), both in the reference frame (world or torso).
  void plan(double t0, double duration, const Eigen::Vector3d& p0, const Eigen::Quaterniond& q0,
            const Eigen::Vector3d& p1, const Eigen::Quaterniond& q1) {
    pos_curve_ = rpc::interp::MinJerkCurveVec<3>(t0, t0 + duration, p0, p1);
    ori_curve_ = rpc::interp::HermiteQuaternionCurve(t0, t0 + duration, q0, Eigen::Vector3d::Zero(), q1,
                                                     Eigen::Vector3d::Zero());
    t1_ = t0 + duration;
  }
  /// A new target while moving (streaming teleop): from the curve's state at t (position,
  /// velocity and acceleration; orientation and angular velocity) to (p1, q1), so the reference
  /// continues without a jump in position, velocity or acceleration. The end velocity is the
  /// stream's: when the previous target came at most kStreamWindow before, (p1 - p_prev) / dt and
  /// log(q1 q_prev^-1) / dt (a 50 Hz stream of targets, each reached in one period, then moves at
  /// the stream's speed instead of stopping at every target: stop-and-go over 20 ms needs ~50 m/s^2
  /// for a 0.16 m/s circle); otherwise at rest. After the curve ended this starts from its final pose.
  void retarget(double t, double duration, const Eigen::Vector3d& p1, const Eigen::Quaterniond& q1) {
    Eigen::Vector3d p, v, a, w, dw;
    Eigen::Quaterniond q;
    pos_curve_.evaluate(t, p, v, a);
    ori_curve_.evaluate(t, q, w, dw);
    Eigen::Vector3d v1 = Eigen::Vector3d::Zero(), w1 = Eigen::Vector3d::Zero();
    const double dt = t - t_last_;
    if (continues_stream(t)) {
      v1 = (p1 - p_last_) / dt;
      w1 = rpc::interp::quat_log(q1 * q_last_.conjugate()) / dt;
    }
    p_last_ = p1;
    q_last_ = q1;
    t_last_ = t;
    pos_curve_ = rpc::interp::MinJerkCurveVec<3>(t, t + duration, p, v, a, p1, v1, Eigen::Vector3d::Zero());
    ori_curve_ = rpc::interp::HermiteQuaternionCurve(t, t + duration, q, w, q1, w1);
    t1_ = t + duration;
  }
  /// Targets closer together than this form a stream (s).
  static constexpr double kStreamWindow = 0.1;
  /// Robot time of the last retarget() (-1e9 before the first).
  double last_target_time() const { return t_last_; }
  /// A target at t continues a stream: the previous one came at most kStreamWindow before.
  bool continues_stream(double t) const {
    const double dt = t - t_last_;
    return dt > 1e-6 && dt <= kStreamWindow;
  }
  /// The curve's position at t (reference frame).
  Eigen::Vector3d position_at(double t) const { return pos_curve_.position(t); }
  /// Sets the tasks' desired values; X_WT: current torso pose (ignored for a
  /// world reference), torso at rest.
  void update(double t, const Eigen::Matrix3d& R_WT, const Eigen::Vector3d& p_WT) {
    update(t, R_WT, p_WT, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
  /// Same with the torso's world-frame twist (v_WT, w_WT): a torso-frame target
  /// p_T moves in the world as p = p_WT + r, r = R_WT p_T, with
  ///   v = v_WT + w x r + R_WT v_T,  a = R_WT a_T + 2 w x (R_WT v_T) + w x (w x r)
  /// (torso acceleration neglected), so the hand keeps up with a walking torso.
  void update(double t, const Eigen::Matrix3d& R_WT, const Eigen::Vector3d& p_WT, const Eigen::Vector3d& v_WT,
              const Eigen::Vector3d& w_WT) {
    Eigen::Vector3d p, v, a, w, dw;
    Eigen::Quaterniond q;
    pos_curve_.evaluate(t, p, v, a);
    ori_curve_.evaluate(t, q, w, dw);
    if (torso_ref_) {
      const Eigen::Vector3d r = R_WT * p, vr = R_WT * v;
      p = r + p_WT;
      v = v_WT + w_WT.cross(r) + vr;
      a = R_WT * a + 2.0 * w_WT.cross(vr) + w_WT.cross(w_WT.cross(r));
      q = Eigen::Quaterniond(R_WT) * q;
      const Eigen::Vector3d wr = R_WT * w;
      w = w_WT + wr;
      dw = R_WT * dw + w_WT.cross(wr);
    }
    if (ki_ > 0.0) {
      const double dt = t - t_int_;
      if (dt > 0.0 && dt < 0.1 && pos_.pos_err().size() == 3) {
        integral_ += pos_.pos_err() * dt;
        integral_ = integral_.cwiseMax(-i_max_).cwiseMin(i_max_);
      }
      t_int_ = t;
      a += ki_ * integral_;
    }
    pos_.set_desired_pos(p);
    pos_.set_desired_vel(v);
    pos_.set_desired_acc(a);
    ori_.set_desired_pos(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
    ori_.set_desired_vel(w);
    ori_.set_desired_acc(dw);
  }
  bool done(double t) const { return t >= t1_; }
  bool torso_reference() const { return torso_ref_; }
  Eigen::Vector3d target_pos() const { return pos_curve_.position(pos_curve_.t1()); }
  Eigen::Quaterniond target_ori() const { return ori_curve_.orientation(ori_curve_.t1()); }
  rpc::wbc::Task& pos_task() { return pos_; }
  rpc::wbc::Task& ori_task() { return ori_; }

 private:
  rpc::wbc::Task& pos_;
  rpc::wbc::Task& ori_;
  bool torso_ref_;
  rpc::interp::MinJerkCurveVec<3> pos_curve_;
  rpc::interp::HermiteQuaternionCurve ori_curve_;
  double t1_ = 0.0;
  Eigen::Vector3d p_last_ = Eigen::Vector3d::Zero();  ///< the previous retarget's target and time
  Eigen::Quaterniond q_last_ = Eigen::Quaterniond::Identity();
  double t_last_ = -1e9;
  double ki_ = 0.0, i_max_ = 0.0, t_int_ = -1e9;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
};

}  // namespace rpc::controller
