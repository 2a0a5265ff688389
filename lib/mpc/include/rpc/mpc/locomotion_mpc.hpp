// LocomotionMpc: one MPC tick of velocity-commanded locomotion, from the estimator's state to
// the contact wrenches and the plan (what a planner node publishes as MPC_PLAN).
//
// update(input), at the MPC rate (normally once per MPC step dt, 20-50 Hz):
//  1. contact events per foot (contact_event.hpp) from the gait's schedule at `time` and the
//     measured contacts;
//  2. schedule over the horizon from the GaitTable (step midpoints), corrected by the events:
//     a LateTouchdown foot carries no force in step 0, an EarlyTouchdown foot carries force
//     from step 0 until its scheduled stance begins;
//  3. reference from the velocity command (fill_velocity_reference), CoM height = ground +
//     height, ground = mean z of the feet in contact (kept while none is);
//  4. contact points: a foot in its current stance stays where it is measured; a stance that
//     starts later in the horizon (touchdown at t_td) is placed by raibert_foothold() with the
//     hip predicted at t_td, hip = p + D(t_td - t) + Rz(yaw + yaw_rate_cmd (t_td - t)) hip_H
//     (D: heading_displacement of the measured heading-frame velocity turning at the
//     commanded rate), at the height of that foot's last contact (uneven ground shows up as
//     early / late touchdowns, handled by the contact events); with foot_placement.rule
//     kCapturePoint (two feet) by capture_point_foothold() instead, the CoM state at t_td
//     taken from the last plan (solution(), one update old; the measured state moving on
//     with the command before the first plan or after a failed solve), step duration
//     period / 2, nominal offset Rz(yaw + yaw_rate_cmd (t_td - t)) hip_H;
//     surface contacts are yawed as measured (current stance) or as the reference at t_td;
//  5. inertias: fixed (Di Carlo, config.mpc.body_inertia), or VI-MPC when an InertiaPredictor
//     is attached and the input carries predicted joint positions;
//  6. u_ref = equal weight sharing (config.weight_sharing), ConvexMpc::update().
// Outputs: solution() (wrenches of the first step = what to apply until the next tick; the
// predicted states), problem() (schedule, reference, contact points), foot_target(c) (the
// next touchdown point of every foot, for the swing trajectory), contact_state(c).
// Real-time: update() does not allocate and never throws.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "rpc/mpc/contact_event.hpp"
#include "rpc/mpc/convex_mpc.hpp"
#include "rpc/mpc/foot_placement.hpp"
#include "rpc/mpc/gait_table.hpp"
#include "rpc/mpc/inertia_predictor.hpp"
#include "rpc/mpc/mpc_config.hpp"
#include "rpc/mpc/mpc_problem.hpp"
#include "rpc/mpc/reference.hpp"

namespace rpc::mpc {

struct LocomotionMpcConfig {
  MpcConfig mpc;
  double height = 0.3;  ///< CoM height above the ground [m] (> 0)
  /// Nominal foothold of each contact relative to the CoM in the heading frame (x forward,
  /// y left) [m]; z ignored. One per contact.
  std::vector<Eigen::Vector3d> hip_H;
  FootPlacementConfig foot_placement;
  ContactEventConfig contact_events;
  bool weight_sharing = true;  ///< u_ref = m|g| shared by the stance feet (else u_ref = 0)
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

struct LocomotionInput {
  explicit LocomotionInput(int num_contacts);
  double time = 0.0;                                  ///< robot time [s]
  Vector12d x0 = Vector12d::Zero();                   ///< [rpy, CoM, omega_W, v_W]
  Eigen::Matrix<double, 3, Eigen::Dynamic> foot_pos;  ///< measured contact points, world
  Eigen::VectorXd foot_yaw;                           ///< sole yaw (surface contacts) [rad]
  std::vector<std::uint8_t> measured_contact;         ///< STATE.foot_contact
  VelocityCommand command;
  /// VI-MPC: predicted joint positions (nq - 7) x (N + 1) (column k at t + k dt), or null.
  const Eigen::MatrixXd* joint_plan = nullptr;
};

class LocomotionMpc {
 public:
  /// Validates the config (throws std::invalid_argument) and allocates.
  LocomotionMpc(const LocomotionMpcConfig& config, const GaitTable& gait);

  /// VI-MPC: inertias from `predictor` at the input's joint_plan (nullptr: fixed inertia).
  /// The predictor must outlive this object.
  void use_inertia_predictor(InertiaPredictor* predictor) { predictor_ = predictor; }
  /// Changes the gait (not real-time: may allocate). Contact states are kept.
  void set_gait(const GaitTable& gait);
  /// Contact states as if standing (all Stance) or per the gait at t.
  void reset(double t);

  const MpcSolution& update(const LocomotionInput& input);

  /// Time-varying weights of the horizon (column k - 1: x_k; column k nc + c: u_kc), kept
  /// across updates; initially config.mpc's (last step times terminal_weight_scale).
  Eigen::Matrix<double, 12, Eigen::Dynamic>& state_weights() { return problem_.state_weight; }
  Eigen::Matrix<double, 6, Eigen::Dynamic>& input_weights() { return problem_.input_weight; }

  const MpcSolution& solution() const { return mpc_.solution(); }
  const MpcProblem& problem() const { return problem_; }
  const GaitTable& gait() const { return gait_; }
  const ConvexMpc& mpc() const { return mpc_; }
  const LocomotionMpcConfig& config() const { return config_; }
  const Eigen::Vector3d& foot_target(int c) const { return target_[static_cast<std::size_t>(c)]; }
  double next_touchdown(int c) const { return t_touchdown_[static_cast<std::size_t>(c)]; }
  ContactState contact_state(int c) const { return events_[static_cast<std::size_t>(c)].state(); }
  bool in_contact(int c) const { return events_[static_cast<std::size_t>(c)].in_contact(); }
  /// Whether the last update() used predicted inertias (VI-MPC) rather than the fixed one.
  bool variable_inertia() const { return variable_inertia_; }

 private:
  void update_events(const LocomotionInput& in);
  void update_schedule(const LocomotionInput& in);
  void update_contact_points(const LocomotionInput& in);
  Eigen::Vector3d foothold(const LocomotionInput& in, int c, double t_td) const;
  Eigen::Vector3d capture_point_target(const LocomotionInput& in, int c, double t_td) const;
  double current_stance_end(int c, double t) const;

  LocomotionMpcConfig config_;
  GaitTable gait_;
  ConvexMpc mpc_;
  MpcProblem problem_;
  InertiaPredictor* predictor_ = nullptr;
  std::vector<ContactEventDetector> events_;
  std::vector<Eigen::Vector3d> target_;
  std::vector<double> t_touchdown_;
  std::vector<double> foot_ground_;  // z of each foot's last contact
  double ground_z_ = 0.0;
  double t_plan_ = 0.0;     // time of the last plan (solution())
  bool have_plan_ = false;  // since reset()
  bool have_ground_ = false;
  bool variable_inertia_ = false;
};

}  // namespace rpc::mpc
