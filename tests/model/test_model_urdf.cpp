// URDF parsing, errors and sanity of the project's three robots.
//   * <mimic> -> JointCoupling (and its errors), fixed-child mass merged, massless
//     middle links, massless moving leaf / bad inertia / negative mass with the fix,
//     the fixed-base CoM convention, floating joint below the root, closed loop,
//     missing file, unknown lookup names: std::runtime_error naming the file and
//     the element;
//   * every <inertial>: positive mass, positive-definite inertia satisfying the
//     triangle inequality on the principal moments;
//   * masses, joint counts, limits, named frames; humanoid standing CoM height
//     and sole size.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "model_test_utils.hpp"
#include "rpc/model/centroidal.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/data.hpp"

namespace rpc::model::test {
namespace {

const char* kLinkA =
    R"(<link name="a"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>)";
const char* kLinkB =
    R"(<link name="b"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>)";

std::string write_temp(const std::string& name, const std::string& body) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<robot name=\"t\">" << body << "</robot>\n";
  return path;
}

/// Expects from_urdf to throw with a message containing every needle.
void expect_error(const std::string& path, const std::vector<std::string>& needles) {
  try {
    Model::from_urdf(path, BaseType::kFixed);
    FAIL() << "no exception for " << path;
  } catch (const std::runtime_error& e) {
    for (const auto& n : needles) {
      EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << e.what() << " lacks " << n;
    }
  }
}

const char* kLinkC =
    R"(<link name="c"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>)";
const char* kJ1 =
    R"(<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";

TEST(ModelUrdf, MimicBecomesACoupling) {
  const std::string path = write_temp(
      "mimic.urdf",
      std::string(kLinkA) + kLinkB + kLinkC + kJ1 +
          R"(<joint name="j2" type="continuous"><parent link="a"/><child link="c"/><axis xyz="0 1 0"/><limit effort="1" velocity="1"/><mimic joint="j1" multiplier="-2.5" offset="0.25"/></joint>)");
  const Model model = Model::from_urdf(path, BaseType::kFixed);
  ASSERT_EQ(model.couplings().size(), 1u);
  EXPECT_EQ(model.couplings()[0], JointCoupling("j2", "j1", -2.5, 0.25));
  EXPECT_EQ(model.nv(), 2);  // the slave stays a dof
  const Joint& j2 = model.joints()[model.joint_index("j2")];
  EXPECT_TRUE(std::isinf(j2.lower) && std::isinf(j2.upper)) << "continuous: no limits";
  // merge_couplings: the URDF's first, then new ones; a contradicting one throws.
  const auto merged = merge_couplings(model, {{"j2", "j1", -2.5, 0.25}});
  EXPECT_EQ(merged.size(), 1u);
  try {
    merge_couplings(model, {{"j2", "j1", 1.0, 0.0}});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("already coupled to 'j1' (ratio -2.5"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(merge_couplings(model, {{"j2", "nope"}}), std::runtime_error);
}

TEST(ModelUrdfErrors, MimicOfUnknownOrChainedJointNamesTheFix) {
  const std::string unknown = write_temp(
      "mimic_unknown.urdf",
      std::string(kLinkA) + kLinkB +
          R"(<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="jx"/></joint>)");
  expect_error(unknown, {unknown, "joint 'j1'", "<mimic joint=\"jx\">", "no such joint"});
  const std::string chained = write_temp(
      "mimic_chain.urdf",
      std::string(kLinkA) + kLinkB + kLinkC + R"(<link name="d"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>)" +
          kJ1 +
          R"(<joint name="j2" type="revolute"><parent link="a"/><child link="c"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j1" multiplier="2" offset="0.5"/></joint>
      <joint name="j3" type="revolute"><parent link="a"/><child link="d"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j2" multiplier="3" offset="1"/></joint>)");
  // j3 = 3 (2 j1 + 0.5) + 1 = 6 j1 + 2.5
  expect_error(chained, {chained, "joint 'j3'", "mimic 'j1' directly (multiplier 6, offset 2.5)"});
}

TEST(ModelUrdfErrors, MasslessMovingLeafGivesTheFix) {
  const std::string path = write_temp("noinertial.urdf", std::string(kLinkA) + R"(<link name="finger_left"/>
      <joint name="finger_joint" type="prismatic"><parent link="a"/><child link="finger_left"/><axis xyz="0 0 1"/><limit lower="0" upper="0.04" effort="1" velocity="1"/></joint>)");
  expect_error(path, {path, "link 'finger_left' (joint 'finger_joint', prismatic) has no <inertial>",
                      "give it a mass (e.g. <inertial><mass value=\"0.01\"/>", "or make its joint fixed"});
  const std::string zero = write_temp("zeromass.urdf", std::string(kLinkA) + R"(<link name="b"><inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>)" + kJ1);
  expect_error(zero, {zero, "link 'b' (joint 'j1', revolute) has zero mass", "make its joint fixed"});
}

TEST(ModelUrdf, FixedChildMassAndMasslessMiddleLinksAreMerged) {
  // Root 'a' without inertial, its mass in the fixed child 'am'; 'b' massless
  // between j1 and j2; 'c' has its mass in the fixed child 'cm' only.
  const std::string path = write_temp(
      "merge.urdf",
      R"(<link name="a"/><link name="am"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
      <joint name="aw" type="fixed"><parent link="a"/><child link="am"/><origin xyz="0 0 0.1"/></joint>
      <link name="b"/><link name="c"/><link name="cm"><inertial><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>)" +
          std::string(R"(<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="cw" type="fixed"><parent link="c"/><child link="cm"/><origin xyz="0.2 0 0"/></joint>)"));
  for (const BaseType base : {BaseType::kFloating, BaseType::kFixed}) {
    const Model model = Model::from_urdf(path, base);
    EXPECT_DOUBLE_EQ(model.total_mass(), 2.5);
    EXPECT_DOUBLE_EQ(model.bodies()[0].mass, 2.0);
    EXPECT_NEAR(model.bodies()[0].com_B.z(), 0.1, 1e-15);
    EXPECT_EQ(model.bodies()[model.body_index("b")].mass, 0.0);
    EXPECT_DOUBLE_EQ(model.bodies()[model.body_index("c")].mass, 0.5);
    EXPECT_NEAR(model.bodies()[model.body_index("c")].com_B.x(), 0.2, 1e-15);
  }
}

TEST(ModelUrdfErrors, BadInertiaNamesFileLinkAndValues) {
  const auto link = [](const std::string& mass, const std::string& inertia) {
    return R"(<link name="b"><inertial><mass value=")" + mass + R"("/><inertia )" + inertia +
           R"(/></inertial></link>)";
  };
  const std::string tri = write_temp(
      "triangle.urdf",
      std::string(kLinkA) + link("1", R"(ixx="1" iyy="1" izz="3" ixy="0" ixz="0" iyz="0")") + kJ1);
  expect_error(tri, {tri, "link 'b'", "triangle inequality", "ixx 1, iyy 1, izz 3",
                     "1 + 1 < 3", "MuJoCo refuses"});
  const std::string npd = write_temp(
      "notpd.urdf",
      std::string(kLinkA) + link("1", R"(ixx="0.1" iyy="0.1" izz="0.1" ixy="0.2" ixz="0" iyz="0")") + kJ1);
  expect_error(npd, {npd, "link 'b'", "not positive definite", "ixy 0.2"});
  const std::string neg = write_temp(
      "negmass.urdf",
      std::string(kLinkA) + link("-1", R"(ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0")") + kJ1);
  expect_error(neg, {neg, "link 'b'", "negative", "mass -1"});
  // A fixed child's bad inertia is found too (it is merged, not ignored).
  const std::string fixed_child = write_temp(
      "fixedbad.urdf", std::string(kLinkA) + link("1", R"(ixx="1" iyy="1" izz="3" ixy="0" ixz="0" iyz="0")") +
                           R"(<joint name="w" type="fixed"><parent link="a"/><child link="b"/></joint>)");
  expect_error(fixed_child, {fixed_child, "link 'b'", "triangle inequality"});
}

TEST(ModelUrdf, FixedBaseComIncludesTheWeldedRoot) {
  // Convention (model.hpp): com_W and J_com are those of the whole robot, the
  // welded root's mass included (its Jacobian columns do not exist: it never moves).
  const std::string path = write_temp(
      "fixedcom.urdf",
      R"(<link name="a"><inertial><origin xyz="0 0 1"/><mass value="3"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
      <link name="b"><inertial><origin xyz="1 0 0"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>)" +
          std::string(kJ1));
  const Model model = Model::from_urdf(path, BaseType::kFixed);
  Data data(model);
  Eigen::VectorXd q(1);
  q << 0.3;
  jacobian_center_of_mass(model, data, q);
  EXPECT_DOUBLE_EQ(data.mass, 4.0);
  const Eigen::Vector3d expected = (3.0 * Eigen::Vector3d(0, 0, 1) +
                                    1.0 * Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0)) /
                                   4.0;
  EXPECT_LT((data.com_W - expected).norm(), 1e-15);
  // d com / d q = (1/4) d(c_b)/dq
  EXPECT_LT((data.J_com.col(0) - Eigen::Vector3d(-std::sin(0.3), std::cos(0.3), 0) / 4.0).norm(),
            1e-15);
}

TEST(ModelUrdfErrors, FloatingJointBelowRootNamesTheJoint) {
  const std::string path = write_temp(
      "floating.urdf",
      std::string(kLinkA) + kLinkB +
          R"(<joint name="jf" type="floating"><parent link="a"/><child link="b"/></joint>)");
  expect_error(path, {path, "joint 'jf'", "floating"});
}

TEST(ModelUrdfErrors, ClosedLoopNamesTheLinkAndJoints) {
  const std::string path = write_temp(
      "loop.urdf",
      std::string(kLinkA) + kLinkB +
          R"(<link name="c"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
      <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="j2" type="revolute"><parent link="a"/><child link="c"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="j3" type="revolute"><parent link="c"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)");
  expect_error(path, {path, "link 'b'", "'j1'", "'j3'", "loop"});
}

TEST(ModelUrdfErrors, MissingFileNamesTheFile) {
  expect_error("/nonexistent/robot.urdf", {"/nonexistent/robot.urdf", "cannot open"});
}

TEST(ModelUrdfErrors, UnknownNamesAreReported) {
  const Model model = Model::from_urdf(robot_cases()[0].urdf, BaseType::kFloating);
  try {
    model.frame_index("l_foot_sole_typo");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("l_foot_sole_typo"), std::string::npos);
  }
  EXPECT_THROW(model.joint_index("nope"), std::runtime_error);
  EXPECT_THROW(model.body_index("nope"), std::runtime_error);
}

class RobotUrdf : public ::testing::TestWithParam<RobotCase> {};

TEST_P(RobotUrdf, InertiasArePhysicallyValid) {
  const auto urdf = urdf::parseURDFFile(GetParam().urdf);
  ASSERT_TRUE(urdf);
  int with_inertia = 0;
  for (const auto& [name, link] : urdf->links_) {
    if (!link->inertial) continue;
    ++with_inertia;
    const auto& in = *link->inertial;
    EXPECT_GT(in.mass, 0.0) << name;
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    EXPECT_GT(e.minCoeff(), 0.0) << name;
    EXPECT_GE(e[0] + e[1], e[2] * (1 - 1e-12)) << name << " violates the triangle inequality";
  }
  EXPECT_GT(with_inertia, 3);
}

TEST_P(RobotUrdf, JointsHaveLimitsAndFramesExist) {
  const Model model = Model::from_urdf(GetParam().urdf, GetParam().base);
  for (const Joint& j : model.joints()) {
    EXPECT_LT(j.lower, j.upper) << j.name;
    EXPECT_GT(j.velocity_limit, 0.0) << j.name;
    EXPECT_GE(j.effort_limit, 0.0) << j.name;
  }
  std::vector<std::string> frames;
  const std::string& n = GetParam().name;
  if (n == "humanoid") {
    EXPECT_EQ(model.joints().size(), 27u);
    EXPECT_NEAR(model.total_mass(), 40.0, 5.0);
    int passive = 0;
    for (const Joint& j : model.joints()) passive += j.effort_limit == 0.0 ? 1 : 0;
    EXPECT_EQ(passive, 2);
    EXPECT_EQ(model.joints()[model.joint_index("l_knee_proximal")].effort_limit, 0.0);
    EXPECT_EQ(model.joints()[model.joint_index("r_knee_proximal")].effort_limit, 0.0);
    frames = {
        "pelvis",         "imu", "torso", "l_foot_contact", "r_foot_contact", "l_hand_contact",
        "r_hand_contact", "head"};
  } else if (n == "quadruped") {
    EXPECT_EQ(model.joints().size(), 12u);
    EXPECT_GE(model.total_mass(), 8.0);
    EXPECT_LE(model.total_mass(), 10.0);
    EXPECT_NEAR(model.bodies()[0].mass, 3.3, 1e-12);
    frames = {"trunk", "imu", "fl_foot", "fr_foot", "hl_foot", "hr_foot"};
    EXPECT_EQ(model.joints()[model.joint_index("fl_knee")].effort_limit, 28.0);
  } else {
    EXPECT_EQ(model.joints().size(), 8u);
    EXPECT_EQ(model.joints().back().type, JointType::kPrismatic);
    frames = {"base_link", "ee", "hand", "finger"};
  }
  for (const auto& f : frames) EXPECT_NO_THROW(model.frame_index(f)) << f;
}

INSTANTIATE_TEST_SUITE_P(Robots, RobotUrdf, ::testing::ValuesIn(robot_cases()),
                         [](const auto& info) { return info.param.name; });

TEST(HumanoidStance, NominalStandingComHeightAndSoles) {
  const Model model = Model::from_urdf(robot_cases()[0].urdf, BaseType::kFloating);
  Data data(model);
  Eigen::VectorXd q = neutral_configuration(model);
  const double a = 0.5;  // knee bent 2a = 1 rad split over the rolling knee
  for (const char* s : {"l_", "r_"}) {
    const std::string p(s);
    q[model.joints()[model.joint_index(p + "hip_pitch")].idx_q] = -a;
    q[model.joints()[model.joint_index(p + "knee_proximal")].idx_q] = a;
    q[model.joints()[model.joint_index(p + "knee_distal")].idx_q] = a;
    q[model.joints()[model.joint_index(p + "ankle_pitch")].idx_q] = -a;
  }
  const Eigen::Vector3d com = center_of_mass(model, data, q);
  const SE3& sole_l = data.X_WF[model.frame_index("l_foot_contact")];
  const SE3& sole_r = data.X_WF[model.frame_index("r_foot_contact")];
  EXPECT_NEAR(sole_l.p.z(), sole_r.p.z(), 1e-12);
  EXPECT_TRUE(sole_l.R.isApprox(Eigen::Matrix3d::Identity(), 1e-12)) << "soles flat";
  const double height = com.z() - sole_l.p.z();
  EXPECT_GE(height, 0.60);
  EXPECT_LE(height, 0.72);
  EXPECT_LT(std::abs(com.x() - sole_l.p.x()), 0.08) << "CoM over the feet";
  // Sole box 0.16 x 0.08 m.
  const auto urdf = urdf::parseURDFFile(robot_cases()[0].urdf);
  for (const char* foot : {"l_foot", "r_foot"}) {
    const auto box = std::dynamic_pointer_cast<urdf::Box>(urdf->getLink(foot)->collision->geometry);
    ASSERT_TRUE(box) << foot;
    EXPECT_NEAR(box->dim.x, 0.16, 1e-12);
    EXPECT_NEAR(box->dim.y, 0.08, 1e-12);
  }
}

}  // namespace
}  // namespace rpc::model::test
