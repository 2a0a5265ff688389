// The discretised SRBD (srbd.hpp) against an RK4 integration of the continuous nonlinear
// rigid-body dynamics, the contact cones against their closed-form definitions, and the gait
// tables.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rpc/mpc/contact_cone.hpp"
#include "rpc/mpc/gait_table.hpp"
#include "rpc/mpc/srbd.hpp"

namespace rpc::mpc {
namespace {

// Nonlinear SRBD: Rdot = [w]x R, d/dt(I_W w) = tau (I_W = R I_B R'), pddot = F/m + g.
struct Body {
  Eigen::Matrix3d R;
  Eigen::Vector3d p, w, v;
};

Body derivative(const Body& b, const Eigen::Matrix3d& I_B, double m, const Eigen::Vector3d& g,
                const Eigen::Vector3d& F, const Eigen::Vector3d& tau) {
  const Eigen::Matrix3d I_W = b.R * I_B * b.R.transpose();
  Body d;
  d.R = skew(b.w) * b.R;
  d.p = b.v;
  d.w = I_W.inverse() * (tau - b.w.cross(I_W * b.w));
  d.v = F / m + g;
  return d;
}

Body axpy(const Body& b, double h, const Body& d) {
  return Body{b.R + h * d.R, b.p + h * d.p, b.w + h * d.w, b.v + h * d.v};
}

Body rk4(const Body& b, double dt, int substeps, const Eigen::Matrix3d& I_B, double m,
         const Eigen::Vector3d& g, const Eigen::Vector3d& F, const Eigen::Vector3d& tau) {
  Body x = b;
  const double h = dt / substeps;
  for (int i = 0; i < substeps; ++i) {
    const Body k1 = derivative(x, I_B, m, g, F, tau);
    const Body k2 = derivative(axpy(x, 0.5 * h, k1), I_B, m, g, F, tau);
    const Body k3 = derivative(axpy(x, 0.5 * h, k2), I_B, m, g, F, tau);
    const Body k4 = derivative(axpy(x, h, k3), I_B, m, g, F, tau);
    x.R += h / 6.0 * (k1.R + 2.0 * k2.R + 2.0 * k3.R + k4.R);
    x.p += h / 6.0 * (k1.p + 2.0 * k2.p + 2.0 * k3.p + k4.p);
    x.w += h / 6.0 * (k1.w + 2.0 * k2.w + 2.0 * k3.w + k4.w);
    x.v += h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
  }
  return x;
}

struct StepError {
  double theta, omega, pos, vel;
};

// Deviation scale eps: roll, pitch, angular velocity and torque all proportional to eps;
// yaw, force and linear velocity of order one.
StepError one_step_error(double eps, double dt) {
  const double m = 8.6;
  const Eigen::Vector3d g(0, 0, -9.81);
  Eigen::Matrix3d I_B;
  I_B << 0.07, 0.002, -0.001, 0.002, 0.26, 0.003, -0.001, 0.003, 0.28;
  const double yaw = 0.7;
  const Eigen::Vector3d rpy(1.2 * eps, -0.8 * eps, yaw);
  const Eigen::Vector3d w(0.5 * eps, -0.3 * eps, 0.9 * eps), v(0.4, -0.2, 0.1);
  const Eigen::Vector3d F(3.0, -2.0, 90.0), tau(2.0 * eps, -1.0 * eps, 0.5 * eps);
  Vector12d x;
  x << rpy, Eigen::Vector3d(0.1, 0.2, 0.3), w, v;
  const Eigen::Matrix3d I_W = rotation_z(yaw) * I_B * rotation_z(yaw).transpose();
  DenseStep step;
  dense_step(dt, m, g, yaw, I_W, I_W, step);
  Vector6d wrench;
  wrench << F, tau;
  const Vector12d x1 = step.A * x + step.B * wrench + step.c;

  const Body b0{rotation_from_rpy(rpy), x.segment<3>(kPos), w, v};
  const Body b1 = rk4(b0, dt, 50, I_B, m, g, F, tau);
  return StepError{(rpy_from_rotation(b1.R) - x1.segment<3>(kTheta)).norm(),
                   (b1.w - x1.segment<3>(kOmega)).norm(), (b1.p - x1.segment<3>(kPos)).norm(),
                   (b1.v - x1.segment<3>(kVel)).norm()};
}

TEST(SrbdDiscretisation, MatchesRk4OfTheNonlinearDynamicsForSmallDeviations) {
  const double dt = 0.01;
  // Translation: exact for a constant force (ZOH).
  const StepError e2 = one_step_error(1e-2, dt);
  EXPECT_LE(e2.pos, 1e-12);
  EXPECT_LE(e2.vel, 1e-12);
  // Rotation: the linearisation error is second order in the deviation from level, zero
  // angular velocity: a 10x smaller deviation gives a ~100x smaller error.
  const StepError e3 = one_step_error(1e-3, dt);
  EXPECT_LE(e2.theta, 2e-6);
  EXPECT_LE(e2.omega, 2e-5);
  EXPECT_LE(e3.theta, 2e-8);
  EXPECT_LE(e3.omega, 2e-7);
  EXPECT_GT(e2.theta / e3.theta, 50.0);
  EXPECT_GT(e2.omega / e3.omega, 50.0);
}

TEST(SrbdDiscretisation, AngularMomentumIsConservedAcrossAnInertiaChange) {
  Eigen::Matrix3d I_k = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  Eigen::Matrix3d I_next = Eigen::Vector3d(1.5, 2.5, 4.0).asDiagonal();
  I_next(0, 1) = I_next(1, 0) = 0.2;
  RotationalStep s;
  rotational_step(0.03, 0.4, I_k, I_next, s);
  Eigen::Matrix<double, 6, 1> x;
  x << 0.0, 0.0, 0.4, 0.3, -0.2, 1.0;
  const Eigen::Matrix<double, 6, 1> x1 = s.A * x;  // no torque
  EXPECT_LE((I_next * x1.tail<3>() - I_k * x.tail<3>()).norm(), 1e-12);
  // A torque adds dt * tau to the momentum.
  const Eigen::Vector3d tau(1.0, -2.0, 0.5);
  const Eigen::Matrix<double, 6, 1> x2 = s.A * x + s.B * tau;
  EXPECT_LE((I_next * x2.tail<3>() - I_k * x.tail<3>() - 0.03 * tau).norm(), 1e-12);
}

TEST(SrbdDiscretisation, RpyRoundTrip) {
  const Eigen::Vector3d rpy(0.3, -0.4, 2.5);
  EXPECT_LE((rpy_from_rotation(rotation_from_rpy(rpy)) - rpy).norm(), 1e-12);
}

// Closed-form cone membership, written independently of the row generator.
bool in_point_cone(const ContactSpec& s, const Eigen::Vector3d& f, double tol) {
  return std::abs(f.x()) <= s.mu * f.z() + tol && std::abs(f.y()) <= s.mu * f.z() + tol &&
         f.z() <= s.fz_max + tol && f.z() >= s.fz_min - tol;
}

bool in_wrench_cone(const ContactSpec& s, const Vector6d& u, double tol) {
  const double X = s.half_length, Y = s.half_width, mu = s.mu;
  const Eigen::Vector3d f = u.head<3>(), m = u.tail<3>();
  if (!in_point_cone(s, f, tol)) return false;
  if (std::abs(m.x()) > Y * f.z() + tol || std::abs(m.y()) > X * f.z() + tol) return false;
  const double tau_min =
      -mu * (X + Y) * f.z() + std::abs(Y * f.x() - mu * m.x()) + std::abs(X * f.y() - mu * m.y());
  const double tau_max =
      mu * (X + Y) * f.z() - std::abs(Y * f.x() + mu * m.x()) - std::abs(X * f.y() + mu * m.y());
  return m.z() >= tau_min - tol && m.z() <= tau_max + tol;
}

TEST(ContactCone, RowsAgreeWithTheClosedFormCones) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (const ContactType type : {ContactType::Point, ContactType::Surface}) {
    for (const double fz_min : {0.0, 5.0}) {
      ContactSpec s;
      s.type = type;
      s.mu = 0.5;
      s.fz_min = fz_min;
      s.fz_max = 100.0;
      s.half_length = 0.08;
      s.half_width = 0.04;
      ConeMatrix A;
      ConeVector b;
      local_cone(s, A, b);
      int inside = 0;
      for (int trial = 0; trial < 20000; ++trial) {
        Vector6d u;
        u << 40 * U(rng), 40 * U(rng), 60 + 60 * U(rng), 4 * U(rng), 6 * U(rng), 3 * U(rng);
        if (type == ContactType::Point) u.tail<3>().setZero();
        const int d = s.dim(), r = s.num_rows();
        const bool rows_ok =
            ((A.topLeftCorner(r, d) * u.head(d)).array() >= b.head(r).array() - 1e-12).all();
        const bool closed = type == ContactType::Point ? in_point_cone(s, u.head<3>(), 1e-12)
                                                       : in_wrench_cone(s, u, 1e-12);
        EXPECT_EQ(rows_ok, closed) << u.transpose();
        inside += closed ? 1 : 0;
      }
      EXPECT_GT(inside, 500);  // both sides of the boundary are sampled
    }
  }
}

TEST(GaitTable, QuadrupedGaitsHaveTheirContactPatterns) {
  const double T = 0.3;
  const GaitTable trot = GaitTable::trot(T), bound = GaitTable::bound(T), walk = GaitTable::walk(T);
  const GaitTable stand = GaitTable::stand(4);
  for (double t = 0.0; t < 2.0; t += 0.0137) {
    EXPECT_EQ(trot.in_stance(0, t), trot.in_stance(3, t));  // fl with hr
    EXPECT_EQ(trot.in_stance(1, t), trot.in_stance(2, t));  // fr with hl
    EXPECT_NE(trot.in_stance(0, t), trot.in_stance(1, t));
    EXPECT_EQ(bound.in_stance(0, t), bound.in_stance(1, t));  // front pair
    EXPECT_EQ(bound.in_stance(2, t), bound.in_stance(3, t));  // hind pair
    EXPECT_NE(bound.in_stance(0, t), bound.in_stance(2, t));
    int walk_stance = 0;
    for (int f = 0; f < 4; ++f) {
      walk_stance += walk.in_stance(f, t) ? 1 : 0;
      EXPECT_TRUE(stand.in_stance(f, t));
    }
    EXPECT_EQ(walk_stance, 3);  // one foot in the air at a time
  }
  // Lateral-sequence walk: lift-offs hl, fl, hr, fr a quarter period apart.
  const int order[4] = {2, 0, 3, 1};
  for (int i = 0; i < 4; ++i) {
    const double t_lift = i * 0.25 * T;
    EXPECT_TRUE(walk.in_stance(order[i], t_lift - 1e-6));
    EXPECT_FALSE(walk.in_stance(order[i], t_lift + 1e-6));
  }
  EXPECT_NEAR(trot.time_to_touchdown(1, 0.01), 0.15 - 0.01, 1e-12);
  EXPECT_NEAR(trot.time_to_liftoff(0, 0.01), 0.15 - 0.01, 1e-12);
  EXPECT_NEAR(trot.progress(0, 0.075), 0.5, 1e-12);
  EXPECT_THROW(GaitTable::quadruped("gallop", T), std::invalid_argument);
}

TEST(GaitTable, BipedAlternatesSingleAndDoubleSupport) {
  const double t_ss = 0.4, t_ds = 0.1;
  const GaitTable g = GaitTable::biped_walk(t_ss, t_ds);
  const struct {
    double t;
    bool left, right;
  } expect[] = {{0.05, true, true}, {0.3, false, true}, {0.55, true, true},
                {0.8, true, false}, {1.05, true, true}, {1.3, false, true}};
  for (const auto& e : expect) {
    EXPECT_EQ(g.in_stance(0, e.t), e.left) << e.t;
    EXPECT_EQ(g.in_stance(1, e.t), e.right) << e.t;
  }
  EXPECT_NEAR(g.swing_duration(0), t_ss, 1e-12);
  EXPECT_NEAR(g.stance_duration(1), t_ss + 2 * t_ds, 1e-12);
  EXPECT_NEAR(g.next_touchdown(0, 0.2), t_ds + t_ss, 1e-12);
}

}  // namespace
}  // namespace rpc::mpc
