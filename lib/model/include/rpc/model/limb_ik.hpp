// LimbIk: the joint positions of one limb that put one of its frames at a target pose relative
// to the floating base (the limb's configuration predicted from a Cartesian plan, e.g. a swing
// foot's trajectory, for the VI-MPC's inertias).
//
// The limb is every 1-DoF joint between the base body and the frame's body. Damped least
// squares (Levenberg-Marquardt steps) on the 6-D error, in the base frame,
//   e = [p* - p;  log(R* R')],   dq = (J' J + lambda^2 I)^-1 J' e,
// with J the frame's 6 x n Jacobian over the limb's independent joints: a coupled slave
// (JointCoupling, e.g. the rolling knee's proximal joint) is not a variable; its column, times
// the ratio, is added to its master's, and after every step the slave is set to
// ratio * master + offset. Positions are clamped to the joints' limits. Iterations start from
// the given joints (warm start: the previous prediction), so along a smooth plan one or two
// steps per sample are enough (tests/model: LimbIk.*).
// position_only (a point foot, fewer than 6 joints): e and J are the 3 position rows.
// Only the limb's bodies are posed (detail::body_pose along the chain, not the whole tree), so a
// step costs a few hundred nanoseconds on a 7-joint leg.
// Real-time: solve() does not allocate or throw; the constructor throws std::invalid_argument
// (fixed base, unknown frame, a frame on the base, a coupling that leaves the limb).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string>
#include <vector>

#include "rpc/model/spatial.hpp"
#include "rpc/model/joint_coupling.hpp"
#include "rpc/model/model.hpp"

namespace rpc::model {

class LimbIk {
 public:
  /// `couplings`: the robot's (URDF <mimic> and robot file), in effect inside the limb.
  LimbIk(const Model& model, const std::string& frame, const std::vector<JointCoupling>& couplings,
         bool position_only = false, double damping = 1e-3);

  /// Moves the limb's entries of `joints` (nq - 7, model joint order after the free joint)
  /// towards the frame pose X_BF* (R_target, p_target in the base body's frame); at most
  /// `iterations` steps, fewer once the error is below `tolerance`. Returns the final error
  /// norm |e| (m and rad mixed, as the step uses it). position_only: R_target is ignored.
  double solve(Eigen::Ref<Eigen::VectorXd> joints, const Eigen::Matrix3d& R_target, const Eigen::Vector3d& p_target,
               int iterations, double tolerance = 1e-6);

  /// Model joint indices of the limb's independent joints (the IK variables).
  const std::vector<int>& joints() const { return joints_; }
  int frame() const { return frame_; }

 private:
  double error(Eigen::Ref<Eigen::VectorXd> e, const Eigen::Matrix3d& R_target, const Eigen::Vector3d& p_target);

  void pose_chain();

  const Model& model_;
  int frame_ = -1;
  double lambda2_ = 1e-6;
  int rows_ = 6;
  std::vector<int> joints_;                    // independent limb joints (model joint index)
  std::vector<int> chain_;                     // the limb's bodies, base side first
  std::vector<int> column_of_chain_;           // chain position -> column in J (slaves: the master's)
  std::vector<double> ratio_of_chain_;         // 1, or the slave's ratio
  std::vector<SE3> X_;                         // chain body poses (base frame)
  Eigen::Matrix<double, 6, Eigen::Dynamic> S_; // chain joints' motion subspaces (base frame, at its origin)
  SE3 X_F_;                                    // the frame's pose
  struct Slave {
    int joint, master;                         // model joint indices
    int column;                                // the master's column in J
    double ratio, offset;
  };
  std::vector<Slave> slaves_;
  Eigen::VectorXd q_;                          // full configuration, base at the origin
  Eigen::MatrixXd J_, H_;
  Eigen::VectorXd e_, g_, dq_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
};

}  // namespace rpc::model
