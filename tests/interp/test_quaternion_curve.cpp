// HermiteQuaternionCurve: boundary conditions, closed forms, unit norm, finite differences.
#include <gtest/gtest.h>

#include <random>

#include "alloc_counter.hpp"
#include "rpc/interp/hermite_quaternion_curve.hpp"
#include "rpc/interp/quaternion_exp_log.hpp"

namespace rpc::interp {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// Finite differences of orientation: omega ~ log(q(t+h) q(t-h)^-1) / (2h), error
// O(h^2 |alpha'|) + eps/h; h = 1e-5 gives ~1e-10, tolerance 1e-6 (rad/s, rad/s^2).
constexpr double kH = 1e-5;
constexpr double kFdTol = 1e-6;
constexpr double kExact = 1e-12;

double rotation_distance(const Quaterniond& a, const Quaterniond& b) {
  return quat_log(a.conjugate() * b).norm();
}

Quaterniond random_quaternion(std::mt19937& rng) {
  std::normal_distribution<double> nd;
  return Quaterniond(nd(rng), nd(rng), nd(rng), nd(rng)).normalized();
}

Vector3d random_vector(std::mt19937& rng, double scale) {
  std::normal_distribution<double> nd;
  return scale * Vector3d(nd(rng), nd(rng), nd(rng));
}

TEST(QuaternionExpLog, RoundTrip) {
  std::mt19937 rng(3);
  for (int i = 0; i < 100; ++i) {
    Vector3d v = random_vector(rng, 1.0);
    if (v.norm() > 3.0) v *= 3.0 / v.norm();
    EXPECT_LE((quat_log(quat_exp(v)) - v).norm(), 1e-12);
  }
  EXPECT_LE(quat_log(quat_exp(Vector3d(1e-14, 0, 0))).norm(), 1e-13);
}

TEST(HermiteQuaternionCurve, BoundaryConditionsOnRandomCurves) {
  std::mt19937 rng(5);
  for (int i = 0; i < 50; ++i) {
    const Quaterniond q0 = random_quaternion(rng), q1 = random_quaternion(rng);
    const Vector3d w0 = random_vector(rng, 1.0), w1 = random_vector(rng, 1.0);
    const HermiteQuaternionCurve c(0.3, 1.5, q0, w0, q1, w1);
    EXPECT_LE(rotation_distance(c.orientation(0.3), q0), 1e-12);
    EXPECT_LE(rotation_distance(c.orientation(1.5), q1), 1e-11);
    EXPECT_LE((c.angular_velocity(0.3) - w0).norm(), 1e-12);
    EXPECT_LE((c.angular_velocity(1.5) - w1).norm(), 1e-11);
  }
}

TEST(HermiteQuaternionCurve, UnitNormAndFiniteDifferences) {
  std::mt19937 rng(6);
  for (int i = 0; i < 20; ++i) {
    const Quaterniond q0 = random_quaternion(rng), q1 = random_quaternion(rng);
    const HermiteQuaternionCurve c(0.0, 1.0, q0, random_vector(rng, 2.0), q1,
                                   random_vector(rng, 2.0));
    for (int k = 1; k < 50; ++k) {
      const double t = k / 50.0;
      Quaterniond q;
      Vector3d w, a;
      c.evaluate(t, q, w, a);
      EXPECT_NEAR(q.norm(), 1.0, 1e-14);
      const Vector3d w_fd =
          quat_log(c.orientation(t + kH) * c.orientation(t - kH).conjugate()) / (2 * kH);
      EXPECT_LE((w - w_fd).norm(), kFdTol * (1 + w.norm())) << "t=" << t;
      const Vector3d a_fd = (c.angular_velocity(t + kH) - c.angular_velocity(t - kH)) / (2 * kH);
      EXPECT_LE((a - a_fd).norm(), kFdTol * (1 + a.norm())) << "t=" << t;
    }
  }
}

TEST(HermiteQuaternionCurve, RestToRestIsCubicAboutFixedAxis) {
  // Zero end velocities: q = q0 exp(theta (3 s^2 - 2 s^3)), theta = log(q0^-1 q1).
  const Quaterniond q0(Eigen::AngleAxisd(0.4, Vector3d(1, 2, 3).normalized()));
  const Vector3d theta(0.3, -1.1, 0.6);
  const Quaterniond q1 = q0 * quat_exp(theta);
  const HermiteQuaternionCurve c(0.0, 2.0, q0, Vector3d::Zero(), q1, Vector3d::Zero());
  for (double t = 0.0; t <= 2.0; t += 0.1) {
    const double s = t / 2.0;
    const Quaterniond ref = q0 * quat_exp((3 * s * s - 2 * s * s * s) * theta);
    EXPECT_LE(rotation_distance(c.orientation(t), ref), kExact) << t;
    // World angular velocity = R0 theta ds/dt * (6 s - 6 s^2) (fixed axis).
    const Vector3d w_ref = q0 * theta * ((6 * s - 6 * s * s) / 2.0);
    EXPECT_LE((c.angular_velocity(t) - w_ref).norm(), kExact) << t;
  }
}

TEST(HermiteQuaternionCurve, ConstantAngularVelocityIsReproduced) {
  // q1 = exp(omega T) q0 (world-frame omega) with omega0 = omega1 = omega: uniform rotation.
  const Vector3d omega(0.2, 0.9, -0.5);
  const double T = 1.5;
  const Quaterniond q0(Eigen::AngleAxisd(1.0, Vector3d::UnitZ()));
  const Quaterniond q1 = quat_exp(omega * T) * q0;
  const HermiteQuaternionCurve c(0.0, T, q0, omega, q1, omega);
  for (double t = 0.0; t <= T; t += 0.05) {
    EXPECT_LE(rotation_distance(c.orientation(t), quat_exp(omega * t) * q0), 1e-12) << t;
    EXPECT_LE((c.angular_velocity(t) - omega).norm(), 1e-12) << t;
    EXPECT_LE(c.angular_acceleration(t).norm(), 1e-11) << t;
  }
}

TEST(HermiteQuaternionCurve, ShortWayAndClamping) {
  const Quaterniond q0 = Quaterniond::Identity();
  Quaterniond q1(Eigen::AngleAxisd(0.5, Vector3d::UnitX()));
  q1.coeffs() = -q1.coeffs();  // same rotation, opposite hemisphere
  const HermiteQuaternionCurve c(0.0, 1.0, q0, Vector3d::Zero(), q1, Vector3d::Zero());
  EXPECT_NEAR(rotation_distance(c.orientation(0.5), q0), 0.25, 1e-12);  // not 2 pi - 0.25
  EXPECT_LE(rotation_distance(c.orientation(-1.0), q0), kExact);
  EXPECT_LE(rotation_distance(c.orientation(4.0), q1), kExact);
  EXPECT_EQ(c.angular_velocity(4.0), c.angular_velocity(1.0));
}

TEST(HermiteQuaternionCurve, EvaluateDoesNotAllocate) {
  const HermiteQuaternionCurve c(0.0, 1.0, Quaterniond::Identity(), Vector3d(0.1, 0, 0),
                                 Quaterniond(Eigen::AngleAxisd(1.0, Vector3d::UnitY())),
                                 Vector3d::Zero());
  Quaterniond q;
  Vector3d w, a;
  double sum = 0.0;
  rpc::test::AllocGuard guard;
  for (int i = 0; i < 100; ++i) {
    c.evaluate(0.01 * i, q, w, a);
    sum += q.w() + w.sum() + a.sum();
  }
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace rpc::interp
