// Per-loop workspace of the rpc::model algorithms.
//
// A Data is sized once for one Model in its constructor (the only place that
// allocates). Every algorithm writes its results into the Data it is given and
// never allocates. Fields are only valid after the algorithm that documents
// them has run on the current q (and v); nothing tracks staleness.
// One Data per thread; a Data must only be used with the Model it was built for.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rpc/model/model.hpp"
#include "rpc/model/spatial.hpp"

namespace rpc::model {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3Xd = Eigen::Matrix<double, 3, Eigen::Dynamic>;

struct Data {
  explicit Data(const Model& model);

  // --- kinematics (forward_kinematics) ------------------------------------
  std::vector<SE3> X_WB;          ///< pose of every body in the world
  std::vector<SE3> X_WF;          ///< pose of every frame in the world
  std::vector<Motion> V_WB;       ///< body twist, world frame, at the WORLD origin (needs v)
  std::vector<Motion> A_WB_bias;  ///< body spatial acceleration for a = 0, no gravity (needs v)
  Matrix6Xd S_W;  ///< joint motion subspaces in world frame at world origin (6 x nv)

  // --- dynamics ------------------------------------------------------------
  std::vector<Inertia> Y_W;     ///< body inertias in world frame, about the world origin
  std::vector<Inertia> Ycrb_W;  ///< composite (subtree) inertias, world frame/origin
  Matrix6Xd F_W;                ///< Ycrb_body(j) * S_j: subtree momentum per unit v_j (6 x nv)
  std::vector<Motion> A_W;      ///< RNEA body accelerations (incl. -gravity), world origin
  std::vector<Force> f_W;       ///< RNEA body forces (world frame, world origin)
  Eigen::MatrixXd M;            ///< joint-space mass matrix (nv x nv, full symmetric)
  Eigen::VectorXd tau;          ///< rnea() output (nv)
  Eigen::VectorXd nle;          ///< nonlinear effects C(q,v) v + g(q) (nv)
  Eigen::VectorXd g;            ///< generalized gravity g(q) (nv)

  // --- centre of mass and centroidal quantities -----------------------------
  double mass = 0.0;                                 ///< total mass [kg]
  Eigen::Vector3d com_W = Eigen::Vector3d::Zero();   ///< CoM position, world [m]
  Eigen::Vector3d vcom_W = Eigen::Vector3d::Zero();  ///< CoM velocity, world [m/s]
  Matrix3Xd J_com;                                   ///< CoM Jacobian, world frame (3 x nv)
  Matrix6Xd A_g;                    ///< centroidal momentum matrix [linear; angular about CoM],
                                    ///< world-aligned axes (6 x nv)
  Vector6d h_g = Vector6d::Zero();  ///< centroidal momentum A_g v
  Matrix6d I_g = Matrix6d::Zero();  ///< composite inertia at the CoM, world-aligned:
                                    ///< blockdiag(m I3, I_c) in [lin; ang] order
};

}  // namespace rpc::model
