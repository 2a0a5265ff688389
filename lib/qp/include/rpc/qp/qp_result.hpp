// What QpSolver::solve returns. Sized once by QpSolver; never reallocated in solve().
#pragma once

#include <Eigen/Dense>

#include "rpc/qp/qp_status.hpp"

namespace rpc::qp {

struct QpResult {
  QpStatus status = QpStatus::InvalidInput;
  /// Static description of the outcome (e.g. "equality constraints are inconsistent").
  const char* message = "not solved";

  Eigen::VectorXd x;          ///< primal solution, size n
  double objective = 0.0;     ///< 1/2 x'Gx + g0'x at x
  Eigen::VectorXd lambda_eq;  ///< equality multipliers, size m_eq (0 for redundant rows)
  Eigen::VectorXd lambda_in;  ///< inequality multipliers, size m_in, >= 0, 0 when inactive

  /// Active set, first `num_active` entries are valid: equality i is stored as -(i+1),
  /// inequality j as j (0-based). Equalities come first. Use the helpers below.
  Eigen::VectorXi active;
  int num_active = 0;
  /// Per inequality: 1 when in the final active set, else 0. Size m_in. Feed this back as
  /// the warm-start set of the next solve.
  Eigen::VectorXi active_in;

  int iterations = 0;          ///< passes of the primal-feasibility check (step 1 of the paper)
  int active_set_changes = 0;  ///< constraints added + dropped, including warm-start additions

  /// When status == Infeasible: the constraint that could not be satisfied.
  bool blocking_is_equality = false;
  int blocking_index = -1;

  bool optimal() const { return status == QpStatus::Optimal; }
};

}  // namespace rpc::qp
