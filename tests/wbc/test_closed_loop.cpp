// Closed loop on the fixed-base arm: the WBC torques, applied through the model's
// forward dynamics (qddot = M^-1 (tau - nle), semi-implicit Euler at 1 kHz),
// bring the end effector to a target 10 cm away. Criterion from issue 5: within 5 mm
// after 3 s. Independent of the WBC internals: only the torques are used.
#include <gtest/gtest.h>

#include "rpc/wbc/ihwbc.hpp"
#include "rpc/wbc/wbic.hpp"
#include "wbc_fixtures.hpp"

namespace rpc::wbc {
namespace {

template <class Wbc>
double reach() {
  auto rs = test::load_robot("arm", false);
  Eigen::VectorXd q(rs->nq());
  q << 0.1, -0.3, 0.2, -1.5, 0.1, 1.2, 0.3, 0.02;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(rs->nv());
  TCIContainer tci;
  auto& ee = tci.emplace_task<LinkPosTask>(*rs, "ee_pos", "ee");
  ee.set_kp(100.0);
  ee.set_kd(20.0);
  ee.set_weight(100.0);
  auto& joint = tci.emplace_task<JointTask>(*rs, "joint");
  joint.set_kp(10.0);
  joint.set_kd(5.0);
  joint.set_weight(0.01);
  test::hold_current(tci, *rs, q, v);
  const Eigen::Vector3d target = ee.pos() + Eigen::Vector3d(0.06, -0.05, 0.06);
  ee.set_desired_pos(target);
  Wbc wbc(*rs, tci);
  const double dt = 0.001;
  for (int k = 0; k < 3000; ++k) {
    rs->update(q, v);
    tci.update_all(*rs, q, v);
    if (!wbc.solve(*rs, tci, q, v)) return 1e9;
    const Eigen::VectorXd qdd =
        rs->mass_matrix().ldlt().solve(wbc.torques() - rs->nonlinear_effects());
    v += dt * qdd;
    q += dt * v;
  }
  rs->update(q, v);
  tci.update_all(*rs, q, v);
  return (ee.pos() - target).norm();
}

TEST(ClosedLoopArm, IhwbcReachesTarget) { EXPECT_LT(reach<Ihwbc>(), 5e-3); }
TEST(ClosedLoopArm, WbicReachesTarget) { EXPECT_LT(reach<Wbic>(), 5e-3); }

}  // namespace
}  // namespace rpc::wbc
