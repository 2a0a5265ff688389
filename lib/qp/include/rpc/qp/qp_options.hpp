// Tuning knobs of QpSolver. Defaults suit double-precision WBC / MPC problems.
#pragma once

namespace rpc::qp {

struct QpOptions {
  /// A constraint counts as violated when its value, divided by the 2-norm of its row,
  /// is below -feasibility_tol (units of x). Also used to accept a linearly dependent
  /// equality as redundant (|residual| / ||row|| <= feasibility_tol).
  double feasibility_tol = 1e-9;
  /// A new constraint normal n is treated as linearly dependent on the active normals when
  /// ||J2' n|| <= dependency_tol * ||J' n|| (J2 spans the complement of the active set, see
  /// qp_solver.hpp).
  double dependency_tol = 1e-10;
  /// Relative tolerance of the symmetry check max|G - G'| <= symmetry_tol * max(1, max|G|).
  double symmetry_tol = 1e-9;
  /// Bound on dual iterations (passes of step 1 + inner partial steps). <= 0 means
  /// 3 * (n + m_eq + m_in) + 10.
  int max_iterations = 0;
};

}  // namespace rpc::qp
