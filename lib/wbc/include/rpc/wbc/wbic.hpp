// Wbic: whole-body impulse control (Kim et al. 2019, "Highly dynamic quadruped
// locomotion via whole-body impulse control and model predictive control").
//
// 1. Constraint stack Jc* = [Jc of the ACTIVE contacts (inactive rows zeroed); J_int]
//    (nc = nf + ni rows), treated as the highest priority (zero acceleration):
//      kinematic:  N_0 = I - Jc*^+ Jc*,                  dq_0 = 0, qdot_0 = 0
//      dynamic:    N_0 = I - Jbar_c Jc*,  Jbar_c = M^-1 Jc*^T (Jc* M^-1 Jc*^T)^+,
//                  qddot_0 = Jbar_c (-Jc*dot v)
// 2. Tasks in container order (index 0 first; disabled tasks skipped), with
//    J_pre = J_i N_{i-1}:
//      dq_i     = dq_{i-1}    + J_pre^+ (e_i - J_i dq_{i-1})            (kinematic
//      qdot_i   = qdot_{i-1}  + J_pre^+ (xdot_des_i - J_i qdot_{i-1})    pseudo-inverse)
//      qddot_i  = qddot_{i-1} + Jbar_pre (xddot_cmd_i - Jdot_i v - J_i qddot_{i-1})
//      N_i = N_{i-1} - J_pre^+ J_pre (kin.),  N_i = N_{i-1} - Jbar_pre J_pre (dyn.),
//    J^+ = J^T (J J^T)^+ and Jbar = M^-1 J^T (J M^-1 J^T)^+ (PseudoInverse:
//    rank-revealing pivoted Cholesky, thresholded). e_i is the task position error
//    (x_des - x, rotation vector). Speed (all exact): M^-1 from the tree's sparse
//    L'L factorisation (TreeInverse); the projectors are kept symmetric, N_kin
//    (orthogonal projector) and P_dyn = N_dyn M^-1, so J_pre' = N_kin J',
//    M^-1 J_pre' = P_dyn J', J_pre M^-1 J_pre' = J P_dyn J', and with L^+ = F F'
//    (PseudoInverse::compute_factor) the updates are symmetric rank-r downdates
//    N_kin -= V V', V = J_pre' F, and P_dyn -= W W', W = P_dyn J' F (no J_pre^+ or
//    Jbar matrices); these products run over the non-zero columns of J
//    only (a joint task reads them off the projectors); a task whose kinematic
//    projection is below the pseudo-inverse threshold (a stance foot in the
//    contact null space) is skipped at both levels, since its pseudo-inverses are
//    0; the last task applies its pseudo-inverses to vectors (no null-space
//    update, no matrix J_pre^+). The QP Hessian (weights only) is factorised once.
// 3. QP over x = [delta_f (6, floating base only); F_r (nf)]:
//      min  w_floating ||delta_f||^2 + w_rf ||F_r - F_r_des||^2
//      s.t. S_f (M (qddot_cmd + S_f^T delta_f) + nle - Jc^T F_r) = 0,
//           F_k = 0 for inactive contacts,  U F_r >= lower (cones, Fz <= max).
// 4. qddot = qddot_cmd + S_f^T delta_f; tau_full = M qddot + nle - Jc^T F_r;
//    tau_a and the internal force via InternalForceProjection (rolling knee: zero
//    passive torque), so  M qddot + nle = S_a^T tau_a + Jc^T F_r + J_int^T lambda.
// Command (actuated joints, model order): q_des = q + dq, qd_des = qdot_cmd,
// tau_ff = tau_a.
// Sizes fixed at construction; solve() never allocates. On failure (QP not
// optimal) returns false and keeps the previous command, forces and torques
// (delta_q, qdot_cmd and qddot_cmd then belong to the failed tick).
#pragma once

#include <vector>

#include "rpc/qp/qp_solver.hpp"
#include "rpc/wbc/actuation.hpp"
#include "rpc/wbc/contact_stack.hpp"
#include "rpc/wbc/internal_force_projection.hpp"
#include "rpc/wbc/joint_command.hpp"
#include "rpc/wbc/pseudo_inverse.hpp"
#include "rpc/wbc/tci_container.hpp"
#include "rpc/wbc/tree_inverse.hpp"

namespace rpc::wbc {

struct WbicConfig {
  double w_floating = 1.0;  ///< weight of the floating-base acceleration correction
  double w_rf = 1e-6;       ///< weight of the reaction-force deviation from F_r_des
};

class Wbic {
 public:
  /// Sizes everything from robot.model() and tci (which must be complete).
  Wbic(const RobotSystem& robot, const TCIContainer& tci, const WbicConfig& config = WbicConfig());

  /// One tick. Preconditions: robot.update(q, v) and tci.update_all(robot, q, v).
  bool solve(const RobotSystem& robot, const TCIContainer& tci, const VecRef& q, const VecRef& v);

  const JointCommand& command() const { return cmd_; }
  const Eigen::VectorXd& qddot() const { return qddot_; }          ///< nv (incl. delta_f)
  const Eigen::VectorXd& qddot_cmd() const { return qddot_cmd_; }  ///< nv, before delta_f
  const Eigen::VectorXd& delta_q() const { return dq_; }           ///< nv
  const Eigen::VectorXd& qdot_cmd() const { return qdot_cmd_; }    ///< nv
  const Eigen::VectorXd& reaction_forces() const { return F_; }
  const Eigen::VectorXd& internal_forces() const { return lambda_; }
  const Eigen::VectorXd& torques() const { return tau_a_; }
  const Eigen::VectorXd& delta_f() const { return delta_f_; }
  rpc::qp::QpStatus status() const { return status_; }
  const Actuation& actuation() const { return act_; }

  void set_weights(double w_floating, double w_rf) { config_ = {w_floating, w_rf}; }
  const WbicConfig& config() const { return config_; }

 private:
  struct TaskWorkspace {
    TaskWorkspace(int d, int nv);
    // nv x d: J_pre' = N_kin J', V = J_pre' F, M^-1 J_pre' = P_dyn J', W = (P_dyn J') F;
    // d x d: L (J N_kin J' or J P_dyn J', lower triangle), F (L^+ = F F').
    Eigen::MatrixXd JpreT, V, L, F, MinvJT, W;
    Eigen::VectorXd r, r2, s;
    PseudoInverse pinv;
  };

  void constraint_projection(const RobotSystem& robot);
  void prioritize(const TCIContainer& tci);
  void task_step(const Task& t, TaskWorkspace& w, bool update_null_space);
  void inverse_from_cholesky();
  /// Non-zero columns of J into cols_ / k_; true when J has at most one non-zero per row.
  bool scan_columns(const Eigen::MatrixXd& J);
  /// out = S J', L = J S J' (lower triangle) for a symmetric S, over J's non-zero columns;
  /// returns ||S J'||_F^2. A selection with form_out false leaves out alone.
  double project(const Eigen::MatrixXd& J, const Eigen::MatrixXd& S, bool selection,
                 Eigen::MatrixXd& out, Eigen::MatrixXd& L, bool form_out) const;
  /// x += S J' s for a selection J.
  void add_selected(const Eigen::MatrixXd& J, const Eigen::MatrixXd& S, const Eigen::VectorXd& s,
                    Eigen::VectorXd& x) const;
  bool solve_qp(const RobotSystem& robot);
  void finish(const RobotSystem& robot, const VecRef& q);

  WbicConfig config_;
  Actuation act_;
  InternalForceProjection proj_;
  ContactStack cs_;
  int nv_, nf_, ni_, nc_, na_, nfb_, n_qp_;
  Eigen::LLT<Eigen::MatrixXd> llt_;  ///< dense fallback when M is not tree-structured
  TreeInverse tree_inv_;
  static constexpr double kPinvAbsoluteTol = 1e-10;  ///< PseudoInverse absolute threshold
  int k_ = 0;  ///< number of non-zero columns of the current task's Jacobian (cols_)
  Eigen::MatrixXd Minv_, Linv_, Jc_, Lc_, MinvJcT_, Wc_, JJt_;
  Eigen::MatrixXd N_kin_, P_dyn_, Jcs_, Pcs_, NPcs_;  ///< P_dyn_ = N_dyn M^-1 (symmetric)
  std::vector<int> cols_, row_col_, stack_cols_;
  Eigen::VectorXd Jc_dot_v_, Jc_dot_v_ws_;
  Eigen::MatrixXd Fc_;  ///< (stack Gram)^+ = Fc_ Fc_' (first rank columns)
  PseudoInverse pinv_c_;
  std::vector<TaskWorkspace> ws_;
  rpc::qp::QpSolver qp_;
  rpc::qp::QpStatus status_ = rpc::qp::QpStatus::InvalidInput;
  double hessian_w_[2] = {0.0, 0.0};  ///< weights of the factorised QP Hessian
  Eigen::MatrixXd G_, CE_, CI_;
  Eigen::VectorXd g0_, ce0_, ci0_;
  Eigen::VectorXi warm_;
  Eigen::VectorXd dq_, qdot_cmd_, qddot_cmd_, qddot_, F_, delta_f_, lambda_, tau_full_, tau_a_;
  JointCommand cmd_;
};

}  // namespace rpc::wbc
