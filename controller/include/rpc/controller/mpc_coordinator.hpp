// MpcCoordinator: convex-MPC locomotion inside the controller (issue 15). Owned by the
// ControlArchitecture when the config has `mpc:`; driven by the MPCLocomotion state.
//
// Every control tick (step(t), 1 kHz):
//  1. the operator's velocity target (mpc-velocity / mpc-v*-up|down) is clamped to the
//     configured limits and the applied command ramps towards it at the configured rates;
//  2. the gait: stand first, the configured gait from the first gait boundary after
//     start_delay; on mpc-stop, once the command is below stop.speed, stand from the next
//     touchdown (the swinging feet set down, nobody lifts off), and after stop.settle_time with
//     every foot down the state returns to Balance;
//  3. the MPC (rpc::mpc::LocomotionMpc) runs when robot time reaches the next multiple of dt
//     (so gait boundaries and MPC steps coincide), from the measured state: base rpy, CoM,
//     world angular velocity, CoM velocity, feet by forward kinematics, and the contacts as
//     this coordinator sees them (estimator contact + touchdown detection below); with
//     mpc.angular_velocity average, x0's angular velocity is the whole body's average one,
//     I_g^-1 k_G, instead of the base's. mpc.inertia predicted (VI-MPC): the inertia of step k
//     is the model's at the predicted joints: q + (the joint task's target at t + k dt - its
//     target at t) (the operator's postures, the gripper), and the legs by inverse kinematics
//     (rpc::model::LimbIk, two warm-started steps per sample) of every foot at t + k dt
//     relative to the base moved by the velocity command: a swinging foot along its swing
//     trajectory (and sole orientation), a stance foot where it stands;
//  4. feet: a scheduled lift-off starts a SwingTrajectory from the measured foot to the MPC's
//     foothold target (touchdown_depth below it), retargeted at every MPC update; the swing
//     foot's link_pos task tracks it and its contact is inactive. Touchdown once the swing is
//     past contact_events.early_min_progress and STATE.foot_contact is set or the foot is
//     within touchdown_height of its ground (early contact: the swing stops there); a foot
//     that has not landed by its scheduled touchdown keeps descending (late) until it does,
//     or late_timeout after the scheduled touchdown;
//  5. reaction forces: the MPC force of the current step for every stance contact as the
//     WBC's desired force (ReactionForceManager, ramps at the switches); WBIC runs with the
//     mpc.wbic weights (w_rf large: the forces follow the MPC);
//  6. body: CoM task = integrated command (kept within position_error_max of the measured
//     CoM), height above the stance feet, commanded velocity; torso orientation = level at the
//     integrated heading (within yaw_error_max), commanded yaw rate.
// mpc.process (the MPC in its own process, rpc_mpc): the MPC tick is split. Before the tick's
// update the node asks request_due(t): when the tick at t is an MPC tick the coordinator ramps
// the command, switches the gait and fills input() from the previous tick's measured state
// (feet, contact decisions, x0: one tick older than in the controller), with reset (the first
// request after start()) and the gait (stand / configured) for rpc_mpc's LocomotionMpc; the node
// publishes MPC_REQUEST and parks the tick until the MPC_PLAN of that request id
// (incoming(), plan_received()) or the timeout (plan_missed()). The tick then applies the plan
// where it would have read LocomotionMpc: first-step wrenches, foot targets, predicted CoM and
// velocity of steps 1, 2 (body_reference: mpc), status, build / solve times. A missed plan keeps
// the previous forces and targets (counted); process.max_misses consecutive misses stop the MPC
// locomotion (request_stop(): feet down, Balance). The local LocomotionMpc then only holds the gait.
// Real-time safety: everything is allocated in the constructor; start/step/finish and the
// operator calls never allocate or throw (tests/controller: MpcTicksDoNotAllocate).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "rpc/controller/mpc_locomotion_config.hpp"
#include "rpc/controller/reaction_force_manager.hpp"
#include "rpc/model/limb_ik.hpp"
#include "rpc/mpc/gait_table.hpp"
#include "rpc/mpc/inertia_predictor.hpp"
#include "rpc/mpc/locomotion_mpc.hpp"
#include "rpc/mpc/swing_trajectory.hpp"
#include "rpc/wbc/task.hpp"

namespace rpc::controller {

class ControlArchitecture;

/// What the coordinator applies of an MPC plan (the controller's LocomotionMpc or MPC_PLAN).
struct MpcPlanView {
  explicit MpcPlanView(int num_feet = 0);
  Eigen::Matrix<double, 6, Eigen::Dynamic> wrench;       ///< first-step [f; m] of every foot, world
  Eigen::Matrix<double, 3, Eigen::Dynamic> foot_target;  ///< next touchdown of every foot, world
  Eigen::Matrix<double, 3, 2> com_pos = Eigen::Matrix<double, 3, 2>::Zero();  ///< x_1, x_2 CoM
  Eigen::Matrix<double, 3, 2> com_vel = Eigen::Matrix<double, 3, 2>::Zero();  ///< x_1, x_2 CoM velocity
  bool ok = false;   ///< the solve succeeded
  int status = 0;    ///< solver status (0 ok)
  double build_us = 0.0, solve_us = 0.0;
};

class MpcCoordinator {
 public:
  /// Throws ConfigError (feet / tasks not found) or std::invalid_argument (MPC config).
  MpcCoordinator(ControlArchitecture& arch, const MpcLocomotionConfig& cfg);

  // ---- operator (InterruptHandler) ----
  /// Velocity target [vx, vy, yaw_rate] (heading frame); `increment`: added to the target.
  /// Clamped to the limits (reason says so). False when not running or n != 3.
  bool set_velocity(const double* values, int n, bool increment, const char** reason);
  /// Target to zero, then feet down and back to Balance.
  void request_stop();

  // ---- inputs ----
  /// STATE.foot_contact in the robot file's order (any length; missing feet read false).
  void set_measured_contacts(const std::uint8_t* contacts, int n);

  // ---- MPCLocomotion state ----
  void start(double t);
  void step(double t);
  void finish(double t);
  bool stopped(double t) const;
  bool running() const { return running_; }
  bool stopping() const { return stopping_; }

  // ---- outputs (MPC_PLAN, status) ----
  /// True once after every MPC update (the node publishes MPC_PLAN).
  bool take_plan() {
    const bool p = plan_ready_;
    plan_ready_ = false;
    return p;
  }
  const rpc::mpc::LocomotionMpc& mpc() const { return *loco_; }
  double plan_time() const { return t_plan_; }
  int num_feet() const { return nc_; }
  const Eigen::Vector3d& velocity_target() const { return target_; }
  const Eigen::Vector3d& velocity_command() const { return command_; }
  /// Heading-frame CoM velocity (x, y) and world yaw rate of the last tick.
  const Eigen::Vector3d& measured_velocity() const { return measured_; }
  double last_build_us() const { return build_us_; }
  double last_solve_us() const { return solve_us_; }
  int64_t mpc_updates() const { return updates_; }
  int64_t mpc_failures() const { return failures_; }
  // ---- mpc.process: the MPC in rpc_mpc (see above) ----
  bool remote() const { return cfg_.process; }
  /// True (once per t) when the tick at t runs an MPC update remotely: input(), request_id(),
  /// request_reset(), request_gait() are then the request to publish.
  bool request_due(double t);
  const rpc::mpc::LocomotionInput& input() const { return in_; }
  int32_t request_id() const { return request_id_; }
  bool request_reset() const { return request_reset_; }
  /// 0: stand, 1: the configured gait.
  int request_gait() const { return standing_gait_ ? 0 : 1; }
  bool awaiting_plan() const { return awaiting_; }
  /// The node writes the answer here, then calls plan_received().
  MpcPlanView& incoming() { return incoming_; }
  void plan_received();
  /// The plan did not arrive in time (the tick runs with the previous forces).
  void plan_missed();
  int64_t plan_misses() const { return misses_total_; }
  int consecutive_misses() const { return misses_; }
  /// max_misses consecutive misses stopped the MPC locomotion (until the next start()).
  bool process_lost() const { return lost_; }
  const MpcPlanView& plan() const { return plan_; }
  bool foot_in_contact(int c) const { return contact_[static_cast<std::size_t>(c)] != 0; }
  const MpcLocomotionConfig& config() const { return cfg_; }
  /// VI-MPC: the predicted joints of the last MPC update (nq - 7 rows, column k at t + k dt).
  const Eigen::MatrixXd& joint_plan() const { return joint_plan_; }

 private:
  void prepare(double t);
  void apply_plan(double t);
  void measure();
  void predict_joints(double t);
  void fill_input(double t);
  void run_mpc(double t);
  void update_feet(double t);
  void update_body(double t, double dt);
  void update_body_from_mpc(double t, double dt);
  void advance_heading(double dt);
  void set_body_targets(const Eigen::Vector3d& v);
  Eigen::Quaterniond sole_target(double dt_touchdown) const;
  Eigen::Quaterniond sole_at(int c, double t, double* ds = nullptr, double* dds = nullptr) const;
  void update_sole(int c, double t);
  void ramp_command(double dt);

  ControlArchitecture& arch_;
  MpcLocomotionConfig cfg_;
  int nc_ = 0;
  double height_ = 0.0;
  rpc::mpc::GaitTable stand_, gait_;
  std::unique_ptr<rpc::mpc::LocomotionMpc> loco_;
  rpc::mpc::LocomotionInput in_;
  std::unique_ptr<rpc::mpc::InertiaPredictor> predictor_;  // VI-MPC (mpc.inertia: predicted)
  Eigen::MatrixXd joint_plan_;                             // predicted joints, column k at t + k dt
  std::vector<int> plan_row_;                              // joint-task index -> joint_plan_ row
  std::vector<std::unique_ptr<rpc::model::LimbIk>> leg_ik_;  // per foot (VI-MPC)
  std::vector<int> contact_index_;   // MPC foot -> controller contact
  std::vector<int> frame_index_;     // MPC foot -> tracked frame
  std::vector<rpc::wbc::Task*> swing_task_;
  std::vector<rpc::wbc::Task*> swing_ori_task_;  // null for point feet
  std::vector<std::uint8_t> surface_;
  std::vector<Eigen::Quaterniond> ori0_, ori1_;  // sole at lift-off, at touchdown
  std::vector<std::unique_ptr<ReactionForceManager>> rf_;
  std::vector<rpc::mpc::SwingTrajectory> swing_;
  std::vector<std::uint8_t> contact_, measured_contact_, scheduled_;
  std::vector<double> ground_z_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> foot_pos_;
  Eigen::VectorXd foot_yaw_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> force_;  // MPC wrench of every foot, first step of the last good plan
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero(), command_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d measured_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_des_ = Eigen::Vector3d::Zero(), v_des_ = Eigen::Vector3d::Zero();
  double yaw_des_ = 0.0, yaw_ = 0.0, ground_ = 0.0;
  bool running_ = false, stopping_ = false, standing_gait_ = true;
  int64_t next_mpc_us_ = 0, gait_start_us_ = 0, dt_us_ = 30000;
  double t_prev_ = 0.0, t_plan_ = 0.0, t_all_down_ = 0.0;
  bool plan_ready_ = false;
  double build_us_ = 0.0, solve_us_ = 0.0;
  int64_t updates_ = 0, failures_ = 0;
  double dt_ = 0.0;          // this tick's dt (prepare())
  int64_t prepared_us_ = -1;  // prepare() ran for this tick
  MpcPlanView plan_, incoming_;
  rpc::mpc::Vector12d plan_x0_ = rpc::mpc::Vector12d::Zero();     // the input state of plan_
  rpc::mpc::Vector12d request_x0_ = rpc::mpc::Vector12d::Zero();  // that of the pending request
  bool plan_valid_ = false;  // plan_ holds a plan since start()
  // mpc.process
  int64_t requested_us_ = -1;
  int32_t request_id_ = 0;
  bool request_reset_ = false, reset_pending_ = false, awaiting_ = false, received_ = false, lost_ = false;
  int misses_ = 0;
  int64_t misses_total_ = 0;
};

}  // namespace rpc::controller
