// The robot files: each loads against its URDF; every mistake names file and key.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "rpc/robot/robot_description.hpp"

namespace {

using rpc::robot::load_robot;

TEST(RobotDescription, TheThreeRobotsLoad) {
  const auto h = load_robot("humanoid");
  EXPECT_EQ(h.num_joints(), 27);
  EXPECT_EQ(h.num_feet(), 2);
  EXPECT_EQ(h.feet[0].frame, "l_foot_contact");
  EXPECT_EQ(h.couplings.size(), 2u);
  const int prox = h.model->joint_index("l_knee_proximal");
  EXPECT_DOUBLE_EQ(h.nominal_q[prox], 0.35) << "a coupled joint follows its master in the posture";
  EXPECT_DOUBLE_EQ(h.com_height, 0.69);
  EXPECT_NEAR(h.gravity(), 9.81, 1e-12);
  EXPECT_NEAR(h.omega(), std::sqrt(9.81 / 0.69), 1e-12);
  const auto q = load_robot("quadruped");
  EXPECT_EQ(q.num_feet(), 4);
  EXPECT_EQ(q.feet[2].type, rpc::robot::FootType::kPoint);
  EXPECT_DOUBLE_EQ(q.feet[2].ground_height, 0.02);
  const auto a = load_robot("arm");
  EXPECT_FALSE(a.floating_base);
  EXPECT_EQ(a.num_feet(), 0);
}

std::string error_of(const std::string& yaml) {
  const std::string dir = std::string(RPC_SOURCE_DIR) + "/config/robots/humanoid/";
  const std::string path = dir + "robot_test_tmp.yaml";
  {
    std::ofstream f(path);
    f << yaml;
  }
  std::string what = "no error";
  try {
    load_robot(path);
  } catch (const std::exception& e) {
    what = e.what();
  }
  std::remove(path.c_str());
  const auto at = what.find("robot_test_tmp.yaml");
  return at == std::string::npos ? what : what.substr(at);
}

const std::string kBase =
    "name: h\nurdf: humanoid.urdf\nbase: floating\nservo_dt: 0.001\nimu_frame: imu\ncom_height: 0.69\n";
const std::string kFeet = "feet:\n  - {name: l, frame: l_foot_contact, type: surface, half_length: 0.08, half_width: 0.04}\n";

TEST(RobotDescription, ErrorsNameFileAndKey) {
  EXPECT_EQ(error_of(kBase + kFeet), "no error");
  EXPECT_EQ(error_of(kBase), "robot_test_tmp.yaml: feet: a floating-base robot needs its feet");
  EXPECT_NE(error_of(kBase + "feet:\n  - {name: l, frame: nope, type: point}\n")
                .find("robot_test_tmp.yaml: feet[0].frame: "),
            std::string::npos);
  EXPECT_EQ(error_of(kBase + kFeet + "couplings:\n  - {joint: l_hip_pitch, master: l_knee_distal}\n"),
            "robot_test_tmp.yaml: couplings[0].joint: 'l_hip_pitch' has an effort limit in the URDF: a coupled "
            "(driven) joint is passive (effort 0)");
  EXPECT_NE(error_of(kBase + kFeet + "nominal_posture: {no_such_joint: 1}\n")
                .find("robot_test_tmp.yaml: nominal_posture.no_such_joint: "),
            std::string::npos);
  EXPECT_EQ(error_of(kBase + kFeet + "joint_limits:\n  l_knee_distal: {q: [-5, 5]}\n").substr(0, 61),
            "robot_test_tmp.yaml: joint_limits.l_knee_distal.q: wider than");
  EXPECT_NE(error_of(kBase + kFeet + "colour: red\n").find("robot_test_tmp.yaml: colour: unknown key"), std::string::npos);
  EXPECT_NE(error_of("name: h\nurdf: missing.urdf\nbase: floating\nservo_dt: 0.001\nimu_frame: imu\n")
                .find("robot_test_tmp.yaml: urdf: "),
            std::string::npos);
}

}  // namespace
