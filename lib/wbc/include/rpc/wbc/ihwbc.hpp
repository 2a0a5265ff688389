// Ihwbc: implicit-hierarchy whole-body controller (Ahn et al. 2021, "Versatile
// locomotion planning and control for humanoid robots").
//
// One QP over x = [qddot (nv); F_r (nf)] (F_r: the stacked contact forces of the
// TCIContainer, see ContactStack / Contact for their frames):
//   min  sum_tasks (J_i qddot + Jdot_i v - xddot_cmd_i)' W_i (J_i qddot + Jdot_i v - xddot_cmd_i)
//      + w_contact sum_active_contacts ||Jc_k qddot + Jcdot_k v||^2   (soft contact)
//      + lambda_qddot ||qddot||^2 + lambda_rf ||F_r - F_r_des||^2
//   s.t. S_f (M qddot + nle - Jc^T F_r) = 0          (6 unactuated floating-base rows)
//        J_int qddot + Jdot_int v = 0                 (internal constraints)
//        F_k = 0                                      (inactive contacts)
//        U F_r >= lower                               (wrench / friction cones, Fz <= max)
//        |T (M qddot + nle - Jc^T F_r)| <= tau_max    (optional torque limits)
// (W_i = diag(task weight); the QP is scaled by 1/2 for the solver.)
// Torques: tau_full = M qddot + nle - Jc^T F_r; the internal force lambda that
// zeroes the passive-joint torques and the actuated torques tau_a follow from
// InternalForceProjection (rolling knee: the distal motor takes both rows).
// So the solution satisfies  M qddot + nle = S_a^T tau_a + Jc^T F_r + J_int^T lambda.
// Joint commands: q_des, qd_des from the leaky JointIntegrator applied to the
// actuated rows of qddot; tau_ff = tau_a. Fixed-base models have no floating rows.
//
// Solution (same optimum, two ways):
//  * without torque limits (default): the QP is condensed onto the forces. Only
//    the cones involve F and nothing else involves qddot, so for any F the best
//    qddot solves the equality-constrained least squares in closed form. With
//    H = Gqq (tasks + contact cost + lambda_qddot I, block-sparse assembly, see
//    WeightedGram), the equalities E_q qddot + E_F F = e (E_q = [S_f M; J_int],
//    E_F = [-S_f Jc^T; 0], e = -[S_f nle; Jdot_int v]), u = H^-1 g_q,
//    S = E_q H^-1 E_q^T and w0 = e + E_q u:
//        min_F 1/2 F' (E_F' S^-1 E_F + lambda_rf I) F + (g_F - E_F' S^-1 w0)' F
//        s.t.  F_k = 0 (inactive),  U F >= lower                  (n = nf)
//    then mu = -S^-1 (w0 - E_F F), qddot = -u - H^-1 E_q^T mu (exact, not an
//    approximation: the reduced cost is the full one minimised over qddot);
//  * with torque limits (rows in qddot and F) the full QP over [qddot; F].
// Sizes are fixed at construction from the model and the container (inactive
// contacts are kept with F = 0, never resized): condensed n = nf, m_eq = nf,
// m_in = cone rows; full n = nv + nf, m_eq = 6 + ni + nf, m_in = cone rows + 2 na.
// Real-time safety: solve() never allocates. On a QP failure solve() returns
// false and leaves the previous qddot / F_r / command untouched (status() says why).
#pragma once

#include "rpc/qp/qp_solver.hpp"
#include "rpc/wbc/actuation.hpp"
#include "rpc/wbc/contact_stack.hpp"
#include "rpc/wbc/internal_force_projection.hpp"
#include "rpc/wbc/joint_command.hpp"
#include "rpc/wbc/joint_integrator.hpp"
#include "rpc/wbc/tci_container.hpp"
#include "rpc/wbc/weighted_gram.hpp"

namespace rpc::wbc {

struct IhwbcConfig {
  double lambda_qddot = 1e-6;  ///< qddot regularization weight
  double lambda_rf = 1e-6;     ///< reaction-force regularization weight (towards F_r_des)
  double w_contact = 1e3;      ///< weight of the soft contact-acceleration cost
  bool torque_limits = false;  ///< add |tau_a| <= URDF effort limits rows
  JointIntegratorConfig integrator;
};

class Ihwbc {
 public:
  /// Sizes everything from robot.model() and tci (which must be complete).
  /// Throws std::invalid_argument when passive joints and internal constraints do
  /// not match (see InternalForceProjection).
  Ihwbc(const RobotSystem& robot, const TCIContainer& tci,
        const IhwbcConfig& config = IhwbcConfig());

  /// One tick. Preconditions: robot.update(q, v) and tci.update_all(robot, q, v)
  /// on this q (nq), v (nv). Returns true on an optimal QP.
  bool solve(const RobotSystem& robot, const TCIContainer& tci, const VecRef& q, const VecRef& v);

  const JointCommand& command() const { return cmd_; }
  const Eigen::VectorXd& qddot() const { return qddot_; }             ///< nv
  const Eigen::VectorXd& reaction_forces() const { return F_; }       ///< nf
  const Eigen::VectorXd& internal_forces() const { return lambda_; }  ///< ni
  const Eigen::VectorXd& torques() const { return tau_a_; }           ///< na
  rpc::qp::QpStatus status() const { return qp_result().status; }
  /// The last solve of the QP in use (condensed, or full with torque limits).
  const rpc::qp::QpResult& qp_result() const {
    return config_.torque_limits || nf_ == 0 ? qp_.result() : qp_red_.result();
  }
  const Actuation& actuation() const { return act_; }
  JointIntegrator& integrator() { return integ_; }

  void set_lambda_qddot(double w) { config_.lambda_qddot = w; }
  void set_lambda_rf(double w) { config_.lambda_rf = w; }
  void set_contact_weight(double w) { config_.w_contact = w; }
  const IhwbcConfig& config() const { return config_; }

 private:
  void build_cost(const TCIContainer& tci);
  void build_equalities(const RobotSystem& robot);
  void build_inequalities(const RobotSystem& robot);
  bool solve_full(const RobotSystem& robot);
  bool solve_condensed(const RobotSystem& robot);
  void finish(const RobotSystem& robot, const VecRef& q, const VecRef& v);

  IhwbcConfig config_;
  Actuation act_;
  InternalForceProjection proj_;
  ContactStack cs_;
  int nv_, nf_, ni_, na_, nfb_, n_, m_eq_, m_in_;
  rpc::qp::QpSolver qp_;      // full QP (torque limits)
  rpc::qp::QpSolver qp_red_;  // condensed QP over F
  WeightedGram gram_;
  int ne_;  // nfb + ni equalities in qddot
  Eigen::LLT<Eigen::MatrixXd> llt_H_, llt_S_;
  Eigen::MatrixXd Eq_, EF_, Y_, S_, SinvEF_, Gred_, CEred_, CIred_;
  Eigen::VectorXd e_, u_, w0_, mu_, gred_, ce0red_, ci0red_, ones_nf_;
  Eigen::VectorXi warm_red_;
  Eigen::MatrixXd G_, CE_, CI_, T_, TA_;
  Eigen::VectorXd g0_, ce0_, ci0_, res_, tau_lim_, Tb_;
  Eigen::VectorXi warm_;
  Eigen::VectorXd qddot_, F_, lambda_, tau_full_, tau_a_, qa_, va_, qdda_;
  JointIntegrator integ_;
  JointCommand cmd_;
};

}  // namespace rpc::wbc
