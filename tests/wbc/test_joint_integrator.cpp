// Leaky joint integrator against its closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "rpc/wbc/joint_integrator.hpp"

namespace rpc::wbc {
namespace {

TEST(JointIntegrator, ConstantAccelerationClosedForm) {
  JointIntegratorConfig cfg;
  cfg.dt = 0.001;
  cfg.vel_cutoff_hz = 3.0;
  cfg.pos_cutoff_hz = 1.5;
  cfg.max_pos_err = 10.0;  // inactive here
  JointIntegrator integ(2, cfg);
  const double a_v = 1.0 - std::exp(-2.0 * M_PI * 3.0 * 0.001);
  const double a_p = 1.0 - std::exp(-2.0 * M_PI * 1.5 * 0.001);
  EXPECT_NEAR(integ.alpha_v(), a_v, 1e-15);
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  const Eigen::Vector2d qdd(2.0, -1.0);
  integ.initialize(zero, zero);
  const int N = 500;
  for (int k = 0; k < N; ++k) integ.integrate(qdd, zero, zero);
  // qd_N = qdd dt (1 - g^N) / a_v, g = 1 - a_v (measured velocity 0).
  const double g = 1.0 - a_v, b = 1.0 - a_p;
  const Eigen::Vector2d qd_expected = qdd * cfg.dt * (1.0 - std::pow(g, N)) / a_v;
  EXPECT_LT((integ.qd_cmd() - qd_expected).norm(), 1e-12);
  // q_N = dt sum_{k=1..N} b^{N-k} qd_k
  //     = qdd dt^2 / a_v [ (1 - b^N)/(1 - b) - g (b^N - g^N)/(b - g) ].
  const double s =
      (1.0 - std::pow(b, N)) / (1.0 - b) - g * (std::pow(b, N) - std::pow(g, N)) / (b - g);
  const Eigen::Vector2d q_expected = qdd * cfg.dt * cfg.dt / a_v * s;
  EXPECT_LT((integ.q_cmd() - q_expected).norm(), 1e-12);
  // Steady state of the velocity: qdd dt / a_v (leak balances the integration).
  for (int k = 0; k < 20000; ++k) integ.integrate(qdd, zero, zero);
  EXPECT_LT((integ.qd_cmd() - qdd * cfg.dt / a_v).norm(), 1e-9);
}

TEST(JointIntegrator, NoLeakIsEulerAndPositionErrorIsClamped) {
  JointIntegratorConfig cfg;
  cfg.dt = 0.002;
  cfg.vel_cutoff_hz = 0.0;
  cfg.pos_cutoff_hz = 0.0;
  cfg.max_pos_err = 0.05;
  JointIntegrator integ(1, cfg);
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(1, 0.3), v0 = Eigen::VectorXd::Zero(1);
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(1, 4.0);
  integ.integrate(a, q0, v0);  // first call initializes at the measurement
  EXPECT_NEAR(integ.qd_cmd()(0), 4.0 * 0.002, 1e-15);
  EXPECT_NEAR(integ.q_cmd()(0), 0.3 + 4.0 * 0.002 * 0.002, 1e-15);
  for (int k = 0; k < 9; ++k) integ.integrate(a, q0, v0);
  EXPECT_NEAR(integ.qd_cmd()(0), 10 * 4.0 * 0.002, 1e-13);  // pure Euler: k a dt
  for (int k = 0; k < 1000; ++k) integ.integrate(a, q0, v0);
  EXPECT_NEAR(integ.q_cmd()(0), 0.3 + 0.05, 1e-15);  // clamped to q_meas + max_pos_err
}

TEST(JointIntegrator, JointLimitsClamp) {
  JointIntegratorConfig cfg;
  JointIntegrator integ(1, cfg, Eigen::VectorXd::Constant(1, -0.1),
                        Eigen::VectorXd::Constant(1, 0.1), Eigen::VectorXd::Constant(1, 0.5));
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(1, 0.09), v0 = Eigen::VectorXd::Zero(1);
  for (int k = 0; k < 200; ++k) integ.integrate(Eigen::VectorXd::Constant(1, 100.0), q0, v0);
  EXPECT_LE(integ.qd_cmd()(0), 0.5);
  EXPECT_LE(integ.q_cmd()(0), 0.1);
}

}  // namespace
}  // namespace rpc::wbc
