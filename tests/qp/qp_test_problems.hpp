// Random QP generators and an independent KKT checker for the QP tests.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <random>

#include "rpc/qp/qp_result.hpp"

namespace rpc::qp::test {

struct QpProblem {
  Eigen::MatrixXd G, CE, CI;
  Eigen::VectorXd g0, ce0, ci0;
};

inline Eigen::MatrixXd random_matrix(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> nd(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = nd(rng);
  return m;
}

/// Feasible by construction: a point x_f satisfies CE x_f + ce0 = 0 and CI x_f + ci0 =
/// slack >= 0 (about a third of the slacks are zero, so the feasible set has corners at x_f).
/// g0 is large so that many inequalities are active at the optimum.
inline QpProblem random_feasible_problem(std::mt19937& rng, int n, int m_eq, int m_in) {
  QpProblem p;
  const Eigen::MatrixXd M = random_matrix(rng, n, n);
  p.G = M.transpose() * M / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.g0 = 10.0 * random_matrix(rng, n, 1);
  const Eigen::VectorXd xf = random_matrix(rng, n, 1);
  p.CE = random_matrix(rng, m_eq, n);
  p.ce0 = -p.CE * xf;
  p.CI = random_matrix(rng, m_in, n);
  std::uniform_real_distribution<double> ud(0.0, 1.0);
  Eigen::VectorXd slack(m_in);
  for (int i = 0; i < m_in; ++i) slack(i) = ud(rng) < 0.33 ? 0.0 : ud(rng);
  p.ci0 = -p.CI * xf + slack;
  return p;
}

/// KKT residuals of (x, lambda_eq, lambda_in) for
///   min 1/2 x'Gx + g0'x  s.t. CE x + ce0 = 0, CI x + ci0 >= 0
/// with G x + g0 = CE' mu + CI' lambda. All entries are infinity norms.
struct KktResiduals {
  double stationarity = 0.0;     // ||G x + g0 - CE' mu - CI' lambda||
  double equality = 0.0;         // ||CE x + ce0||
  double inequality = 0.0;       // max(0, -(CI x + ci0))
  double dual = 0.0;             // max(0, -lambda)
  double complementarity = 0.0;  // max |lambda_i (CI x + ci0)_i|
  double scale = 1.0;            // 1 + ||G|| ||x|| + ||g0|| + ||ce0|| + ||ci0||
};

inline KktResiduals kkt_residuals(const QpProblem& p, const QpResult& r) {
  KktResiduals k;
  const Eigen::VectorXd& x = r.x;
  Eigen::VectorXd grad = p.G * x + p.g0;
  if (p.CE.rows() > 0) grad -= p.CE.transpose() * r.lambda_eq;
  if (p.CI.rows() > 0) grad -= p.CI.transpose() * r.lambda_in;
  k.stationarity = grad.lpNorm<Eigen::Infinity>();
  if (p.CE.rows() > 0) k.equality = (p.CE * x + p.ce0).lpNorm<Eigen::Infinity>();
  if (p.CI.rows() > 0) {
    const Eigen::VectorXd s = p.CI * x + p.ci0;
    k.inequality = std::max(0.0, -s.minCoeff());
    k.dual = std::max(0.0, -r.lambda_in.minCoeff());
    k.complementarity = r.lambda_in.cwiseProduct(s).lpNorm<Eigen::Infinity>();
  }
  k.scale = 1.0 + p.G.lpNorm<Eigen::Infinity>() * x.lpNorm<Eigen::Infinity>() +
            p.g0.lpNorm<Eigen::Infinity>();
  if (p.ce0.size() > 0) k.scale += p.ce0.lpNorm<Eigen::Infinity>();
  if (p.ci0.size() > 0) k.scale += p.ci0.lpNorm<Eigen::Infinity>();
  return k;
}

}  // namespace rpc::qp::test
