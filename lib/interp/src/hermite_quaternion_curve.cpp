#include "rpc/interp/hermite_quaternion_curve.hpp"

#include "rpc/interp/curve_time.hpp"
#include "rpc/interp/quaternion_exp_log.hpp"

namespace rpc::interp {

HermiteQuaternionCurve::HermiteQuaternionCurve(double t0, double t1, const Eigen::Quaterniond& q0,
                                               const Eigen::Vector3d& omega0,
                                               const Eigen::Quaterniond& q1,
                                               const Eigen::Vector3d& omega1)
    : t0_(t0), t1_(t1), q0_(q0.normalized()) {
  check_interval(t0, t1, "HermiteQuaternionCurve");
  const double T = t1 - t0;
  Eigen::Quaterniond q1n = q1.normalized();
  if ((q0_.conjugate() * q1n).w() < 0.0) q1n.coeffs() = -q1n.coeffs();  // short way
  w1_ = q0_.conjugate() * omega0 * (T / 3.0);
  w3_ = q1n.conjugate() * omega1 * (T / 3.0);
  w2_ = quat_log(quat_exp(w1_).conjugate() * q0_.conjugate() * q1n * quat_exp(w3_).conjugate());
}

void HermiteQuaternionCurve::evaluate(double t, Eigen::Quaterniond& q, Eigen::Vector3d& omega,
                                      Eigen::Vector3d& alpha) const {
  const double T = t1_ - t0_;
  const double s = clamped_elapsed(t, t0_, t1_) / T, r = 1.0 - s;
  const double b1 = 1.0 - r * r * r, b2 = 3.0 * s * s - 2.0 * s * s * s, b3 = s * s * s;
  const double d1 = 3.0 * r * r, d2 = 6.0 * s * r, d3 = 3.0 * s * s;
  const double dd1 = -6.0 * r, dd2 = 6.0 - 12.0 * s, dd3 = 6.0 * s;
  const Eigen::Quaterniond qa = q0_ * quat_exp(b1 * w1_);
  const Eigen::Quaterniond qb = qa * quat_exp(b2 * w2_);
  q = qb * quat_exp(b3 * w3_);
  q.normalize();
  const Eigen::Vector3d u1 = q0_ * w1_;
  const Eigen::Vector3d u2 = qa * w2_;
  const Eigen::Vector3d u3 = qb * w3_;
  omega = (d1 * u1 + d2 * u2 + d3 * u3) / T;
  alpha = (dd1 * u1 + dd2 * u2 + dd3 * u3 + (d1 * u1).cross(d2 * u2) +
           (d1 * u1 + d2 * u2).cross(d3 * u3)) /
          (T * T);
}

Eigen::Quaterniond HermiteQuaternionCurve::orientation(double t) const {
  Eigen::Quaterniond q;
  Eigen::Vector3d w, a;
  evaluate(t, q, w, a);
  return q;
}

Eigen::Vector3d HermiteQuaternionCurve::angular_velocity(double t) const {
  Eigen::Quaterniond q;
  Eigen::Vector3d w, a;
  evaluate(t, q, w, a);
  return w;
}

Eigen::Vector3d HermiteQuaternionCurve::angular_acceleration(double t) const {
  Eigen::Quaterniond q;
  Eigen::Vector3d w, a;
  evaluate(t, q, w, a);
  return a;
}

}  // namespace rpc::interp
