// hw_bridge configuration and joint layout: the shipped configs load and cover every actuated joint
// of their URDF in rpc::model order (= sim_bridge's order); broken configs fail with file + key.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <regex>

#include "rpc/can/can_error.hpp"
#include "rpc/hw_bridge/emulator_config.hpp"
#include "rpc/hw_bridge/hw_config.hpp"
#include "rpc/hw_bridge/joint_layout.hpp"
#include "rpc/hw_bridge/transports.hpp"
#include "rpc/model/model.hpp"
#include "rpc/config/config.hpp"
#include "rpc/sim/mujoco_backend.hpp"

namespace {

using namespace rpc::hw_bridge;

rpc::model::Model model_of(const HwBridgeConfig& c) {
  return rpc::model::Model::from_urdf(
      c.urdf, c.floating_base ? rpc::model::BaseType::kFloating : rpc::model::BaseType::kFixed);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Writes `text` to a temp file and tries to load it as a hw config + layout; returns the error.
std::string load_error(const std::string& text) {
  const std::string path = testing::TempDir() + "/hw_cfg_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << text;
  try {
    const HwBridgeConfig c = load_hw_config(path);
    build_joint_layout(model_of(c), c.can, c.coupled, c.file);
  } catch (const rpc::config::ConfigError& e) {
    std::remove(path.c_str());
    return e.what();
  }
  std::remove(path.c_str());
  return "";
}

}  // namespace

TEST(HwBridgeConfig, ShippedConfigsMatchTheirUrdf) {
  for (const std::string robot : {"arm", "humanoid"}) {
    const HwBridgeConfig c = load_hw_config("config/hw/" + robot + ".yaml");
    const auto model = model_of(c);
    const JointLayout L = build_joint_layout(model, c.can, c.coupled, c.file);
    ASSERT_EQ(L.num_joints(), static_cast<int>(model.joints().size()));
    EXPECT_EQ(L.joint_of_motor.size(), c.can.motors.size());
    for (int j = 0; j < L.num_joints(); ++j) {
      EXPECT_EQ(L.joint_names[static_cast<std::size_t>(j)],
                model.joints()[static_cast<std::size_t>(j)].name);
    }
    // the emulator config points at this bridge config and the sim config of the same robot
    const EmulatorConfig e = load_emulator_config("config/hw/" + robot + "_emulator.yaml");
    EXPECT_EQ(e.bridge.urdf, c.urdf);
    EXPECT_EQ(e.bridge.can.motors.size(), c.can.motors.size());
    // at least one reversed motor and one non-unit gear prove the mapping in the full-stack runs
    bool reversed = false, geared = false;
    for (const auto& m : c.can.motors) {
      reversed = reversed || m.direction == -1;
      geared = geared || m.gear_ratio != 1.0;
    }
    EXPECT_TRUE(reversed && geared) << robot;
  }
}

TEST(HwBridgeConfig, JointOrderIsSimBridgeOrder) {
  const HwBridgeConfig c = load_hw_config("config/hw/humanoid.yaml");
  const JointLayout L = build_joint_layout(model_of(c), c.can, c.coupled, c.file);
  rpc::sim::SimRobotSpec spec;
  spec.urdf_path = c.urdf;
  spec.floating_base = true;
  spec.foot_frames = {"l_foot_contact", "r_foot_contact"};
  spec.coupled = c.coupled;
  rpc::sim::MujocoBackend sim(spec);
  EXPECT_EQ(sim.joint_names(), L.joint_names);
  // passive rolling-knee joints are no motors; they read their driver
  for (const auto& cp : c.coupled) {
    const auto it = std::find(L.joint_names.begin(), L.joint_names.end(), cp.slave);
    ASSERT_NE(it, L.joint_names.end());
    const auto j = static_cast<std::size_t>(it - L.joint_names.begin());
    EXPECT_EQ(L.motor_of_joint[j], -1);
    EXPECT_EQ(L.joint_names[static_cast<std::size_t>(L.driver_of_joint[j])], cp.master);
    EXPECT_EQ(L.coupling_ratio[j], cp.ratio);
  }
}

TEST(HwBridgeConfig, BrokenConfigsNameFileAndKey) {
  const std::string arm = slurp("config/hw/arm.yaml");
  ASSERT_FALSE(arm.empty());
  EXPECT_EQ(load_error(arm), "");
  // an actuated joint without a motor
  const std::string no_j3 =
      std::regex_replace(arm, std::regex(R"(  - \{joint: joint3[^\n]*\n)"), "");
  EXPECT_NE(load_error(no_j3).find("actuated joint 'joint3' has no motor"), std::string::npos)
      << load_error(no_j3);
  // a typo at the top level
  const std::string typo = std::regex_replace(arm, std::regex("startup_timeout: 5.0"), "startup_timout: 5.0");
  EXPECT_NE(load_error(typo).find("startup_timout: unknown key"), std::string::npos) << load_error(typo);
  // robot facts live in the robot file
  const std::string fact = std::regex_replace(arm, std::regex("robot: arm\n"), "robot: arm\nurdf: x.urdf\n");
  EXPECT_NE(load_error(fact).find("urdf: unknown key"), std::string::npos) << load_error(fact);
  const std::string servo = std::regex_replace(arm, std::regex("  max_missed_replies: 3"), "  servo_dt: 0.002\n  max_missed_replies: 3");
  EXPECT_NE(load_error(servo).find("safety.servo_dt: the servo period is the robot file's"), std::string::npos)
      << load_error(servo);
  // hardware limits beyond the URDF
  const std::string over =
      std::regex_replace(arm, std::regex("qd: 3.9, tau: 12\\}\\}\n  - \\{joint: joint7"),
                         "qd: 3.9, tau: 13}}\n  - {joint: joint7");
  EXPECT_NE(load_error(over).find("motors[5].limits.tau"), std::string::npos) << load_error(over);
  // a wrong transport
  const std::string tr = std::regex_replace(arm, std::regex("transport: udp"), "transport: serial");
  EXPECT_NE(load_error(tr).find("transport: expected udp or socketcan"), std::string::npos)
      << load_error(tr);
  // CAN-layer errors keep their file + key path
  const std::string dup = std::regex_replace(arm, std::regex("can_id: 3,"), "can_id: 2,");
  EXPECT_NE(load_error(dup).find("motors[2].can_id: duplicate id 2"), std::string::npos)
      << load_error(dup);
}

// transport: socketcan opens one CanSocket per bus; a missing interface (or, on this host, a kernel
// without SocketCAN) fails at start-up with the interface named, before any motor is touched.
TEST(HwBridgeConfig, SocketCanTransportFailsClearlyWithoutTheInterface) {
  HwBridgeConfig c = load_hw_config("config/hw/arm.yaml");
  c.transport.kind = TransportKind::kSocketCan;
  c.transport.interfaces = {"rpcnocan9"};
  try {
    make_transports(c, Side::kBridge);
    FAIL() << "expected CanError";
  } catch (const rpc::can::CanError& e) {
    EXPECT_NE(std::string(e.what()).find("rpcnocan9"), std::string::npos) << e.what();
  }
  // udp: one transport per bus, bridge and motor ends on port_base + 2 i (+ 1)
  HwBridgeConfig h = load_hw_config("config/hw/humanoid.yaml");
  h.transport.udp_port_base = 30000 + 2 * (static_cast<int>(::getpid()) % 10000);
  const auto bridge = make_transports(h, Side::kBridge);
  const auto motors = make_transports(h, Side::kMotors);
  ASSERT_EQ(bridge.size(), 8u);
  can_frame f{};
  f.can_id = 5;
  f.len = 8;
  ASSERT_TRUE(bridge[3]->send(f));
  can_frame g{};
  ASSERT_TRUE(motors[3]->receive(g, 200000)) << "bus 3 bridge end -> bus 3 motor end";
  EXPECT_EQ(g.can_id, 5u);
  EXPECT_FALSE(motors[2]->receive(g, 0)) << "buses are separate";
}
