// Real-time safety: a full controller tick (RobotSystem::update + TCI update +
// WBC solve) performs no heap allocation after construction and one warm-up tick,
// including contact-activity changes (fixed-size problems) and gain changes.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "rpc/wbc/ihwbc.hpp"
#include "rpc/wbc/wbic.hpp"
#include "wbc_fixtures.hpp"

namespace rpc::wbc {
namespace {

template <class Wbc>
void run_ticks(rpc::model::RobotSystem& rs, TCIContainer& tci, Wbc& wbc, const Eigen::VectorXd& q,
               Eigen::VectorXd& v, const char* second_contact) {
  std::size_t allocs = 0;
  bool ok = true;
  {
    rpc::test::AllocGuard guard;
    for (int k = 0; k < 20; ++k) {
      v(0) = 0.001 * k;  // a changing state
      if (k == 10) tci.contact(second_contact).set_active(false);
      if (k == 15) {
        tci.contact(second_contact).set_active(true);
        tci.contact(second_contact).set_max_normal_force(50.0);
        tci.task("com").set_kp(150.0);
        tci.task("com").set_weight(Eigen::Vector3d(10.0, 10.0, 20.0));
      }
      rs.update(q, v);
      tci.update_all(rs, q, v);
      ok = wbc.solve(rs, tci, q, v) && ok;
    }
    allocs = guard.count();
  }
  EXPECT_TRUE(ok);
  EXPECT_EQ(allocs, 0u);
}

/// Humanoid standing with the fixture's task set: a warm-up solve, then
/// run_ticks (20 guarded ticks). Wbc is Ihwbc or Wbic; args go to its constructor.
template <class Wbc, class... Config>
void humanoid_ticks(const Config&... config) {
  auto rs = test::load_robot("humanoid", true);
  Eigen::VectorXd q = test::humanoid_standing_q(*rs);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(rs->nv());
  TCIContainer tci;
  test::build_humanoid_tci(*rs, tci);
  test::hold_current(tci, *rs, q, v);
  Wbc wbc(*rs, tci, config...);
  rs->update(q, v);
  tci.update_all(*rs, q, v);
  ASSERT_TRUE(wbc.solve(*rs, tci, q, v));  // warm-up
  run_ticks(*rs, tci, wbc, q, v, "r_foot");
}

TEST(WbcNoAlloc, HumanoidIhwbc) {
  IhwbcConfig cfg;
  cfg.torque_limits = true;  // the full QP over [qddot; F]
  humanoid_ticks<Ihwbc>(cfg);
}

TEST(WbcNoAlloc, HumanoidIhwbcCondensed) {
  humanoid_ticks<Ihwbc>(IhwbcConfig());  // default: the QP condensed onto the forces
}

TEST(WbcNoAlloc, HumanoidWbic) { humanoid_ticks<Wbic>(); }

TEST(WbcNoAlloc, QuadrupedWbic) {
  auto rs = test::load_robot("quadruped", true);
  Eigen::VectorXd q = test::quadruped_standing_q(*rs);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(rs->nv());
  TCIContainer tci;
  test::build_quadruped_tci(*rs, tci);
  test::hold_current(tci, *rs, q, v);
  Wbic wbc(*rs, tci);
  rs->update(q, v);
  tci.update_all(*rs, q, v);
  ASSERT_TRUE(wbc.solve(*rs, tci, q, v));
  run_ticks(*rs, tci, wbc, q, v, "fr_foot");
}

}  // namespace
}  // namespace rpc::wbc
