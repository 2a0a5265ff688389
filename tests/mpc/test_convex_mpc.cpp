// ConvexMpc against closed forms and against the uncondensed formulation (states and all
// contact forces as variables, dynamics as equalities, swing forces constrained to zero)
// solved by rpc::qp::QpSolver.
#include <gtest/gtest.h>

#include <cmath>

#include "mpc_fixtures.hpp"
#include "rpc/mpc/convex_mpc.hpp"
#include "rpc/mpc/gait_table.hpp"
#include "rpc/mpc/reference.hpp"
#include "rpc/qp/qp_solver.hpp"

namespace rpc::mpc {
namespace {

using rpc::qp::QpStatus;

// Places every contact at its standing position (world), x0 at rest at the standing height.
void standing_problem(const test::RobotFixture& f, const MpcConfig& cfg, MpcProblem& p,
                      double yaw = 0.0) {
  p.x0.setZero();
  p.x0.segment<3>(kPos) = f.com;
  p.x0(kTheta + 2) = yaw;
  const Eigen::Matrix3d Rz = rotation_z(yaw);
  for (int k = 0; k < cfg.horizon; ++k) {
    for (int c = 0; c < cfg.num_contacts(); ++c) {
      p.contact_pos.col(p.idx(k, c)) = f.com + Rz * (f.foot[static_cast<std::size_t>(c)] - f.com);
      p.contact_rot[static_cast<std::size_t>(p.idx(k, c))] = Rz;
      p.set_contact(k, c, true);
    }
  }
  fill_velocity_reference(VelocityCommand{}, f.com.z(), p);
  fill_fixed_inertia(cfg.body_inertia, p);
  fill_weight_sharing(cfg, p);
}

struct Uncondensed {
  QpStatus status;
  Eigen::VectorXd u;  // condensed layout (stance wrenches only)
  double objective;
};

// Independent formulation: z = [x_1 .. x_N, u_kc for every k, c], dense step matrices,
// swing wrenches pinned to zero by equalities, cone rows on the stance wrenches.
struct DenseFormulation {
  Eigen::MatrixXd G, CE, CI;
  Eigen::VectorXd g0, ce0, ci0;
  double constant = 0.0;  // J = 1/2 z'Gz + g0'z + constant
  std::vector<int> uoff;  // first variable of u_kc
  int eq = 0, in = 0;     // rows filled so far

  DenseFormulation(const MpcConfig& cfg, const MpcProblem& p) {
    const int N = cfg.horizon, nc = cfg.num_contacts();
    int nz = 12 * N, m_eq = 12 * N, m_in = 0;
    for (int k = 0; k < N; ++k) {
      for (int c = 0; c < nc; ++c) {
        const ContactSpec& s = cfg.contacts[static_cast<std::size_t>(c)];
        uoff.push_back(nz);
        nz += s.dim();
        (p.contact(k, c) ? m_in : m_eq) += p.contact(k, c) ? s.num_rows() : s.dim();
      }
    }
    G = Eigen::MatrixXd::Zero(nz, nz);
    CE = Eigen::MatrixXd::Zero(m_eq, nz);
    CI = Eigen::MatrixXd::Zero(m_in, nz);
    g0 = Eigen::VectorXd::Zero(nz);
    ce0 = Eigen::VectorXd::Zero(m_eq);
    ci0 = Eigen::VectorXd::Zero(m_in);
    eq = 12 * N;
    for (int k = 0; k < N; ++k) add_step(cfg, p, k);
  }

  void add_step(const MpcConfig& cfg, const MpcProblem& p, int k) {
    const Eigen::VectorXd q = p.state_weight.col(k);
    G.block(12 * k, 12 * k, 12, 12) = q.asDiagonal();
    g0.segment(12 * k, 12) = -q.cwiseProduct(p.x_ref.col(k));
    constant += 0.5 * p.x_ref.col(k).dot(q.cwiseProduct(p.x_ref.col(k)));
    DenseStep st;
    dense_step(cfg.dt, cfg.mass, cfg.gravity, p.yaw(k), p.inertia[static_cast<std::size_t>(k)],
               p.inertia[static_cast<std::size_t>(k + 1)], st);
    CE.block(12 * k, 12 * k, 12, 12).setIdentity();  // x_k+1 = A x_k + B w_k + c
    if (k > 0) {
      CE.block(12 * k, 12 * (k - 1), 12, 12) = -st.A;
      ce0.segment(12 * k, 12) = -st.c;
    } else {
      ce0.segment(0, 12) = -(st.A * p.x0 + st.c);
    }
    const Eigen::Vector3d p_com = k == 0 ? Eigen::Vector3d(p.x0.segment<3>(kPos))
                                         : Eigen::Vector3d(p.x_ref.col(k - 1).segment<3>(kPos));
    for (int c = 0; c < cfg.num_contacts(); ++c) {
      const int d = cfg.contacts[static_cast<std::size_t>(c)].dim();
      const int o = uoff[static_cast<std::size_t>(p.idx(k, c))];
      Eigen::Matrix<double, 6, 6> Gk = Eigen::Matrix<double, 6, 6>::Identity();
      Gk.block<3, 3>(3, 0) = skew(p.contact_pos.col(p.idx(k, c)) - p_com);
      CE.block(12 * k, o, 12, d) = -st.B * Gk.leftCols(d);
      G.block(o, o, d, d) = p.input_weight.col(p.idx(k, c)).head(d).asDiagonal();
      add_contact(cfg.contacts[static_cast<std::size_t>(c)], p, k, c, o);
    }
  }

  void add_contact(const ContactSpec& s, const MpcProblem& p, int k, int c, int o) {
    const int d = s.dim();
    if (!p.contact(k, c)) {
      CE.block(eq, o, d, d).setIdentity();
      eq += d;
      return;
    }
    const Eigen::VectorXd Rw = p.input_weight.col(p.idx(k, c)).head(d);
    const Eigen::VectorXd u_ref = p.input_ref.col(p.idx(k, c)).head(d);
    g0.segment(o, d) = -Rw.cwiseProduct(u_ref);
    constant += 0.5 * u_ref.dot(Rw.cwiseProduct(u_ref));
    ConeMatrix A;
    ConeVector b;
    local_cone(s, A, b);
    const Eigen::Matrix3d& R = p.contact_rot[static_cast<std::size_t>(p.idx(k, c))];
    for (int r = 0; r < s.num_rows(); ++r) {
      CI.block(in, o, 1, 3) = A.row(r).head<3>() * R.transpose();
      if (d == 6) CI.block(in, o + 3, 1, 3) = A.row(r).segment<3>(3) * R.transpose();
      ci0(in++) = -b(r);
    }
  }
};

Uncondensed solve_uncondensed(const MpcConfig& cfg, const MpcProblem& p, const CondensedMpcQp& qp) {
  const DenseFormulation f(cfg, p);
  rpc::qp::QpSolver solver(static_cast<int>(f.G.rows()), static_cast<int>(f.CE.rows()),
                           static_cast<int>(f.CI.rows()));
  const rpc::qp::QpResult& r = solver.solve(f.G, f.g0, f.CE, f.ce0, f.CI, f.ci0);
  Uncondensed out{r.status, Eigen::VectorXd::Zero(qp.num_variables()), r.objective + f.constant};
  for (int k = 0; k < cfg.horizon; ++k) {
    for (int c = 0; c < cfg.num_contacts(); ++c) {
      if (qp.offset(k, c) < 0) continue;
      const int d = cfg.contacts[static_cast<std::size_t>(c)].dim();
      out.u.segment(qp.offset(k, c), d) =
          r.x.segment(f.uoff[static_cast<std::size_t>(p.idx(k, c))], d);
    }
  }
  return out;
}

Eigen::VectorXd condensed_solution(const ConvexMpc& mpc) {
  const CondensedMpcQp& qp = mpc.qp();
  Eigen::VectorXd u(qp.num_variables());
  for (int k = 0; k < mpc.config().horizon; ++k) {
    for (int c = 0; c < mpc.config().num_contacts(); ++c) {
      if (qp.offset(k, c) < 0) continue;
      const int d = qp.contact(c).dim();
      u.segment(qp.offset(k, c), d) = mpc.solution().wrench_at(k, c).head(d);
    }
  }
  return u;
}

void expect_same_optimum(const MpcConfig& cfg, const MpcProblem& p, ConvexMpc& mpc,
                         const std::string& what) {
  const MpcSolution& s = mpc.update(p);
  ASSERT_TRUE(s.ok()) << what << ": " << s.message;
  const Uncondensed ref = solve_uncondensed(cfg, p, mpc.qp());
  ASSERT_EQ(ref.status, QpStatus::Optimal) << what;
  const Eigen::VectorXd u = condensed_solution(mpc);
  EXPECT_LE((u - ref.u).lpNorm<Eigen::Infinity>(), 1e-6 * (1.0 + ref.u.lpNorm<Eigen::Infinity>()))
      << what;
  EXPECT_NEAR(s.objective, ref.objective, 1e-6 * (1.0 + std::abs(ref.objective))) << what;
  // The predicted trajectory is the dense forward simulation of the solution.
  Vector12d x = p.x0;
  for (int k = 0; k < cfg.horizon; ++k) {
    DenseStep st;
    dense_step(cfg.dt, cfg.mass, cfg.gravity, p.yaw(k), p.inertia[static_cast<std::size_t>(k)],
               p.inertia[static_cast<std::size_t>(k + 1)], st);
    Vector6d w = Vector6d::Zero();
    const Eigen::Vector3d p_ref = k == 0 ? Eigen::Vector3d(p.x0.segment<3>(kPos))
                                         : Eigen::Vector3d(p.x_ref.col(k - 1).segment<3>(kPos));
    for (int c = 0; c < cfg.num_contacts(); ++c) {
      const Vector6d u_kc = s.wrench_at(k, c);
      w.head<3>() += u_kc.head<3>();
      w.tail<3>() +=
          (p.contact_pos.col(p.idx(k, c)) - p_ref).cross(u_kc.head<3>()) + u_kc.tail<3>();
    }
    x = st.A * x + st.B * w + st.c;
    EXPECT_LE((x - s.states.col(k + 1)).lpNorm<Eigen::Infinity>(), 1e-9) << what << " k=" << k;
  }
}

// Friction cone, normal bounds and (surface) CoP and yaw-friction limits, written out.
void expect_cones_hold(const MpcConfig& cfg, const MpcProblem& p, const MpcSolution& s) {
  const double tol = 1e-6;
  for (int k = 0; k < cfg.horizon; ++k) {
    for (int c = 0; c < cfg.num_contacts(); ++c) {
      const ContactSpec& spec = cfg.contacts[static_cast<std::size_t>(c)];
      const Eigen::Matrix3d Rt = p.contact_rot[static_cast<std::size_t>(p.idx(k, c))].transpose();
      const Eigen::Vector3d f = Rt * s.wrench_at(k, c).head<3>(),
                            m = Rt * s.wrench_at(k, c).tail<3>();
      if (!p.contact(k, c)) {
        EXPECT_EQ(s.wrench_at(k, c).norm(), 0.0);  // swing: exactly zero, not a variable
        continue;
      }
      EXPECT_LE(std::abs(f.x()), spec.mu * f.z() + tol);
      EXPECT_LE(std::abs(f.y()), spec.mu * f.z() + tol);
      EXPECT_LE(f.z(), spec.fz_max + tol);
      EXPECT_GE(f.z(), spec.fz_min - tol);
      if (spec.type != ContactType::Surface) continue;
      const double X = spec.half_length, Y = spec.half_width, mu = spec.mu;
      EXPECT_LE(std::abs(m.x()), Y * f.z() + tol);
      EXPECT_LE(std::abs(m.y()), X * f.z() + tol);
      EXPECT_GE(m.z(), -mu * (X + Y) * f.z() + std::abs(Y * f.x() - mu * m.x()) +
                           std::abs(X * f.y() - mu * m.y()) - tol);
      EXPECT_LE(m.z(), mu * (X + Y) * f.z() - std::abs(Y * f.x() + mu * m.x()) -
                           std::abs(X * f.y() + mu * m.y()) + tol);
    }
  }
}

class QuadrupedMpc : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg = test::quadruped_mpc_config(robot);
    mpc = std::make_unique<ConvexMpc>(cfg);
    problem = std::make_unique<MpcProblem>(cfg);
    standing_problem(robot, cfg, *problem);
  }
  test::RobotFixture robot = test::quadruped();
  MpcConfig cfg;
  std::unique_ptr<ConvexMpc> mpc;
  std::unique_ptr<MpcProblem> problem;
};

TEST_F(QuadrupedMpc, StandingForcesCarryTheWeightWithZeroNetMoment) {
  // At rest on the reference the optimum carries m g with zero moment about the CoM. The
  // applied first step is exact to round-off of the weights' trade-off (observed: 1e-3 N,
  // 6e-4 N m); the last steps of the horizon barely move the predicted states (dt^2 / 2m per
  // N) so the regularisation pulls them towards the equal split u_ref (0.6 N at k = N-1):
  // checked over the first half of the horizon only.
  const MpcSolution& s = mpc->update(*problem);
  ASSERT_TRUE(s.ok()) << s.message;
  const double mg = cfg.mass * 9.81;
  for (int k = 0; k < cfg.horizon / 2; ++k) {
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), tau = Eigen::Vector3d::Zero();
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d f = s.wrench_at(k, c).head<3>();
      F += f;
      tau += (problem->contact_pos.col(problem->idx(k, c)) - robot.com).cross(f);
      EXPECT_GT(f.z(), 0.2 * mg);
    }
    const double tol = k == 0 ? 1e-4 : 1e-3;
    EXPECT_NEAR(F.z(), mg, tol * mg) << "k=" << k;
    EXPECT_LE(F.head<2>().norm(), tol * mg) << "k=" << k;
    EXPECT_LE(tau.norm(), 2e-3) << "k=" << k;  // a CoP error of 25 um
    EXPECT_LE((s.states.col(k + 1) - problem->x0).lpNorm<Eigen::Infinity>(), 1e-4) << "k=" << k;
  }
}

TEST_F(QuadrupedMpc, TrotScheduleRemovesSwingForcesFromTheDecisionVector) {
  GaitTable::trot(0.3).fill_schedule(0.0, *problem);
  fill_weight_sharing(cfg, *problem);
  fill_velocity_reference(VelocityCommand{0.5, 0.0, 0.3}, robot.com.z(), *problem);
  const MpcSolution& s = mpc->update(*problem);
  ASSERT_TRUE(s.ok()) << s.message;
  int stance = 0;
  for (int k = 0; k < cfg.horizon; ++k) {
    for (int c = 0; c < 4; ++c) {
      if (problem->contact(k, c)) {
        ++stance;
        EXPECT_GT(s.wrench_at(k, c).z(), 1.0);
      } else {
        EXPECT_EQ(s.wrench_at(k, c).norm(), 0.0);
        EXPECT_EQ(mpc->qp().offset(k, c), -1);
      }
    }
  }
  EXPECT_EQ(stance, 20);  // 2 feet x 10 steps
  EXPECT_EQ(s.num_variables, 3 * stance);
  EXPECT_EQ(s.num_rows, 5 * stance);
  expect_cones_hold(cfg, *problem, s);
}

TEST_F(QuadrupedMpc, SameOptimumAsTheUncondensedQpWithActiveConstraints) {
  // Hard command, low friction and a low force limit: cones and bounds become active.
  cfg.contacts[0].mu = cfg.contacts[1].mu = 0.25;
  cfg.contacts[2].fz_max = 35.0;
  cfg.contacts[3].fz_min = 8.0;
  mpc = std::make_unique<ConvexMpc>(cfg);
  problem = std::make_unique<MpcProblem>(cfg);
  cfg.state_weight = cfg.state_weight.cwiseMax(0.05);  // the dense solver needs G > 0
  fill_default_weights(cfg, *problem);
  // Time-varying weights: every step and contact scaled differently.
  for (int k = 0; k < cfg.horizon; ++k) problem->state_weight.col(k) *= 0.5 + 0.1 * k;
  for (int i = 0; i < problem->input_weight.cols(); ++i)
    problem->input_weight.col(i) *= 1.0 + (i % 7);
  for (const char* gait : {"stand", "trot", "walk", "bound"}) {
    standing_problem(robot, cfg, *problem, 0.4);
    problem->x0.segment<3>(kVel) << 0.3, -0.2, 0.1;
    problem->x0.segment<3>(kOmega) << 0.2, -0.4, 0.5;
    problem->x0.segment<3>(kTheta) << 0.05, -0.04, 0.4;
    GaitTable::quadruped(gait, 0.3).fill_schedule(0.07, *problem);
    if (std::string(gait) != "walk") fill_weight_sharing(cfg, *problem);  // walk: u_ref = 0
    fill_velocity_reference(VelocityCommand{1.5, 0.3, 1.0}, robot.com.z() + 0.02, *problem);
    fill_fixed_inertia(cfg.body_inertia, *problem);
    expect_same_optimum(cfg, *problem, *mpc, gait);
    EXPECT_GT(mpc->solution().num_active, 0) << gait;
    expect_cones_hold(cfg, *problem, mpc->solution());
  }
}

TEST_F(QuadrupedMpc, WarmStartReducesIterationsAndKeepsTheSolution) {
  // Receding horizon, one call per step: x0 is the previous prediction of x_1 (plus a small
  // disturbance), so consecutive problems overlap by N - 1 steps as in a control loop.
  for (auto& c : cfg.contacts) c.mu = 0.3;  // more active rows
  MpcConfig cold_cfg = cfg;
  cold_cfg.warm_start = false;
  ConvexMpc warm(cfg), cold(cold_cfg);
  const GaitTable gait = GaitTable::trot(0.3);
  int warm_iters = 0, cold_iters = 0, warm_changes = 0, cold_changes = 0;
  for (int tick = 0; tick < 40; ++tick) {
    const double t = tick * cfg.dt;
    problem->time = t;
    gait.fill_schedule(t, *problem);
    fill_weight_sharing(cfg, *problem);
    fill_velocity_reference(VelocityCommand{1.2, 0.0, 0.5}, robot.com.z(), *problem);
    fill_fixed_inertia(cfg.body_inertia, *problem);
    const MpcSolution sw = warm.update(*problem);
    const MpcSolution& sc = cold.update(*problem);
    ASSERT_TRUE(sw.ok() && sc.ok());
    EXPECT_LE((sw.wrench - sc.wrench).lpNorm<Eigen::Infinity>(), 1e-7);
    if (tick > 0) {
      EXPECT_TRUE(sw.warm_started);
      warm_iters += sw.iterations;
      cold_iters += sc.iterations;
      warm_changes += sw.active_set_changes;
      cold_changes += sc.active_set_changes;
    }
    problem->x0 = sw.states.col(1);
    problem->x0(kVel) += 0.02 * std::sin(1.3 * tick);
  }
  EXPECT_LT(2 * warm_iters, cold_iters);
  EXPECT_LE(warm_changes, cold_changes);
  std::printf("warm start over 39 trot solves: passes %d (cold %d), changes %d (cold %d)\n",
              warm_iters, cold_iters, warm_changes, cold_changes);
}

TEST_F(QuadrupedMpc, NonFiniteInputIsReportedNotThrown) {
  problem->x0(kVel) = std::nan("");
  const MpcSolution& s = mpc->update(*problem);
  EXPECT_EQ(s.status, QpStatus::InvalidInput);
  EXPECT_EQ(s.wrench.norm(), 0.0);
  problem->x0(kVel) = 0.0;
  problem->inertia[3] = -Eigen::Matrix3d::Identity();
  EXPECT_EQ(mpc->update(*problem).status, QpStatus::InvalidInput);
}

TEST_F(QuadrupedMpc, FlightOverTheWholeHorizonIsBallistic) {
  for (int k = 0; k < cfg.horizon; ++k) {
    for (int c = 0; c < 4; ++c) problem->set_contact(k, c, false);
  }
  problem->x0.segment<3>(kVel) << 1.0, 0.0, 1.0;
  const MpcSolution& s = mpc->update(*problem);
  ASSERT_TRUE(s.ok());
  const double T = cfg.horizon * cfg.dt;
  EXPECT_NEAR(s.states(kVel + 2, cfg.horizon), 1.0 - 9.81 * T, 1e-12);
  EXPECT_NEAR(s.states(kPos, cfg.horizon), robot.com.x() + T, 1e-12);
}

TEST(HumanoidMpc, WrenchMpcMatchesTheUncondensedQpAndRespectsTheWrenchCone) {
  const test::RobotFixture robot = test::humanoid();
  MpcConfig cfg = test::humanoid_mpc_config(robot);
  cfg.contacts[0].mu = 0.3;
  ConvexMpc mpc(cfg);
  MpcProblem p(cfg);
  const GaitTable gait = GaitTable::biped_walk(0.3, 0.1);
  for (const double t0 : {0.0, 0.12, 0.33}) {
    standing_problem(robot, cfg, p, -0.3);
    p.x0.segment<3>(kVel) << 0.2, 0.3, 0.0;
    p.x0.segment<3>(kOmega) << 0.3, 0.2, -0.2;
    gait.fill_schedule(t0, p);
    fill_weight_sharing(cfg, p);
    fill_velocity_reference(VelocityCommand{0.6, 0.0, 0.8}, robot.com.z(), p);
    fill_fixed_inertia(cfg.body_inertia, p);
    expect_same_optimum(cfg, p, mpc, "biped t0=" + std::to_string(t0));
    expect_cones_hold(cfg, p, mpc.solution());
    EXPECT_GT(mpc.solution().num_active, 0);
    int single = 0;
    for (int k = 0; k < cfg.horizon; ++k) single += p.contact(k, 0) != p.contact(k, 1) ? 1 : 0;
    EXPECT_GT(single, 0);  // single support is in the horizon
  }
}

}  // namespace
}  // namespace rpc::mpc
