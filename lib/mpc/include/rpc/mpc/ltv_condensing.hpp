// Condensing of one linear time-varying chain (a decoupled part of the SRBD: the rotation
// [Theta; omega] with the torque, or one axis [p; v] with the force):
//   s_k+1 = A_k s_k + B_k u_k + (affine),  k = 0..N-1,   cost 1/2 sum_k=1..N e_k' Q_k e_k,
//   e_k = s_k - s_ref,k = e_free,k + sum_j<k Phi(k, j+1) B_j u_j,
//   Phi(k, j) = A_k-1 ... A_j (identity for k = j).
// With u = [u_0; ...; u_N-1] the cost is 1/2 u'Hu + g'u + constant, where (for j >= l)
//   H(j, l) = B_j' P_j+1 Phi(j+1, l+1) B_l,    P_N = Q_N,  P_k = Q_k + A_k' P_k+1 A_k
//   g(j)    = B_j' lambda_j+1,                 lambda_N = Q_N e_N,  lambda_k = Q_k e_k + A_k'
//   lambda_k+1 constant = 1/2 sum_k e_free,k' Q_k e_free,k
// (the backward Lyapunov recursion for P, the adjoint recursion for g; the columns
// Phi(j+1, l+1) B_l are propagated forward). Cost O(N^2 NS^2 NU) instead of the
// O(N^3 NS^2 NU) of forming the prediction matrix and multiplying it out.
// Real-time: condense() does not allocate (storage sized by resize()).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace rpc::mpc::detail {

template <int NS, int NU>
struct LtvChain {
  using MatA = Eigen::Matrix<double, NS, NS>;
  using MatB = Eigen::Matrix<double, NS, NU>;
  using VecS = Eigen::Matrix<double, NS, 1>;
  using MatK = Eigen::Matrix<double, NU, NS>;

  std::vector<MatA> A;                          ///< A_k, k = 0..N-1
  std::vector<MatB> B;                          ///< B_k, k = 0..N-1
  std::vector<VecS> q;                          ///< diag(Q_k), k = 1..N at index k-1
  std::vector<VecS> e;                          ///< e_free,k, k = 1..N at index k-1
  std::vector<MatA> P;                          ///< P_k, k = 1..N at index k-1
  std::vector<MatK> K;                          ///< B_j' P_j+1
  Eigen::MatrixXd H;                            ///< NU N x NU N, blocks (j, l) with j >= l filled
  Eigen::Matrix<double, NU, Eigen::Dynamic> g;  ///< column j = g(j)
  double constant = 0.0;

  void resize(int N);
  void condense(int N);
};

extern template struct LtvChain<6, 3>;
extern template struct LtvChain<2, 1>;

}  // namespace rpc::mpc::detail
