// ControlArchitecture: the paper's central class. Built from a
// ControllerConfig, it owns the RobotSystem, the TCIContainer (tasks, contacts,
// internal constraints), the whole-body controller, the managers and two
// INDEPENDENT state machines (locomotion and manipulation), and turns one
// estimated state into one joint command per tick:
//
//   update(t, q, v):  robot.update(q, v) -> walking.pre_step(t) (a due plan starts the
//                     walking states) -> locomotion.step(t), manipulation.step(t)
//                     (states drive the managers, managers set task/contact
//                     targets) -> gain ramps -> tci.update_all -> wbc.solve ->
//                     joint command for every model joint.
//
// Inputs use rpc::model's generalized coordinates (model.hpp): q = [p_W, quat
// (w,x,y,z), joints], v = [v_W, w_B (body frame), joint rates].
// Output, per model joint (model joint order = SENSORS/JOINT_COMMAND order):
// q_des, qd_des, tau_ff from the WBC and the configured joint kp/kd for the
// bridge's joint impedance; passive joints get all zeros.
// Real-time safety: update() does not allocate and does not throw. On a WBC
// failure the previous command is kept and the failure counted.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rpc/controller/controller_config.hpp"
#include "rpc/controller/floating_base_manager.hpp"
#include "rpc/controller/hand_trajectory_manager.hpp"
#include "rpc/controller/joint_posture_manager.hpp"
#include "rpc/controller/max_normal_force_manager.hpp"
#include "rpc/controller/mpc_coordinator.hpp"
#include "rpc/controller/state_machine.hpp"
#include "rpc/controller/task_gain_handler.hpp"
#include "rpc/controller/task_weight_manager.hpp"
#include "rpc/controller/walking_coordinator.hpp"
#include "rpc/controller/wbc_solver.hpp"
#include "rpc/model/robot_system.hpp"
#include "rpc/wbc/tci_container.hpp"

namespace rpc::controller {

class ControlArchitecture {
 public:
  explicit ControlArchitecture(const ControllerConfig& cfg);
  ~ControlArchitecture();

  /// One control tick at robot time t [s]. Returns false on a WBC failure.
  bool update(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v);

  // ---- output (model joint order) ----
  int num_joints() const { return static_cast<int>(q_des_.size()); }
  const Eigen::VectorXd& q_des() const { return q_des_; }
  const Eigen::VectorXd& qd_des() const { return qd_des_; }
  const Eigen::VectorXd& kp() const { return kp_; }
  const Eigen::VectorXd& kd() const { return kd_; }
  const Eigen::VectorXd& tau_ff() const { return tau_ff_; }
  bool has_command() const { return has_command_; }

  // ---- for states, handlers and status ----
  const ControllerConfig& config() const { return cfg_; }
  rpc::model::RobotSystem& robot() { return *robot_; }
  const rpc::model::RobotSystem& robot() const { return *robot_; }
  rpc::wbc::TCIContainer& tci() { return tci_; }
  StateMachine& locomotion() { return locomotion_; }
  StateMachine& manipulation() { return manipulation_; }
  const StateMachine& locomotion() const { return locomotion_; }
  const StateMachine& manipulation() const { return manipulation_; }
  TaskGainHandler& gains() { return *gains_; }
  const WbcSolver& wbc() const { return *wbc_; }
  WbcSolver& wbc_solver() { return *wbc_; }

  FloatingBaseManager* floating_base() { return floating_base_.get(); }
  JointPostureManager* posture() { return posture_.get(); }
  rpc::wbc::Task* joint_task() { return joint_task_; }
  std::vector<std::unique_ptr<MaxNormalForceManager>>& force_managers() { return force_; }
  std::vector<std::unique_ptr<HandTrajectoryManager>>& hands() { return hands_; }
  /// Walking (DCM plans, swing feet); null when the config has no `walking:`.
  WalkingCoordinator* walking() { return walking_.get(); }
  const WalkingCoordinator* walking() const { return walking_.get(); }
  /// Convex-MPC locomotion (MPCLocomotion state); null when the config has no `mpc:`.
  MpcCoordinator* mpc() { return mpc_.get(); }
  const MpcCoordinator* mpc() const { return mpc_.get(); }
  int hand_index(const std::string& frame_or_name) const;
  const std::string& hand_frame(int i) const { return hand_frames_[static_cast<std::size_t>(i)]; }

  /// Current state (valid after the first update).
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }
  /// Target posture in the joint task's order.
  const Eigen::VectorXd& nominal_posture() const { return nominal_task_; }
  /// Current joint-task positions (actuated joints).
  Eigen::VectorXd current_posture() const;
  /// Centre of the configured contact frames (world).
  Eigen::Vector3d support_center() const;
  /// Pose of the torso frame (identity for robots without one).
  Eigen::Quaterniond torso_orientation() const;
  Eigen::Vector3d torso_position() const;
  /// World-frame twist of the torso frame (zero for robots without one).
  void torso_twist(Eigen::Vector3d& v_WT, Eigen::Vector3d& w_WT) const;
  /// Heading-only torso orientation (yaw of the torso, level).
  Eigen::Quaterniond level_heading() const;

  int64_t wbc_failures() const { return wbc_failures_; }
  double last_solve_us() const { return last_solve_us_; }
  /// Gripper command: joint-task target of the gripper joint (false: none).
  bool set_gripper(bool closed, double t);
  /// Operator `posture-<name>`: the posture named by command[name_at..] (manipulation.postures)
  /// from the current joint-task targets (min-jerk over its duration), manipulation Posture
  /// (the hands' tasks off). False with a reason for an unknown name. Does not allocate.
  bool request_posture(const std::string& command, std::size_t name_at, double t, const char** reason);
  /// Model joint index of every actuated joint, in the joint task's order.
  const std::vector<int>& actuated_joints() const { return act_to_joint_; }

 private:
  void build_tasks();
  void build_contacts();
  void build_states();
  void write_command();

  ControllerConfig cfg_;
  std::unique_ptr<rpc::model::RobotSystem> robot_;
  rpc::wbc::TCIContainer tci_;
  std::unique_ptr<WbcSolver> wbc_;
  std::unique_ptr<TaskGainHandler> gains_;
  std::unique_ptr<FloatingBaseManager> floating_base_;
  std::unique_ptr<JointPostureManager> posture_;
  std::vector<std::unique_ptr<MaxNormalForceManager>> force_;
  std::vector<std::unique_ptr<HandTrajectoryManager>> hands_;
  std::vector<std::string> hand_frames_;
  std::unique_ptr<WalkingCoordinator> walking_;
  std::unique_ptr<MpcCoordinator> mpc_;
  StateMachine locomotion_{"locomotion"};
  StateMachine manipulation_{"manipulation"};
  rpc::wbc::Task* joint_task_ = nullptr;
  int torso_frame_ = -1;
  std::vector<int> contact_frames_;
  int gripper_index_ = -1;  ///< index in the joint task
  struct Posture {
    std::string name;
    double duration;
    std::vector<int> index;  ///< in the joint task
    std::vector<double> value;
  };
  std::vector<Posture> postures_;
  Eigen::VectorXd q_, v_, nominal_task_;
  Eigen::VectorXd q_des_, qd_des_, kp_, kd_, tau_ff_, kp_cfg_, kd_cfg_;
  std::vector<int> act_to_joint_;  ///< actuated index -> model joint index
  bool has_command_ = false;
  int64_t wbc_failures_ = 0;
  double last_solve_us_ = 0.0;
};

}  // namespace rpc::controller
