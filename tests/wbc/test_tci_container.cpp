// TCIContainer bookkeeping and configuration-time errors of the WBC constructors.
#include <gtest/gtest.h>

#include "rpc/wbc/ihwbc.hpp"
#include "rpc/wbc/wbic.hpp"
#include "wbc_fixtures.hpp"

namespace rpc::wbc {
namespace {

TEST(TCIContainer, LookupSizesAndDuplicates) {
  auto rs = test::load_robot("humanoid", true);
  TCIContainer tci;
  test::build_humanoid_tci(*rs, tci);
  EXPECT_EQ(tci.tasks().size(), 8u);
  EXPECT_EQ(tci.total_contact_dim(), 12);
  EXPECT_EQ(tci.total_cone_rows(), 36);
  EXPECT_EQ(tci.total_internal_dim(), 2);
  EXPECT_EQ(&tci.task("torso_ori"), tci.find_task("torso_ori"));
  EXPECT_EQ(tci.find_task("nope"), nullptr);
  EXPECT_THROW(tci.task("nope"), std::out_of_range);
  EXPECT_THROW(tci.contact("nope"), std::out_of_range);
  EXPECT_THROW(tci.emplace_task<CoMTask>(*rs, "com"), std::invalid_argument);  // duplicate name
  EXPECT_THROW(tci.emplace_task<LinkPosTask>(*rs, "x", "no_such_frame"), std::runtime_error);
  EXPECT_THROW(tci.emplace_task<SelectedJointTask>(*rs, "y", std::vector<std::string>{"no_joint"}),
               std::runtime_error);
}

TEST(TCIContainer, PassiveJointsNeedInternalConstraints) {
  // The humanoid's passive proximal knees must be closed by rolling constraints,
  // otherwise no torque model exists: both WBCs refuse at construction.
  auto rs = test::load_robot("humanoid", true);
  TCIContainer tci;
  tci.emplace_task<CoMTask>(*rs, "com");
  tci.emplace_contact<SurfaceContact>(*rs, "l_foot", "l_foot_contact", 0.5, 0.08, 0.04, 800.0);
  EXPECT_THROW(Ihwbc(*rs, tci), std::invalid_argument);
  EXPECT_THROW(Wbic(*rs, tci), std::invalid_argument);
  tci.emplace_internal_constraint<RollingJointConstraint>(*rs, "l", "l_knee_proximal",
                                                          "l_knee_distal");
  tci.emplace_internal_constraint<RollingJointConstraint>(*rs, "r", "r_knee_proximal",
                                                          "r_knee_distal");
  EXPECT_NO_THROW(Ihwbc(*rs, tci));
}

TEST(TCIContainer, ActuationOrderAndPassiveJoints) {
  auto rs = test::load_robot("humanoid", true);
  const Actuation act(rs->model());
  EXPECT_EQ(act.num_floating(), 6);
  EXPECT_EQ(act.num_actuated(), 25);
  ASSERT_EQ(act.num_passive(), 2);
  EXPECT_EQ(act.passive_v()[0],
            rs->model().joints()[rs->model().joint_index("l_knee_proximal")].idx_v);
  for (int k = 1; k < act.num_actuated(); ++k)
    EXPECT_LT(act.actuated_v()[k - 1], act.actuated_v()[k]);
  auto arm = test::load_robot("arm", false);
  const Actuation arm_act(arm->model());
  EXPECT_EQ(arm_act.num_floating(), 0);
  EXPECT_EQ(arm_act.num_actuated(), arm->nv());
}

}  // namespace
}  // namespace rpc::wbc
