// VI-MPC inertias (Bang et al., "Variable Inertia Model Predictive Control for Fast Bipedal
// Maneuvers", 2024): the composite rigid-body inertia about the CoM changes along the horizon
// because the limbs move. Here it is computed from the robot model at predicted
// configurations (no learned model): for step k the base orientation is the MPC's rpy(k)
// (x0 for k = 0, x_ref otherwise) and the joints are the caller's predicted positions q_k
// (swing-leg and arm trajectories), and
//   I_W,k = sum_b ( R_b I_b R_b' + m_b [c_b - c]x' [c_b - c]x ) = angular block of I_g(q_k)
// (centroidal.hpp): every body's inertia moved to the total CoM c, world axes. The base
// position does not change it and is left at the origin.
// compute() runs forward kinematics and the world inertias (rpc::model::center_of_mass) and
// sums them; it equals rpc::model::centroidal_momentum's data.I_g (tested) at less cost.
// Real-time: compute() and fill() do not allocate. The Model must outlive the predictor.
#pragma once

#include <Eigen/Core>

#include "rpc/model/data.hpp"
#include "rpc/model/model.hpp"
#include "rpc/mpc/mpc_problem.hpp"

namespace rpc::mpc {

class InertiaPredictor {
 public:
  /// Throws std::invalid_argument unless the model has a floating base.
  explicit InertiaPredictor(const rpc::model::Model& model);

  int num_joints() const { return model_.nq() - 7; }

  /// Inertia about the CoM, world axes, at base orientation rpy and joint positions
  /// q_joints (nq - 7). Also sets com_B() (CoM relative to the base, world axes).
  const Eigen::Matrix3d& compute(const Eigen::Vector3d& rpy,
                                 const Eigen::Ref<const Eigen::VectorXd>& q_joints);

  /// problem.inertia[k] = compute(rpy(k), q_joints.col(k)) for k = 0..N, with rpy(N) from
  /// x_ref's last column. q_joints: (nq - 7) x (N + 1); false (nothing written) otherwise.
  bool fill(const Eigen::Ref<const Eigen::MatrixXd>& q_joints, MpcProblem& problem);

  const Eigen::Matrix3d& inertia() const { return I_W_; }
  const Eigen::Vector3d& com_B() const { return com_; }

 private:
  const rpc::model::Model& model_;
  rpc::model::Data data_;
  Eigen::VectorXd q_;
  Eigen::Matrix3d I_W_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero();
};

}  // namespace rpc::mpc
