// WBIC against the straightforward recursion (wbic.hpp, steps 1-2), written here
// with dense products, M^-1 from a dense solve and eigen-decomposition
// pseudo-inverses (same thresholds), no shortcut: every task, both levels,
// N_i = N_{i-1} - J_pre^+ J_pre and N_i = N_{i-1} - Jbar_pre J_pre formed in full.
// Wbic's fast path (sparse products, skipped stance-foot tasks, projectors kept
// in other forms, tree-structured M^-1, ...) must give the same delta_q, qdot_cmd
// and qddot_cmd up to rounding.
#include <gtest/gtest.h>

#include <cmath>

#include "rpc/wbc/contact_stack.hpp"
#include "rpc/wbc/pseudo_inverse.hpp"
#include "rpc/wbc/wbic.hpp"
#include "wbc_fixtures.hpp"

namespace rpc::wbc {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Reference {
  VectorXd dq, qdot, qddot;
};

MatrixXd pinv(const MatrixXd& A) {
  PseudoInverse p(static_cast<int>(A.rows()), 1e-9, 1e-10, PseudoInverse::Method::kEigen);
  MatrixXd X = MatrixXd::Zero(A.rows(), A.cols());
  EXPECT_TRUE(p.compute(A, X));
  return X;
}

Reference reference_wbic(const rpc::model::RobotSystem& rs, const TCIContainer& tci) {
  const int nv = rs.nv();
  ContactStack cs(tci, nv);
  cs.assemble(tci);
  const int nc = cs.nf() + cs.ni();
  const MatrixXd I = MatrixXd::Identity(nv, nv);
  const MatrixXd Minv = rs.mass_matrix().llt().solve(I);
  Reference r{VectorXd::Zero(nv), VectorXd::Zero(nv), VectorXd::Zero(nv)};
  MatrixXd Nk = I, Nd = I;
  if (nc > 0) {
    MatrixXd Jc(nc, nv);
    Jc << cs.Jc_active, cs.J_int;
    VectorXd Jcdv(nc);
    Jcdv << cs.Jc_dot_v_active, cs.J_int_dot_v;
    const MatrixXd Jc_pinv = Jc.transpose() * pinv(Jc * Jc.transpose());
    Nk = I - Jc_pinv * Jc;
    const MatrixXd Jc_bar = Minv * Jc.transpose() * pinv(Jc * Minv * Jc.transpose());
    Nd = I - Jc_bar * Jc;
    r.qddot = -Jc_bar * Jcdv;
  }
  for (const auto& t : tci.tasks()) {
    if (!t->enabled()) continue;
    const MatrixXd& J = t->jacobian();
    MatrixXd Jp = J * Nk;
    const MatrixXd Jp_pinv = Jp.transpose() * pinv(Jp * Jp.transpose());
    r.dq += Jp_pinv * (t->pos_err() - J * r.dq);
    r.qdot += Jp_pinv * (t->desired_vel() - J * r.qdot);
    Nk -= Jp_pinv * Jp;
    Jp = J * Nd;
    const MatrixXd Jb = Minv * Jp.transpose() * pinv(Jp * Minv * Jp.transpose());
    r.qddot += Jb * (t->xddot_cmd() - t->jdot_v() - J * r.qddot);
    Nd -= Jb * Jp;
  }
  return r;
}

double rel_err(const VectorXd& a, const VectorXd& b) { return (a - b).norm() / (1.0 + b.norm()); }

/// Humanoid (or quadruped) at a moving state (joints off the standing posture, non-zero
/// velocities) with every task off its target, so that all three commands are non-trivial.
struct Case {
  std::unique_ptr<rpc::model::RobotSystem> rs;
  TCIContainer tci;
  VectorXd q, v;
};

Case make_case(const std::string& robot, double t) {
  Case c;
  c.rs = test::load_robot(robot, true);
  if (robot == "humanoid") {
    c.q = test::humanoid_standing_q(*c.rs);
    test::build_humanoid_tci(*c.rs, c.tci);
  } else {
    c.q = test::quadruped_standing_q(*c.rs);
    test::build_quadruped_tci(*c.rs, c.tci);
  }
  c.v = VectorXd::Zero(c.rs->nv());
  test::hold_current(c.tci, *c.rs, c.q, c.v);
  for (int i = 6; i < c.rs->nv(); ++i) {
    const double w = 6.0 + 0.1 * i;
    c.q(i + 1) += 0.05 * std::sin(w * t + i);
    c.v(i) = 0.3 * std::cos(w * t + 0.5 * i);
  }
  c.v.head(6) << 0.05, -0.02, 0.01, 0.1, -0.05, 0.02;
  int k = 0;
  for (const auto& task : c.tci.tasks()) {  // targets off the current state
    if (task->pos_dim() == task->dim()) {  // (orientation tasks: quaternion targets, kept)
      VectorXd pos = task->desired_pos();
      for (int i = 0; i < pos.size(); ++i) pos(i) += 0.01 * std::sin(1.0 + k++);
      task->set_desired_pos(pos);
    }
    VectorXd vel = VectorXd::Zero(task->dim());
    for (int i = 0; i < vel.size(); ++i) vel(i) = 0.1 * std::cos(2.0 + k++);
    task->set_desired_vel(vel);
  }
  c.rs->update(c.q, c.v);
  c.tci.update_all(*c.rs, c.q, c.v);
  return c;
}

void expect_same_as_reference(Case& c, int ticks) {
  Wbic wbc(*c.rs, c.tci);
  for (int k = 0; k < ticks; ++k) {  // the same solver object over several ticks
    c.q(8) += 1e-3;
    c.rs->update(c.q, c.v);
    c.tci.update_all(*c.rs, c.q, c.v);
    ASSERT_TRUE(wbc.solve(*c.rs, c.tci, c.q, c.v));
    const Reference r = reference_wbic(*c.rs, c.tci);
    ASSERT_GT(r.dq.norm(), 1e-4);
    ASSERT_GT(r.qdot.norm(), 1e-3);
    ASSERT_GT(r.qddot.norm(), 1e-2);
    EXPECT_LT(rel_err(wbc.delta_q(), r.dq), 1e-9) << "tick " << k;
    EXPECT_LT(rel_err(wbc.qdot_cmd(), r.qdot), 1e-9) << "tick " << k;
    EXPECT_LT(rel_err(wbc.qddot_cmd(), r.qddot), 1e-9) << "tick " << k;
  }
}

TEST(WbicReference, HumanoidDoubleSupport) {
  for (const double t : {0.0, 0.37, 1.1}) {
    Case c = make_case("humanoid", t);
    expect_same_as_reference(c, 3);
  }
}

TEST(WbicReference, HumanoidSingleSupportSwingFootTasksActive) {
  Case c = make_case("humanoid", 0.2);
  c.tci.contact("r_foot").set_active(false);
  expect_same_as_reference(c, 2);
}

TEST(WbicReference, HumanoidDisabledTasks) {
  Case c = make_case("humanoid", 0.5);
  c.tci.task("cam").set_enabled(false);
  c.tci.task("joint").set_enabled(false);  // the last enabled task is then the torso's
  expect_same_as_reference(c, 2);
}

TEST(WbicReference, QuadrupedThreeFeet) {
  for (const bool three : {false, true}) {
    Case c = make_case("quadruped", 0.3);
    if (three) c.tci.contact("hr_foot").set_active(false);
    expect_same_as_reference(c, 2);
  }
}

}  // namespace
}  // namespace rpc::wbc
