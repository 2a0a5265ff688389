// Scalar curves against closed forms and finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "alloc_counter.hpp"
#include "rpc/interp/cosine_interpolate.hpp"
#include "rpc/interp/hermite_curve.hpp"
#include "rpc/interp/min_jerk_curve.hpp"

namespace rpc::interp {
namespace {

// Central differences with h = 1e-5 s: truncation ~ h^2 |f'''| / 6 ~ 1e-10 for the O(1..100)
// derivatives here, round-off ~ eps |f| / h ~ 1e-11. 1e-6 leaves a wide margin; a wrong
// coefficient gives errors of O(1).
constexpr double kH = 1e-5;
constexpr double kFdTol = 1e-6;
constexpr double kExact = 1e-12;

template <typename Curve>
void expect_derivatives_match_finite_differences(const Curve& c) {
  const double T = c.t1() - c.t0();
  for (int i = 1; i < 40; ++i) {
    const double t = c.t0() + T * i / 40.0;
    const ScalarSample s = c.evaluate(t);
    const ScalarSample sp = c.evaluate(t + kH), sm = c.evaluate(t - kH);
    EXPECT_NEAR(s.vel, (sp.pos - sm.pos) / (2 * kH), kFdTol * (1 + std::abs(s.vel))) << t;
    EXPECT_NEAR(s.acc, (sp.vel - sm.vel) / (2 * kH), kFdTol * (1 + std::abs(s.acc))) << t;
  }
}

template <typename Curve>
void expect_clamped_outside(const Curve& c) {
  const ScalarSample a = c.evaluate(c.t0()), b = c.evaluate(c.t1());
  const ScalarSample before = c.evaluate(c.t0() - 3.0), after = c.evaluate(c.t1() + 3.0);
  EXPECT_EQ(before.pos, a.pos);
  EXPECT_EQ(before.vel, a.vel);
  EXPECT_EQ(before.acc, a.acc);
  EXPECT_EQ(after.pos, b.pos);
  EXPECT_EQ(after.vel, b.vel);
  EXPECT_EQ(after.acc, b.acc);
}

TEST(CosineInterpolate, ClosedForm) {
  const CosineInterpolate c(1.0, 3.0, -2.0, 4.0);
  EXPECT_NEAR(c.position(1.0), -2.0, kExact);
  EXPECT_NEAR(c.position(3.0), 4.0, kExact);
  EXPECT_NEAR(c.position(2.0), 1.0, kExact);
  EXPECT_NEAR(c.velocity(1.0), 0.0, kExact);
  EXPECT_NEAR(c.velocity(3.0), 0.0, kExact);
  EXPECT_NEAR(c.velocity(2.0), 6.0 * M_PI / 4.0, kExact);  // D pi / (2T)
  EXPECT_NEAR(c.acceleration(1.0), 6.0 * M_PI * M_PI / 8.0, kExact);
  expect_derivatives_match_finite_differences(c);
  expect_clamped_outside(c);
}

TEST(HermiteCurve, BoundaryConditions) {
  const HermiteCurve h(0.2, 1.7, 0.3, -1.0, 2.0, 0.5);
  EXPECT_NEAR(h.position(0.2), 0.3, kExact);
  EXPECT_NEAR(h.velocity(0.2), -1.0, kExact);
  EXPECT_NEAR(h.position(1.7), 2.0, kExact);
  EXPECT_NEAR(h.velocity(1.7), 0.5, kExact);
  expect_derivatives_match_finite_differences(h);
  expect_clamped_outside(h);
}

TEST(HermiteCurve, ReproducesAnyCubic) {
  const auto f = [](double t) { return 1.0 + 2.0 * t - t * t + 0.5 * t * t * t; };
  const auto df = [](double t) { return 2.0 - 2.0 * t + 1.5 * t * t; };
  const auto ddf = [](double t) { return -2.0 + 3.0 * t; };
  const HermiteCurve h(0.5, 2.0, f(0.5), df(0.5), f(2.0), df(2.0));
  for (double t = 0.5; t <= 2.0; t += 0.05) {
    EXPECT_NEAR(h.position(t), f(t), kExact) << t;
    EXPECT_NEAR(h.velocity(t), df(t), kExact) << t;
    EXPECT_NEAR(h.acceleration(t), ddf(t), 1e-11) << t;
  }
}

TEST(HermiteCurve, ChainedSegmentsAreC1) {
  const HermiteCurve a(0.0, 1.0, 0.0, 0.0, 1.0, 2.0), b(1.0, 1.5, 1.0, 2.0, 0.0, 0.0);
  EXPECT_NEAR(a.position(1.0), b.position(1.0), kExact);
  EXPECT_NEAR(a.velocity(1.0), b.velocity(1.0), kExact);
}

TEST(MinJerkCurve, BoundaryConditions) {
  const MinJerkCurve m(-0.5, 0.7, 1.0, 0.2, -3.0, -0.4, 1.5, 2.0);
  const ScalarSample a = m.evaluate(-0.5), b = m.evaluate(0.7);
  EXPECT_NEAR(a.pos, 1.0, kExact);
  EXPECT_NEAR(a.vel, 0.2, kExact);
  EXPECT_NEAR(a.acc, -3.0, kExact);
  EXPECT_NEAR(b.pos, -0.4, 1e-11);
  EXPECT_NEAR(b.vel, 1.5, 1e-11);
  EXPECT_NEAR(b.acc, 2.0, 1e-10);
  expect_derivatives_match_finite_differences(m);
  expect_clamped_outside(m);
}

TEST(MinJerkCurve, RestToRestIsClassicQuintic) {
  // p = p0 + D (10 s^3 - 15 s^4 + 6 s^5) (Flash & Hogan).
  const double T = 2.0, p0 = 0.5, D = 1.5;
  const MinJerkCurve m(0.0, T, p0, 0.0, 0.0, p0 + D, 0.0, 0.0);
  for (double t = 0.0; t <= T; t += 0.1) {
    const double s = t / T;
    EXPECT_NEAR(m.position(t),
                p0 + D * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5)), kExact);
    EXPECT_NEAR(m.velocity(t), D / T * (30 * s * s - 60 * std::pow(s, 3) + 30 * std::pow(s, 4)),
                kExact);
  }
}

TEST(ScalarCurves, ConstructionRejectsEmptyInterval) {
  EXPECT_THROW(HermiteCurve(1.0, 1.0, 0, 0, 0, 0), std::invalid_argument);
  EXPECT_THROW(MinJerkCurve(1.0, 0.5, 0, 0, 0, 0, 0, 0), std::invalid_argument);
  EXPECT_THROW(CosineInterpolate(0.0, 0.0, 0, 1), std::invalid_argument);
}

TEST(ScalarCurves, EvaluateDoesNotAllocate) {
  const HermiteCurve h(0.0, 1.0, 0.0, 1.0, 2.0, 0.0);
  const MinJerkCurve m(0.0, 1.0, 0.0, 1.0, 0.0, 2.0, 0.0, 0.0);
  const CosineInterpolate c(0.0, 1.0, 0.0, 1.0);
  double sum = 0.0;
  rpc::test::AllocGuard guard;
  for (int i = 0; i < 100; ++i) {
    sum += h.evaluate(0.01 * i).acc + m.evaluate(0.01 * i).acc + c.evaluate(0.01 * i).acc;
  }
  EXPECT_EQ(guard.count(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace rpc::interp
