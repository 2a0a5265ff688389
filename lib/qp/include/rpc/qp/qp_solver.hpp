// Dense strictly convex QP solver: Goldfarb-Idnani dual active-set method.
//
//   minimise    1/2 x' G x + g0' x
//   subject to  CE x + ce0  = 0        (m_eq rows)
//               CI x + ci0 >= 0        (m_in rows)
//
// with G (n x n) symmetric positive definite. Constraint matrices are row-per-constraint
// (CE is m_eq x n, CI is m_in x n). Lagrangian convention:
//   L(x, mu, lambda) = 1/2 x'Gx + g0'x - mu'(CE x + ce0) - lambda'(CI x + ci0),
// so at the optimum   G x + g0 = CE' mu + CI' lambda,   lambda >= 0,
// lambda_j (CI x + ci0)_j = 0.   (QpResult::lambda_eq = mu, QpResult::lambda_in = lambda.)
//
// Method (D. Goldfarb, A. Idnani, "A numerically stable dual method for solving strictly
// convex quadratic programs", Math. Programming 27, 1983): start from the unconstrained
// minimum x = -G^{-1} g0, keep a pair (x, A) with x optimal for the subproblem whose
// constraints are the active set A and multipliers >= 0, and repeatedly add the most
// violated constraint p, taking partial (dual) steps that drop active constraints whose
// multiplier would become negative and a full step that makes p active. The factorisation
// is G = L L', J = L^{-T} Q, and L^{-1} N = Q [R; 0] (N = active normals as columns); with
// J = [J1 J2] (J1: q columns), the primal step is z = J2 J2' n_p and the dual step
// r = R^{-1} J1' n_p. Adding a constraint applies one Householder reflection to J2 and
// appends a column to R; dropping one restores R's triangularity with Givens rotations
// (applied to R and J). Equalities enter first and are never dropped: their rows go into the
// factorisation and the equality-constrained minimum is solved in closed form (formula
// below). Linearly dependent equalities are skipped when consistent, reported Infeasible
// otherwise.
//
// Warm start (two independent mechanisms):
//  1. Hessian reuse: set_hessian(G) factorises G and forms L^{-T} once; then
//     solve(g0, CE, ce0, CI, ci0) solves with that G without refactorising.
//  2. Active-set guess: pass `warm_active_in` (a 0/1 vector over the inequalities, e.g. the
//     previous QpResult::active_in). After the equalities, the guessed inequalities (those
//     linearly independent of the rows already taken) are put in the factorisation and the
//     subproblem "equalities + guessed rows held with equality" is solved in closed form:
//     y1 = -R^{-T} b, x = J1 y1 - J2 J2' g0, u = R^{-1}(y1 + J1' g0). While some guessed
//     multiplier is negative, the most negative row is dropped and (x, u) recomputed. The
//     resulting pair (x, A) is dual feasible, i.e. a valid start of the dual method, which
//     then runs normally. The solution equals the cold one (strictly convex QP); only the
//     work differs. When the guess is right, a single feasibility pass (iterations == 1)
//     confirms optimality instead of |A| + 1 passes.
//  QpResult::iterations counts passes of step 1 (evaluate CI x + ci0, pick the most
//  violated row: O(m_in n) each); active_set_changes counts rank-one factorisation updates
//  (O(n^2) each), warm-start additions included.
//
// Sizes are fixed at construction (or resize()). All workspace is preallocated: solve()
// performs no heap allocation, provided the inputs bind to Eigen::Ref without a copy
// (column-major double matrices / vectors or contiguous blocks of them).
// Real-time safe: solve(), set_hessian() and result(). Not real-time safe: constructor,
// resize(). Not thread-safe: one solver per thread.
#pragma once

#include <Eigen/Dense>

#include "rpc/qp/qp_options.hpp"
#include "rpc/qp/qp_result.hpp"

namespace rpc::qp {

class QpSolver {
 public:
  using MatRef = Eigen::Ref<const Eigen::MatrixXd>;
  using VecRef = Eigen::Ref<const Eigen::VectorXd>;
  using IntVecRef = Eigen::Ref<const Eigen::VectorXi>;

  /// n >= 1 variables, m_eq >= 0 equalities, m_in >= 0 inequalities. Throws
  /// std::invalid_argument on bad sizes. Allocates all workspace.
  QpSolver(int n, int m_eq, int m_in, const QpOptions& options = QpOptions());

  /// Re-sizes (allocates). Forgets the Hessian.
  void resize(int n, int m_eq, int m_in);

  void set_options(const QpOptions& options) { options_ = options; }
  const QpOptions& options() const { return options_; }

  /// Factorises G (n x n, SPD) for subsequent solve() calls without G.
  /// Returns Optimal on success, InvalidInput (size/NaN/asymmetric, see QpOptions) or
  /// NotPositiveDefinite (Cholesky fails, or min diag(L) <= 1e-12 max diag(L), i.e.
  /// cond(G) >~ 1e24: numerically singular).
  QpStatus set_hessian(const MatRef& G);

  /// Solves with a new G (factorised here), i.e. set_hessian(G) followed by solve(...).
  const QpResult& solve(const MatRef& G, const VecRef& g0, const MatRef& CE, const VecRef& ce0,
                        const MatRef& CI, const VecRef& ci0);

  /// Solves with the G of the last successful set_hessian().
  const QpResult& solve(const VecRef& g0, const MatRef& CE, const VecRef& ce0, const MatRef& CI,
                        const VecRef& ci0);

  /// As above, starting from a guessed inequality active set (size m_in, entries 0/1).
  const QpResult& solve(const VecRef& g0, const MatRef& CE, const VecRef& ce0, const MatRef& CI,
                        const VecRef& ci0, const IntVecRef& warm_active_in);

  const QpResult& result() const { return result_; }
  int num_variables() const { return n_; }
  int num_equalities() const { return m_eq_; }
  int num_inequalities() const { return m_in_; }
  bool has_hessian() const { return hessian_ok_; }

 private:
  const QpResult& solve_impl(const VecRef& g0, const MatRef& CE, const VecRef& ce0,
                             const MatRef& CI, const VecRef& ci0, const int* warm);
  bool check_inputs(const VecRef& g0, const MatRef& CE, const VecRef& ce0, const MatRef& CI,
                    const VecRef& ci0) const;
  const QpResult& finish(QpStatus status, const char* message, const VecRef& g0);
  void add_equalities(const MatRef& CE);  // independent rows into the factorisation
  void apply_warm_start(const MatRef& CI, const int* warm, const VecRef& g0, const VecRef& ce0,
                        const VecRef& ci0);
  void recompute_primal_dual(const VecRef& g0, const VecRef& ce0, const VecRef& ci0);
  QpStatus dual_loop(const MatRef& CI, const VecRef& ci0);
  QpStatus satisfy_constraint(const MatRef& CI, const VecRef& ci0, int p);
  int most_violated(const MatRef& CI, const VecRef& ci0);

  // Kernels on the factorisation (J_, R_, q_). compute_step fills d_ = J'n, z_ = J2 J2'n,
  // r_ = R^{-1} J1'n. add_constraint uses d_ and appends `code` with multiplier `u`.
  using StridedVecRef = Eigen::Ref<const Eigen::VectorXd, 0, Eigen::InnerStride<>>;
  void compute_step(const StridedVecRef& np);  // np: a row of CE or CI, no copy
  bool step_is_dependent() const;
  void add_constraint(int code, double u);
  void drop_constraint(int position);

  bool budget_exhausted() { return ++steps_ > max_steps_; }
  double row_scale(double norm) const { return norm > 0.0 ? norm : 1.0; }

  int n_ = 0, m_eq_ = 0, m_in_ = 0;
  QpOptions options_;
  bool hessian_ok_ = false;

  Eigen::MatrixXd G_;  // copy of the Hessian (objective value)
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd J0_;  // L^{-T}
  Eigen::MatrixXd J_;   // L^{-T} Q
  Eigen::MatrixXd R_;   // upper triangular, leading q_ x q_ block used
  Eigen::VectorXd d_, z_, r_, w_, hh_, x_, u_, s_, ci_norm_, ce_norm_;
  Eigen::VectorXi active_;        // codes as in QpResult::active
  Eigen::VectorXi is_active_in_;  // 0/1 per inequality
  Eigen::VectorXi eq_skipped_;    // 1 for equalities dependent on earlier ones
  Eigen::VectorXi guess_;
  int q_ = 0;
  int num_eq_active_ = 0;
  int steps_ = 0, max_steps_ = 0;
  int changes_ = 0;
  int passes_ = 0;
  int blocking_ = -1;
  bool blocking_eq_ = false;

  QpResult result_;
};

}  // namespace rpc::qp
