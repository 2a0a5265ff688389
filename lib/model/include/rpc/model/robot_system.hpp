// RobotSystem: the paper's RobotSystem — a Model plus its Data and the per-tick
// update a whole-body controller needs.
//
// update(q, v) runs, allocation-free: forward kinematics with velocities, M(q),
// nle(q, v) = C v + g, g(q), CoM position/velocity/Jacobian, A_g, h_g, I_g, and
// for every tracked frame its pose, world-aligned Jacobian J_F (6 x nv,
// [v; w] of the frame origin) and Jdot*v (world-aligned classical bias).
// Getters return references into the owned Data, valid until the next update().
// Conventions (q/v layout, frames) are those of model.hpp.
#pragma once

#include <string>
#include <vector>

#include "rpc/model/data.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/model.hpp"

namespace rpc::model {

class RobotSystem {
 public:
  /// Tracks the named frames (throws naming a missing one); an empty list
  /// tracks every frame of the model.
  RobotSystem(Model model, const std::vector<std::string>& tracked_frames = {});

  /// Per-tick update. q: nq, v: nv (asserted). Real-time safe.
  void update(const Eigen::Ref<const Eigen::VectorXd>& q,
              const Eigen::Ref<const Eigen::VectorXd>& v);

  const Model& model() const { return model_; }
  const Data& data() const { return data_; }
  int nq() const { return model_.nq(); }
  int nv() const { return model_.nv(); }

  const Eigen::MatrixXd& mass_matrix() const { return data_.M; }
  const Eigen::VectorXd& nonlinear_effects() const { return data_.nle; }
  const Eigen::VectorXd& gravity() const { return data_.g; }
  const Eigen::Vector3d& com() const { return data_.com_W; }
  const Eigen::Vector3d& com_velocity() const { return data_.vcom_W; }
  const Matrix3Xd& com_jacobian() const { return data_.J_com; }
  const Matrix6Xd& centroidal_matrix() const { return data_.A_g; }
  const Vector6d& centroidal_momentum() const { return data_.h_g; }
  const Matrix6d& centroidal_inertia() const { return data_.I_g; }

  /// Index into the tracked-frame list (throws if the frame is not tracked).
  int tracked_index(const std::string& frame_name) const;
  int num_tracked() const { return static_cast<int>(frames_.size()); }
  const SE3& frame_pose(int tracked) const { return data_.X_WF[frames_[tracked]]; }
  const Eigen::MatrixXd& frame_jacobian(int tracked) const { return J_W_[tracked]; }
  const Vector6d& frame_jdot_v(int tracked) const { return Jdot_v_W_[tracked]; }

 private:
  Model model_;
  Data data_;
  std::vector<int> frames_;           ///< model frame index per tracked frame
  std::vector<Eigen::MatrixXd> J_W_;  ///< world-aligned frame Jacobians
  std::vector<Vector6d> Jdot_v_W_;    ///< world-aligned Jdot*v
};

}  // namespace rpc::model
