// Horner evaluation of p(tau) = sum_k c[k] tau^k and its first two derivatives.
// C is double or an Eigen vector type; outputs are assigned (no allocation when they
// already have the coefficients' size). N = number of coefficients (degree + 1), N >= 3.
#pragma once

#include <array>

namespace rpc::interp {

template <typename C, std::size_t N, typename Out>
void polynomial_eval(const std::array<C, N>& c, double tau, Out& pos, Out& vel, Out& acc) {
  static_assert(N >= 3, "need at least a quadratic");
  pos = c[N - 1];
  vel = double(N - 1) * c[N - 1];
  acc = double((N - 1) * (N - 2)) * c[N - 1];
  for (std::size_t k = N - 1; k-- > 0;) {
    pos = pos * tau + c[k];
    if (k >= 1) vel = vel * tau + double(k) * c[k];
    if (k >= 2) acc = acc * tau + double(k * (k - 1)) * c[k];
  }
}

}  // namespace rpc::interp
