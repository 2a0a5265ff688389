#include "rpc/mpc/convex_mpc.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace rpc::mpc {

using rpc::qp::QpStatus;

namespace {
const MpcConfig& validated(const MpcConfig& config) {
  config.validate();
  return config;
}
}  // namespace

MpcSolution::MpcSolution(const MpcConfig& config)
    : wrench(Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(
          6, config.horizon * config.num_contacts())),
      states(Eigen::Matrix<double, 12, Eigen::Dynamic>::Zero(12, config.horizon + 1)),
      nc(config.num_contacts()) {}

ConvexMpc::ConvexMpc(const MpcConfig& config)
    : config_(validated(config)),
      qp_(config_),
      solver_(std::max(1, config_.max_variables()), config_.max_rows(), config_.qp),
      sol_(config_),
      prev_active_(
          static_cast<std::size_t>(config_.horizon * config_.num_contacts() * kMaxConeRows), 0),
      guess_(static_cast<std::size_t>(config_.max_rows()), 0) {}

bool ConvexMpc::build(const MpcProblem& problem) {
  built_ = qp_.build(problem);
  time_ = problem.time;
  return built_;
}

const MpcSolution& ConvexMpc::update(const MpcProblem& problem) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  const bool built = build(problem);
  const Clock::time_point t1 = Clock::now();
  last_build_us_ = std::chrono::duration<double, std::micro>(t1 - t0).count();
  last_solve_us_ = 0.0;
  if (!built) return fail(QpStatus::InvalidInput, "non-finite or inconsistent problem");
  const MpcSolution& s = solve();
  last_solve_us_ = std::chrono::duration<double, std::micro>(Clock::now() - t1).count();
  return s;
}

const std::uint8_t* ConvexMpc::warm_guess() {
  if (!config_.warm_start || !have_prev_) return nullptr;
  const double steps = (time_ - prev_time_) / config_.dt;
  const long shift = std::lround(steps);
  if (!(steps > -0.5) || shift >= config_.horizon) return nullptr;
  const int N = config_.horizon, nc = config_.num_contacts();
  for (int k = 0; k < N; ++k) {
    for (int c = 0; c < nc; ++c) {
      const int r0 = qp_.first_row(k, c);
      if (r0 < 0) continue;
      const int kp = k + static_cast<int>(shift);
      const int rows = qp_.contact(c).num_rows();
      for (int r = 0; r < rows; ++r) {
        guess_[static_cast<std::size_t>(r0 + r)] =
            kp < N ? prev_active_[static_cast<std::size_t>((kp * nc + c) * kMaxConeRows + r)] : 0;
      }
    }
  }
  return guess_.data();
}

void ConvexMpc::remember_active_set() {
  const BlockRowQpResult& res = solver_.result();
  const int N = config_.horizon, nc = config_.num_contacts();
  std::fill(prev_active_.begin(), prev_active_.end(), 0);
  for (int k = 0; k < N; ++k) {
    for (int c = 0; c < nc; ++c) {
      const int r0 = qp_.first_row(k, c);
      if (r0 < 0) continue;
      for (int r = 0; r < qp_.contact(c).num_rows(); ++r) {
        prev_active_[static_cast<std::size_t>((k * nc + c) * kMaxConeRows + r)] =
            res.active[static_cast<std::size_t>(r0 + r)];
      }
    }
  }
  prev_time_ = time_;
  have_prev_ = true;
}

const MpcSolution& ConvexMpc::fail(QpStatus status, const char* message) {
  sol_.status = status;
  sol_.message = message;
  sol_.wrench.setZero();
  sol_.states.setZero();
  sol_.objective = 0.0;
  sol_.num_variables = qp_.num_variables();
  sol_.num_rows = qp_.num_rows();
  sol_.num_active = sol_.iterations = sol_.active_set_changes = 0;
  sol_.warm_started = false;
  have_prev_ = false;
  return sol_;
}

const MpcSolution& ConvexMpc::solve() {
  if (!built_) return fail(QpStatus::InvalidInput, "build() failed or was not called");
  const int n = qp_.num_variables();
  sol_.num_variables = n;
  sol_.num_rows = qp_.num_rows();
  if (n == 0) {  // no contact over the whole horizon: ballistic prediction
    qp_.unpack(solver_.result().x.head(0), sol_.wrench, sol_.states);
    sol_.status = QpStatus::Optimal;
    sol_.message = "no contact in the horizon";
    sol_.objective = qp_.constant();
    sol_.num_active = sol_.iterations = sol_.active_set_changes = 0;
    sol_.warm_started = false;
    return sol_;
  }
  const std::uint8_t* warm = warm_guess();
  const BlockRowQpResult& res = solver_.solve(qp_.hessian(), qp_.gradient(), qp_.rows(), warm);
  if (res.status != QpStatus::Optimal) return fail(res.status, res.message);
  qp_.unpack(res.x.head(n), sol_.wrench, sol_.states);
  sol_.status = res.status;
  sol_.message = res.message;
  sol_.objective = res.objective + qp_.constant();
  sol_.num_active = res.num_active;
  sol_.iterations = res.iterations;
  sol_.active_set_changes = res.active_set_changes;
  sol_.warm_started = warm != nullptr;
  remember_active_set();
  return sol_;
}

}  // namespace rpc::mpc
