// Vector curves (fixed and dynamic size) against closed forms and finite differences.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "rpc/interp/cosine_interpolate.hpp"
#include "rpc/interp/cosine_interpolate_vec.hpp"
#include "rpc/interp/cubic_bezier.hpp"
#include "rpc/interp/hermite_curve.hpp"
#include "rpc/interp/hermite_curve_vec.hpp"
#include "rpc/interp/min_jerk_curve.hpp"
#include "rpc/interp/min_jerk_curve_vec.hpp"

namespace rpc::interp {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kH = 1e-5;  // see test_scalar_curves.cpp for the error budget
constexpr double kFdTol = 1e-6;
constexpr double kExact = 1e-12;

template <typename Curve>
void expect_vector_fd(const Curve& c) {
  const double T = c.t1() - c.t0();
  const Eigen::Index n = c.dim();
  typename Curve::Vector p(n), v(n), a(n), pp(n), vp(n), ap(n), pm(n), vm(n), am(n);
  for (int i = 1; i < 30; ++i) {
    const double t = c.t0() + T * i / 30.0;
    c.evaluate(t, p, v, a);
    c.evaluate(t + kH, pp, vp, ap);
    c.evaluate(t - kH, pm, vm, am);
    EXPECT_LE((v - (pp - pm) / (2 * kH)).norm(), kFdTol * (1 + v.norm())) << t;
    EXPECT_LE((a - (vp - vm) / (2 * kH)).norm(), kFdTol * (1 + a.norm())) << t;
  }
}

TEST(HermiteCurveVec, MatchesScalarPerCoordinateAndBoundaries) {
  const Vector3d p0(0.1, -0.2, 0.8), v0(0.5, 0.0, -0.3), p1(0.4, 0.1, 0.75), v1(0, 0, 0.2);
  const HermiteCurveVec<3> h(0.0, 0.8, p0, v0, p1, v1);
  EXPECT_LE((h.position(0.0) - p0).norm(), kExact);
  EXPECT_LE((h.velocity(0.0) - v0).norm(), kExact);
  EXPECT_LE((h.position(0.8) - p1).norm(), kExact);
  EXPECT_LE((h.velocity(0.8) - v1).norm(), kExact);
  for (int k = 0; k < 3; ++k) {
    const HermiteCurve s(0.0, 0.8, p0(k), v0(k), p1(k), v1(k));
    for (double t = 0.0; t <= 0.8; t += 0.05) {
      EXPECT_NEAR(h.position(t)(k), s.position(t), kExact);
      EXPECT_NEAR(h.acceleration(t)(k), s.acceleration(t), 1e-10);
    }
  }
  expect_vector_fd(h);
  const Vector3d jerk_fd = (h.acceleration(0.5) - h.acceleration(0.3)) / 0.2;  // exact: cubic
  EXPECT_LE((h.jerk() - jerk_fd).norm(), 1e-9 * (1 + jerk_fd.norm()));
  // Dynamic-size instance gives the same numbers.
  const HermiteCurveVec<> hd(0.0, 0.8, VectorXd(p0), VectorXd(v0), VectorXd(p1), VectorXd(v1));
  EXPECT_LE((hd.position(0.33) - h.position(0.33)).norm(), kExact);
  EXPECT_THROW(HermiteCurveVec<>(0, 1, VectorXd::Zero(2), VectorXd::Zero(3), VectorXd::Zero(2),
                                 VectorXd::Zero(2)),
               std::invalid_argument);
}

TEST(MinJerkCurveVec, BoundariesAndFiniteDifferences) {
  const VectorXd p0 = VectorXd::LinSpaced(7, -1.0, 1.0), p1 = VectorXd::Constant(7, 0.3);
  const VectorXd v0 = VectorXd::Constant(7, 0.5), a0 = VectorXd::Constant(7, -1.0);
  const VectorXd v1 = VectorXd::Zero(7), a1 = VectorXd::Constant(7, 2.0);
  const MinJerkCurveVec<> m(1.0, 2.5, p0, v0, a0, p1, v1, a1);
  VectorXd p(7), v(7), a(7);
  m.evaluate(1.0, p, v, a);
  EXPECT_LE((p - p0).norm(), kExact);
  EXPECT_LE((v - v0).norm(), kExact);
  EXPECT_LE((a - a0).norm(), kExact);
  m.evaluate(2.5, p, v, a);
  EXPECT_LE((p - p1).norm(), 1e-11);
  EXPECT_LE((v - v1).norm(), 1e-11);
  EXPECT_LE((a - a1).norm(), 1e-10);
  expect_vector_fd(m);
  const MinJerkCurve s(1.0, 2.5, p0(2), v0(2), a0(2), p1(2), v1(2), a1(2));
  EXPECT_NEAR(m.position(1.9)(2), s.position(1.9), kExact);
  // Rest-to-rest constructor.
  const MinJerkCurveVec<3> r(0.0, 1.0, Vector3d::Zero(), Vector3d::Ones());
  EXPECT_LE((r.position(0.5) - 0.5 * Vector3d::Ones()).norm(), kExact);
  EXPECT_LE(r.velocity(1.0).norm(), kExact);
}

TEST(CosineInterpolateVec, MatchesScalar) {
  const Vector3d p0(1, 2, 3), p1(-1, 0, 5);
  const CosineInterpolateVec<3> c(0.5, 1.5, p0, p1);
  for (int k = 0; k < 3; ++k) {
    const CosineInterpolate s(0.5, 1.5, p0(k), p1(k));
    for (double t = 0.0; t <= 2.0; t += 0.1) {
      EXPECT_NEAR(c.position(t)(k), s.position(t), kExact);
      EXPECT_NEAR(c.velocity(t)(k), s.velocity(t), kExact);
      EXPECT_NEAR(c.acceleration(t)(k), s.acceleration(t), kExact);
    }
  }
  expect_vector_fd(c);
}

TEST(CubicBezier, EndpointsTangentsAndLine) {
  const Vector3d P0(0, 0, 0), P1(1, 2, 0), P2(3, 2, 1), P3(4, 0, 1);
  const double T = 2.0;
  const CubicBezier<3> b(1.0, 1.0 + T, P0, P1, P2, P3);
  EXPECT_LE((b.position(1.0) - P0).norm(), kExact);
  EXPECT_LE((b.position(3.0) - P3).norm(), kExact);
  EXPECT_LE((b.velocity(1.0) - 3.0 * (P1 - P0) / T).norm(), kExact);
  EXPECT_LE((b.velocity(3.0) - 3.0 * (P3 - P2) / T).norm(), kExact);
  EXPECT_LE((b.acceleration(1.0) - 6.0 * (P2 - 2 * P1 + P0) / (T * T)).norm(), kExact);
  // de Casteljau at s = 1/2 is an independent oracle for the midpoint.
  const Vector3d m = 0.125 * (P0 + 3 * P1 + 3 * P2 + P3);
  EXPECT_LE((b.position(2.0) - m).norm(), kExact);
  expect_vector_fd(b);
  // Evenly spaced collinear control points: uniform motion.
  const CubicBezier<3> line(0.0, 1.0, P0, P3 / 3.0, 2.0 * P3 / 3.0, P3);
  for (double t = 0.0; t <= 1.0; t += 0.1) {
    EXPECT_LE((line.velocity(t) - P3).norm(), kExact);
    EXPECT_LE(line.acceleration(t).norm(), kExact);
  }
}

TEST(VectorCurves, ClampedOutsideInterval) {
  const HermiteCurveVec<3> h(0.0, 1.0, Vector3d::Zero(), Vector3d::Ones(), Vector3d::Ones(),
                             Vector3d::Zero());
  EXPECT_EQ(h.position(-1.0), h.position(0.0));
  EXPECT_EQ(h.velocity(-1.0), h.velocity(0.0));
  EXPECT_EQ(h.position(5.0), h.position(1.0));
  EXPECT_EQ(h.acceleration(5.0), h.acceleration(1.0));
}

TEST(VectorCurves, EvaluateDoesNotAllocate) {
  const VectorXd z = VectorXd::Zero(25), o = VectorXd::Ones(25);
  const MinJerkCurveVec<> m(0.0, 1.0, z, z, z, o, z, z);
  const HermiteCurveVec<> h(0.0, 1.0, z, o, o, z);
  const CubicBezier<> b(0.0, 1.0, z, o, o, z);
  const CosineInterpolateVec<> c(0.0, 1.0, z, o);
  const HermiteCurveVec<3> h3(0.0, 1.0, Vector3d::Zero(), Vector3d::Ones(), Vector3d::Ones(),
                              Vector3d::Zero());
  VectorXd p(25), v(25), a(25);
  Vector3d p3, v3, a3;
  double sum = 0.0;
  rpc::test::AllocGuard guard;
  for (int i = 0; i < 50; ++i) {
    const double t = 0.02 * i;
    m.evaluate(t, p, v, a);
    sum += a.sum();
    h.evaluate(t, p, v, a);
    sum += a.sum();
    b.evaluate(t, p, v, a);
    sum += a.sum();
    c.evaluate(t, p, v, a);
    sum += a.sum();
    h3.evaluate(t, p3, v3, a3);
    sum += a3.sum() + h3.position(t).sum();  // fixed size returns by value: no heap
  }
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace rpc::interp
