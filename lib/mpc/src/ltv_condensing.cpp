#include "rpc/mpc/ltv_condensing.hpp"

namespace rpc::mpc::detail {

template <int NS, int NU>
void LtvChain<NS, NU>::resize(int N) {
  const auto n = static_cast<std::size_t>(N);
  A.assign(n, MatA::Identity());
  B.assign(n, MatB::Zero());
  q.assign(n, VecS::Zero());
  e.assign(n, VecS::Zero());
  P.assign(n, MatA::Zero());
  K.assign(n, MatK::Zero());
  H = Eigen::MatrixXd::Zero(NU * N, NU * N);
  g = Eigen::Matrix<double, NU, Eigen::Dynamic>::Zero(NU, N);
}

template <int NS, int NU>
void LtvChain<NS, NU>::condense(int N) {
  P[N - 1] = q[N - 1].asDiagonal();
  for (int k = N - 1; k >= 1; --k) {
    P[k - 1] = A[k].transpose() * P[k] * A[k];
    P[k - 1].diagonal() += q[k - 1];
  }
  for (int j = 0; j < N; ++j) K[j].noalias() = B[j].transpose() * P[j];
  MatB W;
  for (int l = 0; l < N; ++l) {
    W = B[l];
    for (int j = l; j < N; ++j) {
      H.template block<NU, NU>(NU * j, NU * l).noalias() = K[j] * W;
      if (j + 1 < N) W = A[j + 1] * W;
    }
  }
  VecS lambda = q[N - 1].cwiseProduct(e[N - 1]);
  constant = 0.5 * e[N - 1].dot(lambda);
  g.col(N - 1).noalias() = B[N - 1].transpose() * lambda;
  for (int k = N - 1; k >= 1; --k) {
    const VecS qe = q[k - 1].cwiseProduct(e[k - 1]);
    constant += 0.5 * e[k - 1].dot(qe);
    lambda = qe + A[k].transpose() * lambda;
    g.col(k - 1).noalias() = B[k - 1].transpose() * lambda;
  }
}

template struct LtvChain<6, 3>;
template struct LtvChain<2, 1>;

}  // namespace rpc::mpc::detail
