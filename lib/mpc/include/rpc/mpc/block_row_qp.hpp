// Dense strictly convex QP whose inequality rows are short: each row touches one contiguous
// block of at most 6 variables (a contact's force or wrench in the condensed MPC).
//
//   minimise    1/2 u' H u + g' u          (H n x n, symmetric positive definite)
//   subject to  a_i' u[o_i : o_i + w_i] >= b_i,   i = 0..m-1,   w_i <= 6
// Lagrangian L = 1/2 u'Hu + g'u - lambda'(A u - b): at the optimum H u + g = A' lambda,
// lambda >= 0, lambda_i (a_i'u - b_i) = 0 (the sign convention of rpc::qp::QpSolver).
//
// Method: the dual active-set method of Goldfarb and Idnani (Math. Programming 27, 1983), in
// its range-space form. H = L L' is factorised once per solve (in place, LAPACK-style blocked
// Cholesky). For the active set A (q rows) the solver keeps Y = L^-1 A_A' (n x q) and the
// Cholesky factor M of S = A_A H^-1 A_A' = Y'Y (q x q, lower). Adding the most violated row
// p: w = L^-1 a_p (a triangular solve that starts at o_p, since a_p is zero before it),
// t = M^-1 Y'w, dual step r = M^-T t, primal step z = L^-T (w - Y r), a_p' z = |w|^2 - |t|^2;
// appending p appends w to Y and the row [t', sqrt(|w|^2 - |t|^2)] to M (O(q^2)). Dropping a
// row deletes a column of Y and restores M's triangularity with Givens rotations (O(q^2)).
// So one active-set change costs O(n^2 / 2 + n q) instead of the O(n^2) Householder update of
// the null-space form (rpc::qp::QpSolver), and the factorisation of H is the only O(n^3) step.
//
// Warm start: `warm` (size m, 0/1, e.g. the previous active set mapped onto the new rows).
// The guessed rows (those independent of the ones already taken) are held as equalities,
// lambda = S^-1 (b_A - A_A u0) with u0 = -H^-1 g; while some lambda < 0 the most negative row
// is dropped; u = u0 + L^-T Y lambda. That pair is dual feasible, so the dual method continues
// from it and converges to the same (unique) optimum; a right guess needs one pass.
//
// Sizes: n <= max_variables, m <= max_rows, fixed at construction. solve() does not allocate
// and throws nothing: bad sizes and non-finite g or rows are InvalidInput; a non-finite H
// shows up in diag(L) and is reported NotPositiveDefinite. Not thread-safe.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "rpc/qp/qp_status.hpp"

namespace rpc::mpc {

/// Inequality rows a_i' u[offset_i : offset_i + width_i] >= lower_i (column i of coeff).
struct QpRows {
  QpRows() = default;
  explicit QpRows(int max_rows)
      : coeff(Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, max_rows)),
        offset(Eigen::VectorXi::Zero(max_rows)),
        width(Eigen::VectorXi::Zero(max_rows)),
        lower(Eigen::VectorXd::Zero(max_rows)) {}
  Eigen::Matrix<double, 6, Eigen::Dynamic> coeff;
  Eigen::VectorXi offset, width;
  Eigen::VectorXd lower;
  int count = 0;  ///< rows in use (the first `count` columns)
  int capacity() const { return static_cast<int>(lower.size()); }
};

struct BlockRowQpOptions {
  double feasibility_tol = 1e-9;  ///< a row counts as violated below -tol * |a_i|
  double dependency_tol = 1e-12;  ///< |w|^2 - |t|^2 below this * |w|^2: row dependent on A
  int max_iterations = 1000;      ///< budget of additions + drops per solve
};

struct BlockRowQpResult {
  rpc::qp::QpStatus status = rpc::qp::QpStatus::InvalidInput;
  const char* message = "not solved";
  Eigen::VectorXd x;                 ///< solution, first n entries valid
  Eigen::VectorXd lambda;            ///< multiplier per row, first m entries valid
  std::vector<std::uint8_t> active;  ///< 0/1 per row (feed back as the warm start)
  double objective = 0.0;            ///< 1/2 x'Hx + g'x
  int n = 0, m = 0;
  int num_active = 0;
  int iterations = 0;          ///< feasibility passes (1 = the start point was optimal)
  int active_set_changes = 0;  ///< additions + drops, warm-start additions included
};

class BlockRowQpSolver {
 public:
  /// Allocates all workspace. Throws std::invalid_argument on non-positive sizes.
  BlockRowQpSolver(int max_variables, int max_rows,
                   const BlockRowQpOptions& options = BlockRowQpOptions());

  /// Solves the QP. H (n x n): the lower triangle is read and overwritten by its Cholesky
  /// factor L. g: n. rows: rows.count <= max_rows, offsets + widths within n. warm: nullptr
  /// or rows.count flags.
  const BlockRowQpResult& solve(Eigen::Ref<Eigen::MatrixXd> H,
                                const Eigen::Ref<const Eigen::VectorXd>& g, const QpRows& rows,
                                const std::uint8_t* warm = nullptr);

  const BlockRowQpResult& result() const { return res_; }
  const BlockRowQpOptions& options() const { return options_; }
  void set_options(const BlockRowQpOptions& options) { options_ = options; }
  int max_variables() const { return max_n_; }
  int max_rows() const { return max_m_; }

 private:
  using LowerRef = Eigen::Ref<Eigen::MatrixXd>;
  bool inputs_ok(const LowerRef& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                 const QpRows& rows) const;
  const BlockRowQpResult& finish(rpc::qp::QpStatus status, const char* message, const LowerRef& L,
                                 const Eigen::Ref<const Eigen::VectorXd>& g);
  double row_dot(const QpRows& rows, int i, const Eigen::VectorXd& u) const;
  void solve_lower_sparse(const LowerRef& L, const QpRows& rows, int i);  // w_ = L^-1 a_i
  void project_on_active(const LowerRef& L, int offset);                  // v_, t_, r_ from w_
  bool append_active(int row, int offset);  // uses w_, t_ (dependent: false)
  void drop_active(int position);
  void warm_start(const LowerRef& L, const QpRows& rows, const std::uint8_t* warm);
  void multipliers_from_equalities(const QpRows& rows);
  int most_violated(const QpRows& rows) const;
  rpc::qp::QpStatus add_row(const LowerRef& L, const QpRows& rows, int p);

  int max_n_, max_m_;
  BlockRowQpOptions options_;
  int n_ = 0, m_ = 0, q_ = 0;
  int changes_ = 0;
  Eigen::MatrixXd Y_;  // column j = L^-1 a_{active_j} (first n_ rows)
  Eigen::MatrixXd M_;  // lower-triangular Cholesky factor of Y'Y (q_ x q_)
  Eigen::VectorXd x0_, w_, z_, v_, t_, r_, lam_, work_, row_norm_;
  Eigen::VectorXi active_;         // row index per active position
  Eigen::VectorXi active_offset_;  // its offset (first nonzero of its Y column)
  BlockRowQpResult res_;
};

}  // namespace rpc::mpc
