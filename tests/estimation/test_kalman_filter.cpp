// KalmanFilter and KfEstimator against closed-form 1-D cases.
//  * One predict + update step of the constant-velocity model, worked by hand in
//    scalar arithmetic.
//  * Steady-state gain of the constant-velocity model with position measurements
//    (white acceleration sigma_a, measurement sigma_r): the discrete Riccati
//    equation has the closed-form solution of Kalata (1984), tracking index
//    lambda = sigma_a dt^2 / sigma_r:
//      alpha = -(l^2 + 8 l - (l + 4) sqrt(l^2 + 8 l)) / 8
//      beta  =  (l^2 + 4 l - l sqrt(l^2 + 8 l)) / 4,     K = [alpha, beta / dt]
//  * KfEstimator on synthetic leg measurements: base moving at constant velocity over
//    fixed feet is tracked; predict/update allocate nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "alloc_counter.hpp"
#include "rpc/estimation/contact_detector.hpp"
#include "rpc/estimation/kalman_filter.hpp"
#include "rpc/estimation/kf_estimator.hpp"

namespace re = rpc::estimation;

namespace {

// Constant-velocity model matrices for the generic filter.
void cv_model(double dt, double sa, re::KfMatrix& A, re::KfVector& b, re::KfMatrix& Q) {
  A.setIdentity(2, 2);
  A(0, 1) = dt;
  b.setZero(2);
  Q.resize(2, 2);
  Q << sa * sa * dt * dt * dt * dt / 4, sa * sa * dt * dt * dt / 2, sa * sa * dt * dt * dt / 2,
      sa * sa * dt * dt;
}

}  // namespace

TEST(KalmanFilter, OneStepMatchesHandComputation) {
  const double dt = 0.1, sa = 1.0, r = 0.04, y = 1.3;
  re::KalmanFilter kf(2);
  re::KfVector x0(2);
  x0 << 1.0, 2.0;
  re::KfMatrix P0 = re::KfMatrix::Zero(2, 2);
  P0(0, 0) = 0.5;
  P0(1, 1) = 0.25;
  kf.reset(x0, P0);
  re::KfMatrix A, Q;
  re::KfVector b;
  cv_model(dt, sa, A, b, Q);
  kf.predict(A, b, Q);
  // By hand: x- = (1 + 0.1*2, 2) = (1.2, 2)
  //   P- = A P A^T + Q: p00 = 0.5 + 0.01*0.25 + 0.0001/4, p01 = 0.1*0.25 + 0.001/2, p11 = 0.25 +
  //   0.01
  const double p00 = 0.5 + 0.0025 + 0.000025, p01 = 0.025 + 0.0005, p11 = 0.26;
  EXPECT_NEAR(kf.x()[0], 1.2, 1e-15);
  EXPECT_NEAR(kf.x()[1], 2.0, 1e-15);
  EXPECT_NEAR(kf.P()(0, 0), p00, 1e-15);
  EXPECT_NEAR(kf.P()(0, 1), p01, 1e-15);
  EXPECT_NEAR(kf.P()(1, 1), p11, 1e-15);
  re::KfObsMatrix H(1, 2);
  H << 1.0, 0.0;
  re::KfMeasVector yv(1);
  yv << y;
  re::KfMeasMatrix R(1, 1);
  R << r;
  ASSERT_TRUE(kf.update(H, yv, R));
  const double s = p00 + r, k0 = p00 / s, k1 = p01 / s, innov = y - 1.2;
  EXPECT_NEAR(kf.gain()(0, 0), k0, 1e-14);
  EXPECT_NEAR(kf.gain()(1, 0), k1, 1e-14);
  EXPECT_NEAR(kf.x()[0], 1.2 + k0 * innov, 1e-14);
  EXPECT_NEAR(kf.x()[1], 2.0 + k1 * innov, 1e-14);
  // P+ = (I - K H) P-  (the Joseph form equals it for the optimal gain)
  EXPECT_NEAR(kf.P()(0, 0), (1 - k0) * p00, 1e-14);
  EXPECT_NEAR(kf.P()(0, 1), (1 - k0) * p01, 1e-14);
  EXPECT_NEAR(kf.P()(1, 1), p11 - k1 * p01, 1e-14);
}

TEST(KalmanFilter, SteadyStateGainMatchesClosedFormRiccatiSolution) {
  for (const double sa : {0.5, 2.0, 20.0}) {
    const double dt = 0.001, sr = 0.01;
    re::KalmanFilter kf(2);
    kf.reset(re::KfVector::Zero(2), re::KfMatrix::Identity(2, 2));
    re::KfMatrix A, Q;
    re::KfVector b;
    cv_model(dt, sa, A, b, Q);
    re::KfObsMatrix H(1, 2);
    H << 1.0, 0.0;
    re::KfMeasVector y = re::KfMeasVector::Zero(1);
    re::KfMeasMatrix R(1, 1);
    R << sr * sr;
    for (int k = 0; k < 60000; ++k) {
      kf.predict(A, b, Q);
      ASSERT_TRUE(kf.update(H, y, R));
    }
    const double l = sa * dt * dt / sr;
    const double root = std::sqrt(l * l + 8 * l);
    const double alpha = -(l * l + 8 * l - (l + 4) * root) / 8;
    const double beta = (l * l + 4 * l - l * root) / 4;
    EXPECT_NEAR(kf.gain()(0, 0), alpha, 1e-6 * alpha) << "sigma_a " << sa;
    EXPECT_NEAR(kf.gain()(1, 0), beta / dt, 1e-6 * beta / dt) << "sigma_a " << sa;
  }
}

TEST(KalmanFilter, PredictAndUpdateDoNotAllocate) {
  re::KalmanFilter kf(re::kMaxStates);
  re::KfMatrix A = re::KfMatrix::Identity(re::kMaxStates, re::kMaxStates);
  re::KfMatrix Q = 1e-3 * re::KfMatrix::Identity(re::kMaxStates, re::kMaxStates);
  re::KfVector b = re::KfVector::Zero(re::kMaxStates);
  re::KfObsMatrix H = re::KfObsMatrix::Zero(re::kMaxMeasurements, re::kMaxStates);
  for (int i = 0; i < re::kMaxStates; ++i) H(i, i) = 1.0;
  re::KfMeasVector y = re::KfMeasVector::Ones(re::kMaxMeasurements);
  re::KfMeasMatrix R =
      1e-2 * re::KfMeasMatrix::Identity(re::kMaxMeasurements, re::kMaxMeasurements);
  rpc::test::AllocGuard g;
  for (int k = 0; k < 10; ++k) {
    kf.predict(A, b, Q);
    kf.update(H, y, R);
  }
  EXPECT_EQ(g.count(), 0u);
}

TEST(KfEstimator, TracksConstantVelocityOverFixedFeet) {
  re::EstimatorConfig cfg;
  cfg.foot_frames = {"a", "b"};
  re::KfEstimator est(cfg, 2);
  re::ContactDetector contacts(2, 50.0, 20.0);
  const double f[2] = {200.0, 200.0};
  contacts.update(f);
  const Eigen::Vector3d foot[2] = {{0.1, 0.1, 0.0}, {0.1, -0.1, 0.0}};
  const Eigen::Vector3d v(0.1, -0.05, 0.02);
  Eigen::Vector3d p(0.0, 0.0, 0.8);
  re::LegMeasurement m;
  m.num_feet = 2;
  const double dt = 0.001;
  for (int k = 0; k < 2000; ++k) {
    for (int i = 0; i < 2; ++i) {
      m.r_W[static_cast<std::size_t>(i)] = foot[i] - p;
      m.rdot_W[static_cast<std::size_t>(i)] = -v;
    }
    est.update(m, contacts, dt);
    p += v * dt;
  }
  const Eigen::Vector3d p_last = p - v * dt;
  EXPECT_LT((est.velocity() - v).norm(), 1e-3);
  EXPECT_LT((est.position() - p_last).norm(), 1e-3);
  EXPECT_LT((est.foot_position(0) - foot[0]).norm(), 1e-3);
}

// The per-axis KfEstimator equals the full (6 + 3 nf)-state filter of the header's
// equations, built here with the generic KalmanFilter, on random measurements with
// feet touching down and lifting off.
TEST(KfEstimator, PerAxisFilterEqualsFull3dFilter) {
  re::EstimatorConfig cfg;
  cfg.foot_frames = {"a", "b", "c"};
  const int nf = 3, n = 6 + 3 * nf, nm = 6 * nf;
  re::KfEstimator est(cfg, nf);
  re::ContactDetector contacts(nf, 50.0, 20.0);
  re::LegMeasurement m;
  m.num_feet = nf;
  std::srand(3);
  auto rnd = [] { return 2.0 * std::rand() / RAND_MAX - 1.0; };
  for (int i = 0; i < nf; ++i) {
    m.r_W[static_cast<std::size_t>(i)] = Eigen::Vector3d(0.2 * rnd(), 0.2 * rnd(), -0.8);
  }
  double f[3] = {100, 100, 100};
  contacts.update(f);
  est.update(m, contacts, 0.001);  // initialisation
  const re::KfConfig& k = cfg.kf;
  re::KalmanFilter full(n);
  {
    re::KfVector x0 = re::KfVector::Zero(n);
    for (int a = 0; a < 3; ++a) {
      x0[a] = est.position()[a];
      for (int i = 0; i < nf; ++i) x0[6 + 3 * i + a] = est.foot_position(i)[a];
    }
    re::KfMatrix P0 = k.init_pos_std * k.init_pos_std * re::KfMatrix::Identity(n, n);
    P0.diagonal().segment<3>(3).setConstant(k.init_vel_std * k.init_vel_std);
    full.reset(x0, P0);
  }
  const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
  for (int step = 0; step < 500; ++step) {
    const double dt = 0.001 * (1.0 + 0.5 * rnd());
    for (int i = 0; i < nf; ++i) {
      f[i] = (step / 50 + i) % 3 == 0 ? 5.0 : 150.0;  // feet lift off and touch down
      m.r_W[static_cast<std::size_t>(i)] += 0.001 * Eigen::Vector3d(rnd(), rnd(), rnd());
      m.rdot_W[static_cast<std::size_t>(i)] = 0.1 * Eigen::Vector3d(rnd(), rnd(), rnd());
    }
    m.accel_W = Eigen::Vector3d(rnd(), rnd(), rnd());
    contacts.update(f);
    est.update(m, contacts, dt);
    re::KfMatrix A = re::KfMatrix::Identity(n, n), Q = re::KfMatrix::Zero(n, n);
    A.block<3, 3>(0, 3) = dt * I3;
    re::KfVector b = re::KfVector::Zero(n);
    b.head<3>() = 0.5 * dt * dt * m.accel_W;
    b.segment<3>(3) = dt * m.accel_W;
    const double sa2 = k.accel_std * k.accel_std;
    Q.block<3, 3>(0, 0) = sa2 * std::pow(dt, 4) / 4 * I3;
    Q.block<3, 3>(0, 3) = Q.block<3, 3>(3, 0) = sa2 * std::pow(dt, 3) / 2 * I3;
    Q.block<3, 3>(3, 3) = sa2 * dt * dt * I3;
    re::KfObsMatrix H = re::KfObsMatrix::Zero(nm, n);
    re::KfMeasVector y(nm);
    re::KfMeasMatrix R = re::KfMeasMatrix::Zero(nm, nm);
    for (int i = 0; i < nf; ++i) {
      const double s = contacts.contact(i) ? k.foot_stance_std : k.foot_swing_std;
      const double fac = contacts.contact(i) ? 1.0 : k.swing_meas_factor;
      Q.block<3, 3>(6 + 3 * i, 6 + 3 * i) = s * s * dt * I3;
      H.block<3, 3>(3 * i, 0) = -I3;
      H.block<3, 3>(3 * i, 6 + 3 * i) = I3;
      H.block<3, 3>(3 * nf + 3 * i, 3) = I3;
      y.segment<3>(3 * i) = m.r_W[static_cast<std::size_t>(i)];
      y.segment<3>(3 * nf + 3 * i) = -m.rdot_W[static_cast<std::size_t>(i)];
      R.block<3, 3>(3 * i, 3 * i) = std::pow(fac * k.kin_pos_std, 2) * I3;
      R.block<3, 3>(3 * nf + 3 * i, 3 * nf + 3 * i) = std::pow(fac * k.kin_vel_std, 2) * I3;
    }
    full.predict(A, b, Q);
    ASSERT_TRUE(full.update(H, y, R));
  }
  EXPECT_LT((est.position() - full.x().head<3>()).norm(), 1e-9);
  EXPECT_LT((est.velocity() - full.x().segment<3>(3)).norm(), 1e-9);
  for (int i = 0; i < nf; ++i)
    EXPECT_LT((est.foot_position(i) - full.x().segment<3>(6 + 3 * i)).norm(), 1e-9);
  EXPECT_NEAR(est.axis_filter(1).P()(1, 1), full.P()(4, 4), 1e-12);
}
