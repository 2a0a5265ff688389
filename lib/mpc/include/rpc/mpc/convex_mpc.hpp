// ConvexMpc: the single-rigid-body convex MPC of Di Carlo et al. 2018 (srbd.hpp), condensed
// over the stance wrenches (condensed_mpc_qp.hpp) and solved by the range-space dual
// active-set QP (block_row_qp.hpp), with the previous active set as the warm start.
//
// Use (a planner node, once per MPC step, e.g. every dt = 30 ms):
//   rpc::mpc::ConvexMpc mpc(config);            // validates, allocates everything
//   rpc::mpc::MpcProblem problem(config);       // per-call input, sized once
//   ... fill problem (time, x0, x_ref, schedule, contact points, inertias, weights) ...
//   const rpc::mpc::MpcSolution& s = mpc.update(problem);     // build() + solve()
//   if (s.ok()) use s.wrench.col(c) (first step, contact c) and s.states (prediction)
// Warm start: the active set of the previous solve is kept per (step, contact, cone row)
// and shifted by round((problem.time - previous time) / dt) steps, so a call per step reuses
// the previous plan's active rows one step earlier. The solution does not depend on it.
// Failure handling: update() never throws; a non-finite problem gives InvalidInput, an
// infeasible one Infeasible (status, message), and the wrenches are then zero.
// Real-time: update(), build() and solve() do not allocate (test MpcNoAlloc.*).
#pragma once

#include <cstdint>
#include <vector>

#include "rpc/mpc/block_row_qp.hpp"
#include "rpc/mpc/condensed_mpc_qp.hpp"
#include "rpc/mpc/mpc_config.hpp"
#include "rpc/mpc/mpc_problem.hpp"
#include "rpc/qp/qp_status.hpp"

namespace rpc::mpc {

struct MpcSolution {
  explicit MpcSolution(const MpcConfig& config);

  bool ok() const { return status == rpc::qp::QpStatus::Optimal; }
  /// [f; m] of contact c at step k (world frame, N and N m; m = 0 for point contacts;
  /// zero in swing).
  Eigen::Ref<const Vector6d> wrench_at(int k, int c) const { return wrench.col(k * nc + c); }

  rpc::qp::QpStatus status = rpc::qp::QpStatus::InvalidInput;
  const char* message = "not solved";
  Eigen::Matrix<double, 6, Eigen::Dynamic> wrench;   ///< column k nc + c
  Eigen::Matrix<double, 12, Eigen::Dynamic> states;  ///< predicted x_0..x_N (column k)
  double objective = 0.0;  ///< J at the solution (srbd cost incl. the constant part)
  int nc = 0;
  int num_variables = 0, num_rows = 0, num_active = 0;
  int iterations = 0, active_set_changes = 0;
  bool warm_started = false;
};

class ConvexMpc {
 public:
  /// Throws std::invalid_argument (MpcConfig::validate()).
  explicit ConvexMpc(const MpcConfig& config);

  const MpcSolution& update(const MpcProblem& problem);
  /// Condenses the problem (false: non-finite or inconsistent input).
  bool build(const MpcProblem& problem);
  /// Solves the last build(); fills solution().
  const MpcSolution& solve();

  const MpcSolution& solution() const { return sol_; }
  const MpcConfig& config() const { return config_; }
  const CondensedMpcQp& qp() const { return qp_; }
  const BlockRowQpResult& qp_result() const { return solver_.result(); }
  /// Wall time of the last update()'s build() and solve() [us] (steady clock).
  double last_build_us() const { return last_build_us_; }
  double last_solve_us() const { return last_solve_us_; }
  /// Forgets the previous active set (the next solve starts cold).
  void reset_warm_start() { have_prev_ = false; }

 private:
  const std::uint8_t* warm_guess();
  void remember_active_set();
  const MpcSolution& fail(rpc::qp::QpStatus status, const char* message);

  MpcConfig config_;
  CondensedMpcQp qp_;
  BlockRowQpSolver solver_;
  MpcSolution sol_;
  bool built_ = false;
  double time_ = 0.0;
  bool have_prev_ = false;
  double prev_time_ = 0.0;
  double last_build_us_ = 0.0, last_solve_us_ = 0.0;
  std::vector<std::uint8_t> prev_active_;  // [(k nc + c) kMaxConeRows + r]
  std::vector<std::uint8_t> guess_;        // per row of the current build
};

}  // namespace rpc::mpc
