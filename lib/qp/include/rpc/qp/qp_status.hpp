// Outcome of a QP solve.
#pragma once

namespace rpc::qp {

/// Why `QpSolver::solve` returned.
enum class QpStatus {
  Optimal,     ///< KKT point found (within the tolerances of QpOptions).
  Infeasible,  ///< constraints cannot all hold; `QpResult::blocking_*` names the one that blocked
  NotPositiveDefinite,  ///< Cholesky of G failed: G is not (numerically) symmetric positive
                        ///< definite
  MaxIterations,  ///< QpOptions::max_iterations reached; x is the last dual iterate (not feasible)
  InvalidInput,   ///< size mismatch, NaN/Inf in an input, asymmetric G, or no Hessian set
};

/// Static string for logs ("Optimal", "Infeasible", ...). Never allocates.
const char* to_string(QpStatus status);

}  // namespace rpc::qp
