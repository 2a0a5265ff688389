// Forward kinematics, frame Jacobians and frame acceleration bias (Jdot*v).
//
// Sizes: q has model.nq() entries, v model.nv() (see model.hpp for the layout:
// floating base q = [p_W, quat w,x,y,z, joints], v = [v_W, w_B, joint rates]).
// The base quaternion is normalized internally (it need not be exactly unit).
// Real-time safety: none of these functions allocates; sizes are asserted
// (assert only, no throw) since they are checked once at configuration time.
#pragma once

#include <Eigen/Core>

#include "rpc/model/data.hpp"
#include "rpc/model/model.hpp"

namespace rpc::model {

/// Frame in which a frame's velocity / Jacobian / acceleration is expressed.
enum class ReferenceFrame {
  kLocalWorldAligned,  ///< at the frame origin, world axes
  kLocal               ///< at the frame origin, the frame's own axes
};

/// Body and frame poses. Writes data.X_WB, data.X_WF and data.S_W (joint motion
/// subspaces in world coordinates, the columns of every Jacobian).
void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// As above, plus body twists data.V_WB and the velocity-product accelerations
/// data.A_WB_bias (spatial accelerations for a = 0 and zero gravity; both in the
/// world frame at the world origin). Required before frame_velocity() and
/// frame_jdot_v().
void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v);

/// 6 x nv Jacobian J of `frame`: [v_F; w_F] = J v, where v_F is the velocity of
/// the frame origin and w_F the angular velocity, expressed in `rf` axes.
/// Precondition: forward_kinematics(q) (or compute_all_terms) on the same q.
/// J must be 6 x nv; columns of dofs that do not move the frame are set to zero.
void frame_jacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                    Eigen::Ref<Eigen::MatrixXd> J);

/// Classical acceleration bias of a frame: the [linear; angular] acceleration of
/// the frame origin for a = 0 (zero gravity), i.e. Jdot*v such that
///   [pddot_F; wdot_F] = J a + Jdot*v   (expressed in `rf` axes).
/// For kLocal the result is R_WF^T times the world-aligned one (this is the bias of
/// the locally expressed classical acceleration, not d/dt of the local Jacobian).
/// Precondition: forward_kinematics(q, v) on the same q, v.
Vector6d frame_jdot_v(const Model& model, const Data& data, int frame, ReferenceFrame rf);

/// [v_F; w_F] of the frame origin in `rf` axes. Precondition: forward_kinematics(q, v).
Vector6d frame_velocity(const Model& model, const Data& data, int frame, ReferenceFrame rf);

/// q_out = q (+) v*dt: joints q += v dt; base p_W += v_W dt and
/// R_WB <- R_WB exp(w_B dt) (exact for constant v). q_out may alias q.
void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
               Eigen::Ref<Eigen::VectorXd> q_out);

/// Neutral configuration: base at the origin with identity orientation, joints 0
/// (clamped into their limits). Allocates (configuration-time helper).
Eigen::VectorXd neutral_configuration(const Model& model);

namespace detail {
/// s = sin(x), c = cos(x) within ~1 ulp of the C library (Cody-Waite reduction
/// and Taylor polynomials; |x| >= 1e5 and NaN go to std::sin/cos).
void sin_cos(double x, double& s, double& c);
/// Body poses and S_W (and frame poses X_WF when frames_too); with `v`
/// non-null also twists and bias accelerations.
void kinematics_pass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>* v, bool frames_too = true);
/// One body's pose X_WB from its parent's X_WP (nullptr for the root) and q, and its joint's
/// world-frame motion subspace column(s) S (6 doubles per dof: [v at the world origin; w]).
void body_pose(const Body& body, const SE3* X_WP, const Eigen::Ref<const Eigen::VectorXd>& q, SE3& X_WB, double* S);
}  // namespace detail

}  // namespace rpc::model
