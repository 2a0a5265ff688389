// DcmManager: moves a received DCM plan into the CoM and torso-orientation
// tasks (through the FloatingBaseManager's setters).
//
// CoM reference at robot time t (plan time tau = t - t_start, clamped to the plan):
//   x_d, xdot_d          from the plan's CoM Hermite pieces,
//   xi_d, xidot_d        from the plan's DCM Hermite pieces,
//   xddot_d = -omega (xdot_d - xidot_d)      (CoM dynamics xdot = -omega (x - xi)),
//   plus DCM feedback    xddot_d += k_xi omega (xi_d - xi),  xi = x + xdot / omega
//   (k_xi = walking.dcm_feedback; 0 disables it), all in the world frame.
// Torso: a yaw-only HermiteQuaternionCurve planned per swing by plan_torso()
// (from the current desired orientation, zero end angular velocities), held
// outside swings.
// Real-time safety: update(), plan_torso() and the queries do not allocate
// (piece lookup by a forward cursor, binary search on a jump).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "rpc/controller/floating_base_manager.hpp"
#include "rpc/planning/locomotion_plan.hpp"
#include "rpc/interp/hermite_quaternion_curve.hpp"

namespace rpc::controller {

using rpc::planning::LocomotionPlan;

class DcmManager {
 public:
  DcmManager(FloatingBaseManager& fb, double dcm_feedback) : fb_(fb), k_xi_(dcm_feedback) {}

  /// Starts tracking `plan` (kept by reference; must outlive the tracking).
  /// Holds the torso at `torso_now` until the first plan_torso().
  void start(const LocomotionPlan& plan, const Eigen::Quaterniond& torso_now);
  /// Sets the CoM and torso task targets at time t; com/com_vel: measured CoM (world).
  void update(double t, const Eigen::Vector3d& com, const Eigen::Vector3d& com_vel);
  /// Torso yaw from its current desired orientation to `to` over [t0, t1].
  void plan_torso(double t0, double t1, const Eigen::Quaterniond& to);

  /// Plan queries at robot time t (world, m and m/s).
  Eigen::Vector3d com(double t) const;
  Eigen::Vector3d com_vel(double t) const;
  Eigen::Vector3d dcm(double t) const;
  Eigen::Vector3d dcm_vel(double t) const;
  Eigen::Quaterniond torso_target() const { return torso_.orientation(torso_.t1()); }
  bool active() const { return plan_ != nullptr; }
  /// The plan object was replaced in place (a continuation swapped in): restart the cursors,
  /// keep the torso curve.
  void restart() { com_cursor_ = dcm_cursor_ = 0; }
  void stop() { plan_ = nullptr; }

 private:
  /// Index of the piece of `segs` holding plan time tau (cursor updated).
  std::size_t find(const std::vector<rpc::planning::HermiteSegment>& segs, double tau,
                   std::size_t& cursor) const;
  void eval(const std::vector<rpc::planning::HermiteSegment>& segs, double t, std::size_t& cursor,
            Eigen::Vector3d& p, Eigen::Vector3d& v) const;

  FloatingBaseManager& fb_;
  double k_xi_;
  const LocomotionPlan* plan_ = nullptr;
  mutable std::size_t com_cursor_ = 0, dcm_cursor_ = 0;
  rpc::interp::HermiteQuaternionCurve torso_;
};

}  // namespace rpc::controller
