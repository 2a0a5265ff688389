// Joint-space dynamics:  M(q) a + C(q, v) v + g(q) = tau.
//
// All quantities use the generalized coordinates of model.hpp (floating base:
// v = [v_W, w_B, joint rates], a = dv/dt). For the floating base the first six
// entries of tau are the generalized force on the base: the world-frame force
// (3) and the moment about the base origin in base axes (3); they match MuJoCo's
// free-joint qfrc entries. Algorithms are evaluated in the world frame (spatial
// quantities at the world origin), Featherstone's RNEA and CRBA.
// Real-time safety: no allocation; sizes asserted.
#pragma once

#include <Eigen/Core>

#include "rpc/model/data.hpp"
#include "rpc/model/model.hpp"

namespace rpc::model {

/// Recursive Newton-Euler: tau = M(q) a + C(q,v) v + g(q), returned in data.tau.
/// Also writes data.X_WB/X_WF/S_W, V_WB, A_WB_bias, Y_W, A_W, f_W.
const Eigen::VectorXd& rnea(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v,
                            const Eigen::Ref<const Eigen::VectorXd>& a);

/// Nonlinear effects C(q,v) v + g(q) (= MuJoCo's qfrc_bias) in data.nle.
const Eigen::VectorXd& nonlinear_effects(const Model& model, Data& data,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& v);

/// Generalized gravity g(q) in data.g. Also writes body poses X_WB and S_W (not
/// the frame poses X_WF: call forward_kinematics for those), Y_W, Ycrb_W.
const Eigen::VectorXd& generalized_gravity(const Model& model, Data& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q);

/// Composite-rigid-body algorithm: the full symmetric mass matrix in data.M.
/// Also writes body poses X_WB and S_W (not the frame poses X_WF, which M does
/// not need: call forward_kinematics for those), Y_W, Ycrb_W and F_W.
const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q);

/// Everything a whole-body controller needs per tick, sharing one kinematics
/// pass: poses, S_W, twists, bias accelerations, M, nle, g, CoM position,
/// velocity and Jacobian, A_g, h_g, I_g (see data.hpp for each field).
void compute_all_terms(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v);

namespace detail {
/// Y_W (and Ycrb_W = Y_W, the start of composite_inertias) from data.X_WB.
/// Precondition: kinematics.
void world_inertias(const Model& model, Data& data);
/// Ycrb_W: subtree sums. Precondition: world_inertias (just before; it seeds Ycrb_W).
void composite_inertias(const Model& model, Data& data);
/// data.F_W and data.M from Ycrb_W and S_W.
void mass_matrix_from_composite(const Model& model, Data& data);
/// data.g from Ycrb_W and S_W.
void gravity_from_composite(const Model& model, Data& data);
/// tau = S^T f with forces from accelerations A_W (qdd already included) and V_WB.
void rnea_backward(const Model& model, Data& data, Eigen::VectorXd& tau);
}  // namespace detail

}  // namespace rpc::model
