// LimbIk (lib/model/limb_ik.hpp) against forward kinematics: the humanoid's legs (6 independent
// joints, the rolling knee's proximal joint coupled 1:1 to the distal one) and the quadruped's
// (3 joints, a point foot: position reachable, orientation not). Closed-form oracle: FK of
// the returned joints reproduces the target pose; couplings and limits hold; a warm start along
// a smooth plan converges in one or two steps; solve() allocates nothing.
#include <gtest/gtest.h>

#include <random>

#include "alloc_counter.hpp"
#include "model_test_utils.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/limb_ik.hpp"

namespace rpc::model::test {
namespace {

const std::vector<JointCoupling> kKnees{{"l_knee_proximal", "l_knee_distal"}, {"r_knee_proximal", "r_knee_distal"}};

Model humanoid() { return Model::from_urdf(robot_cases()[0].urdf, BaseType::kFloating); }

double& joint(const Model& m, Eigen::VectorXd& joints, const std::string& name) {
  return joints[m.joints()[static_cast<std::size_t>(m.joint_index(name))].idx_q - 7];
}

// The standing humanoid's joints (knees bent 0.35 rad).
Eigen::VectorXd standing(const Model& m) {
  Eigen::VectorXd j = neutral_configuration(m).tail(m.nq() - 7);
  for (const char* side : {"l_", "r_"}) {
    const std::string s(side);
    joint(m, j, s + "hip_pitch") = -0.35;
    joint(m, j, s + "knee_proximal") = 0.35;
    joint(m, j, s + "knee_distal") = 0.35;
    joint(m, j, s + "ankle_pitch") = -0.35;
  }
  return j;
}

// Frame pose in the base frame (base at the origin, level).
SE3 frame_in_base(const Model& m, const Eigen::VectorXd& joints, const std::string& frame) {
  Eigen::VectorXd q = neutral_configuration(m);
  q.tail(m.nq() - 7) = joints;
  Data d(m);
  forward_kinematics(m, d, q);
  return d.X_WF[static_cast<std::size_t>(m.frame_index(frame))];
}

TEST(LimbIk, FindsTheLegJointsOfAFootPoseWithTheKneeCouplingHeld) {
  const Model m = humanoid();
  LimbIk ik(m, "l_foot_contact", kKnees);
  EXPECT_EQ(ik.joints().size(), 6u) << "hip yaw/roll/pitch, knee distal, ankle pitch/roll (proximal coupled)";
  const Eigen::VectorXd q0 = standing(m);
  // A target from a known configuration (the foot forward, up and turned: a swing pose).
  Eigen::VectorXd truth = q0;
  joint(m, truth, "l_hip_pitch") = -0.75;
  joint(m, truth, "l_knee_distal") = joint(m, truth, "l_knee_proximal") = 0.7;
  joint(m, truth, "l_ankle_pitch") = -0.2;
  joint(m, truth, "l_hip_yaw") = 0.15;
  joint(m, truth, "l_hip_roll") = 0.05;
  const SE3 X = frame_in_base(m, truth, "l_foot_contact");
  Eigen::VectorXd j = q0;
  const double err = ik.solve(j, X.R, X.p, 30, 1e-10);
  const SE3 Y = frame_in_base(m, j, "l_foot_contact");
  std::printf("IK from standing to a swing pose: |e| %.2e, position error %.2e m\n", err, (Y.p - X.p).norm());
  EXPECT_LT((Y.p - X.p).norm(), 1e-8);
  EXPECT_LT(Eigen::AngleAxisd(Eigen::Matrix3d(Y.R * X.R.transpose())).angle(), 1e-8);
  EXPECT_DOUBLE_EQ(joint(m, j, "l_knee_proximal"), joint(m, j, "l_knee_distal")) << "the coupling";
  EXPECT_NEAR(joint(m, j, "l_knee_distal"), 0.7, 1e-6) << "6 joints, 6-D target: the configuration is unique nearby";
  for (const char* other : {"r_hip_pitch", "r_knee_distal", "l_shoulder_roll", "neck_pitch"}) {
    EXPECT_EQ(joint(m, j, other), joint(m, const_cast<Eigen::VectorXd&>(q0), other)) << other << " is not in the limb";
  }
}

TEST(LimbIk, AWarmStartAlongASwingConvergesInTwoStepsAndDoesNotAllocate) {
  const Model m = humanoid();
  LimbIk ik(m, "r_foot_contact", kKnees);
  const Eigen::VectorXd q0 = standing(m);
  const SE3 X0 = frame_in_base(m, q0, "r_foot_contact");
  // A 0.3 m/s swing relative to the hip, sampled every 0.05 s (12 samples: from 0.15 m behind to
  // 0.15 m ahead, 5 cm apex), each sample warm-started from the previous one.
  const auto target = [&](double s) {
    return Eigen::Vector3d(X0.p + Eigen::Vector3d(-0.15 + 0.3 * s, 0.0, 0.05 * std::sin(M_PI * s)));
  };
  Eigen::VectorXd j = q0;
  ik.solve(j, X0.R, target(0.0), 30);
  double worst = 0.0;
  std::size_t allocations = 0;
  for (int k = 1; k <= 12; ++k) {
    const Eigen::Vector3d p = target(k / 12.0);
    rpc::test::AllocGuard guard;
    ik.solve(j, X0.R, p, 2);
    allocations += guard.count();
    worst = std::max(worst, (frame_in_base(m, j, "r_foot_contact").p - p).norm());
  }
  std::printf("warm-started swing, 2 steps per 0.05 s sample: worst foot position error %.2e m\n", worst);
  // 1 mm of an 8 kg leg at 0.3 m from the CoM changes I_zz by ~2 m r dr = 0.005 kg m^2: < 1 %.
  EXPECT_LT(worst, 1e-3);
  EXPECT_EQ(allocations, 0u);
}

TEST(LimbIk, JointLimitsHoldForAnUnreachableTarget) {
  const Model m = humanoid();
  LimbIk ik(m, "l_foot_contact", kKnees);
  Eigen::VectorXd j = standing(m);
  const SE3 X = frame_in_base(m, j, "l_foot_contact");
  ik.solve(j, X.R, X.p + Eigen::Vector3d(0.0, 0.0, -1.0), 50);  // 1 m below the sole: out of reach
  for (const int i : ik.joints()) {
    const Joint& jt = m.joints()[static_cast<std::size_t>(i)];
    EXPECT_GE(j[jt.idx_q - 7], jt.lower - 1e-12) << jt.name;
    EXPECT_LE(j[jt.idx_q - 7], jt.upper + 1e-12) << jt.name;
  }
  EXPECT_TRUE(j.allFinite());
}

TEST(LimbIk, APointFootReachesItsPositionWithThreeJoints) {
  const Model m = Model::from_urdf(robot_cases()[1].urdf, BaseType::kFloating);
  LimbIk ik(m, "fl_foot", {}, /*position_only=*/true);
  ASSERT_EQ(ik.joints().size(), 3u);
  Eigen::VectorXd j = neutral_configuration(m).tail(m.nq() - 7);  // standing: hip 0.8, knee -1.6
  j[m.joints()[static_cast<std::size_t>(m.joint_index("fl_hip_flex"))].idx_q - 7] = 0.8;
  j[m.joints()[static_cast<std::size_t>(m.joint_index("fl_knee"))].idx_q - 7] = -1.6;
  Eigen::VectorXd truth = j;
  for (const int i : ik.joints()) truth[m.joints()[static_cast<std::size_t>(i)].idx_q - 7] += 0.3;  // inside the limits
  const SE3 X = frame_in_base(m, truth, "fl_foot");
  ik.solve(j, Eigen::Matrix3d::Identity(), X.p, 30, 1e-12);
  EXPECT_LT((frame_in_base(m, j, "fl_foot").p - X.p).norm(), 1e-9);
}

TEST(LimbIk, RefusesWhatIsNotALimb) {
  const Model m = humanoid();
  EXPECT_THROW(LimbIk(m, "no_such_frame", kKnees), std::invalid_argument);
  EXPECT_THROW(LimbIk(m, "l_foot_contact", {{"l_knee_proximal", "r_knee_distal"}}), std::invalid_argument)
      << "a coupling that leaves the limb";
  const Model arm = Model::from_urdf(robot_cases()[2].urdf, BaseType::kFixed);
  EXPECT_THROW(LimbIk(arm, "ee", {}), std::invalid_argument) << "no floating base";
}

}  // namespace
}  // namespace rpc::model::test
