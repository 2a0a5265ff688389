// Closed loop on the floating-base humanoid with an independent rigid-contact
// simulation: both soles welded to the ground and the rolling knees coupled, the
// forward dynamics solve the KKT system
//   [ M  -C^T ] [qddot]   [ S_a^T tau_a - nle ]        C = [Jc_l; Jc_r; J_int]
//   [ C   0   ] [ mu  ] = [ -Cdot v           ]
// with the WBC's torques only (no joint PD), then semi-implicit Euler at 1 kHz.
// The CoM task follows a lateral sway of 3 cm amplitude at 0.5 Hz for 2 s; criteria: CoM
// tracking error < 5 mm after the first half second, the simulated contact
// wrenches equal the WBC's up to the soft-contact / delta_f mismatch (< 1 N) and
// are inside the WBC's own cones up to that mismatch. Uses only the torques, so it checks the whole
// chain (tasks -> QP -> torque projection) against physics.
#include <gtest/gtest.h>

#include <cmath>

#include "rpc/wbc/ihwbc.hpp"
#include "rpc/wbc/wbic.hpp"
#include "wbc_fixtures.hpp"

namespace rpc::wbc {
namespace {

struct SwayResult {
  double max_err = 1e9;             // CoM error after t = 0.5 s [m]
  double min_margin = -1e9;         // min cone margin of the simulated contact wrenches [N]
  double max_force_mismatch = 0.0;  // |F_sim - F_wbc| [N]
  bool solved = false;
};

template <class Wbc>
SwayResult sway() {
  auto rs = test::load_robot("humanoid", true);
  Eigen::VectorXd q = test::humanoid_standing_q(*rs);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(rs->nv());
  TCIContainer tci;
  test::build_humanoid_tci(*rs, tci);
  test::hold_current(tci, *rs, q, v);
  Wbc wbc(*rs, tci);
  Task& com = tci.task("com");
  const Eigen::Vector3d com0 = com.pos();
  const int nv = rs->nv(), nc = 14;
  const double dt = 0.001, A = 0.03, w = 2.0 * M_PI * 0.5;
  Eigen::MatrixXd K(nv + nc, nv + nc), C(nc, nv);
  Eigen::VectorXd rhs(nv + nc), Cdv(nc);
  SwayResult out;
  out.min_margin = 1e9;
  out.max_err = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * dt;
    // y = A (1 - cos wt): starts at rest.
    com.set_desired_pos(com0 + Eigen::Vector3d(0.0, A * (1.0 - std::cos(w * t)), 0.0));
    com.set_desired_vel(Eigen::Vector3d(0.0, A * w * std::sin(w * t), 0.0));
    com.set_desired_acc(Eigen::Vector3d(0.0, A * w * w * std::cos(w * t), 0.0));
    rs->update(q, v);
    tci.update_all(*rs, q, v);
    if (t > 0.5) out.max_err = std::max(out.max_err, com.pos_err().norm());
    if (!wbc.solve(*rs, tci, q, v)) return out;
    // Rigid-contact forward dynamics with the WBC torques.
    C << tci.contacts()[0]->jacobian(), tci.contacts()[1]->jacobian(),
        tci.internal_constraints()[0]->jacobian(), tci.internal_constraints()[1]->jacobian();
    Cdv << tci.contacts()[0]->jdot_v(), tci.contacts()[1]->jdot_v(), 0.0, 0.0;
    K.setZero();
    K.topLeftCorner(nv, nv) = rs->mass_matrix();
    K.topRightCorner(nv, nc) = -C.transpose();
    K.bottomLeftCorner(nc, nv) = C;
    rhs.head(nv) = -rs->nonlinear_effects();
    const Actuation& act = wbc.actuation();
    for (int i = 0; i < act.num_actuated(); ++i) rhs(act.actuated_v()[i]) += wbc.torques()(i);
    rhs.tail(nc) = -Cdv;
    const Eigen::VectorXd sol = K.partialPivLu().solve(rhs);
    for (int c = 0; c < 2; ++c) {
      // The simulated wrench differs from the WBC's (which is inside the cone) by the
      // model mismatch of the soft contact (IHWBC) or delta_f (WBIC): allow exactly
      // that, |U row| * |F_sim - F_wbc|.
      const Contact& ct = *tci.contacts()[c];
      const Eigen::VectorXd F = sol.segment(nv + 6 * c, 6);
      const double slack = ct.cone_matrix().rowwise().norm().maxCoeff() *
                           (F - wbc.reaction_forces().segment(6 * c, 6)).norm();
      out.min_margin =
          std::min(out.min_margin, (ct.cone_matrix() * F - ct.cone_lower()).minCoeff() + slack);
      out.max_force_mismatch =
          std::max(out.max_force_mismatch, (F - wbc.reaction_forces().segment(6 * c, 6)).norm());
    }
    v += dt * sol.head(nv);
    rpc::model::integrate(rs->model(), q, v, dt, q);
  }
  out.solved = true;
  return out;
}

TEST(ClosedLoopHumanoid, IhwbcSwaysCom) {
  const SwayResult r = sway<Ihwbc>();
  ASSERT_TRUE(r.solved);
  EXPECT_LT(r.max_err, 5e-3);
  EXPECT_GT(r.min_margin, -1e-9);
  EXPECT_LT(r.max_force_mismatch, 1.0);
}

TEST(ClosedLoopHumanoid, WbicSwaysCom) {
  const SwayResult r = sway<Wbic>();
  ASSERT_TRUE(r.solved);
  EXPECT_LT(r.max_err, 5e-3);
  EXPECT_GT(r.min_margin, -1e-9);
  EXPECT_LT(r.max_force_mismatch, 1.0);
}

}  // namespace
}  // namespace rpc::wbc
