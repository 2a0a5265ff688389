// JointMotorMap round trips and conventions, and YAML loading with error messages naming the
// file and key path.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include "rpc/can/bridge_config_loader.hpp"
#include "rpc/can/joint_motor_map.hpp"

namespace rpc::can {
namespace {

TEST(JointMotorMap, RoundTripWithSignOffsetGear) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int dir : {1, -1}) {
    for (double gear : {1.0, 6.0, 9.33}) {
      MotorConfig c;
      c.direction = dir;
      c.gear_ratio = gear;
      c.offset = 0.37;
      const JointMotorMap m(c);
      for (int k = 0; k < 200; ++k) {
        const JointCommand j{u(rng), u(rng), u(rng), 10.0 * std::fabs(u(rng)), std::fabs(u(rng))};
        const JointCommand back = m.toJoint(m.toMotor(j));
        EXPECT_NEAR(back.q, j.q, 1e-12);
        EXPECT_NEAR(back.qd, j.qd, 1e-12);
        EXPECT_NEAR(back.tau_ff, j.tau_ff, 1e-12);
        EXPECT_NEAR(back.kp, j.kp, 1e-10);
        EXPECT_NEAR(back.kd, j.kd, 1e-12);
        const JointState s{u(rng), u(rng), u(rng)};
        double qm, qdm, tm;
        m.stateToMotor(s, qm, qdm, tm);
        const JointState sb = m.stateToJoint(qm, qdm, tm);
        EXPECT_NEAR(sb.q, s.q, 1e-12);
        EXPECT_NEAR(sb.qd, s.qd, 1e-12);
        EXPECT_NEAR(sb.tau, s.tau, 1e-12);
      }
    }
  }
}

TEST(JointMotorMap, ConventionValuesAndImpedanceEquivalence) {
  MotorConfig c;
  c.direction = -1;
  c.gear_ratio = 6.0;
  c.offset = 0.5;
  const JointMotorMap m(c);
  const MotorCommand mc = m.toMotor(JointCommand{0.2, 1.0, 12.0, 36.0, 3.6});
  EXPECT_NEAR(mc.p_des, -6.0 * 0.2 + 0.5, 1e-12);
  EXPECT_NEAR(mc.v_des, -6.0, 1e-12);
  EXPECT_NEAR(mc.t_ff, -2.0, 1e-12);
  EXPECT_NEAR(mc.kp, 1.0, 1e-12);
  EXPECT_NEAR(mc.kd, 0.1, 1e-12);
  // Joint torque produced by the motor-side impedance equals the joint-side impedance law.
  const double qj = 0.1, qdj = -0.4;
  double qm, qdm, unused;
  m.stateToMotor(JointState{qj, qdj, 0.0}, qm, qdm, unused);
  const double tau_m = mc.t_ff + mc.kp * (mc.p_des - qm) + mc.kd * (mc.v_des - qdm);
  const double tau_j = m.stateToJoint(qm, qdm, tau_m).tau;
  EXPECT_NEAR(tau_j, 12.0 + 36.0 * (0.2 - qj) + 3.6 * (1.0 - qdj), 1e-9);
}

const char* kGood = R"(
safety: {servo_dt: 0.001, max_missed_replies: 2, gain_ramp_time: 0.5}
buses:
  - {name: can0, reply_length: 6}
  - {name: can1}
motor_defaults:
  gear_ratio: 6.0
  ranges: {p: [-12.5, 12.5], v: [-65, 65], kp_max: 500, kd_max: 5, t: [-18, 18]}
motors:
  - {joint: hip, bus: can0, can_id: 1}
  - {joint: knee, bus: can0, can_id: 2, gear_ratio: 9.33, direction: -1, offset: 0.1,
     limits: {q: [-2.0, 0.1], qd: 25, tau: 28}}
  - {joint: elbow, bus: can1, can_id: 1, ranges: {p: [-95.5, 95.5], i: [-40, 40]}}
)";

TEST(BridgeConfig, ParsesDefaultsOverridesAndRanges) {
  const BridgeConfig c = parseBridgeConfig(rpc::config::Config::from_string(kGood, "arm.yaml"));
  ASSERT_EQ(c.motors.size(), 3u);
  EXPECT_EQ(c.buses[0].reply_length, 6);
  EXPECT_EQ(c.buses[1].reply_length, 8);
  EXPECT_EQ(c.safety.max_missed_replies, 2);
  EXPECT_DOUBLE_EQ(c.safety.gain_ramp_time, 0.5);
  EXPECT_DOUBLE_EQ(c.motors[0].gear_ratio, 6.0);
  EXPECT_DOUBLE_EQ(c.motors[1].gear_ratio, 9.33);
  EXPECT_EQ(c.motors[1].direction, -1);
  EXPECT_DOUBLE_EQ(c.motors[1].limits.q_min, -2.0);
  EXPECT_DOUBLE_EQ(c.motors[1].limits.tau_max, 28.0);
  EXPECT_DOUBLE_EQ(c.motors[0].ranges.v_max, 65.0);
  EXPECT_DOUBLE_EQ(c.motors[2].ranges.p_max, 95.5);
  EXPECT_DOUBLE_EQ(c.motors[2].ranges.i_max, 40.0);
  EXPECT_DOUBLE_EQ(c.motors[0].ranges.i_max, 18.0);  // i defaults to t
}

std::string errorOf(const std::string& yaml) {
  try {
    parseBridgeConfig(rpc::config::Config::from_string(yaml, "config/hw/arm.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BridgeConfig, ErrorsNameFileAndKeyPath) {
  const std::string buses = "buses: [{name: can0}]\n";
  const std::string m =
      "  - {joint: a, bus: can0, can_id: 1}\n  - {joint: b, bus: can0, can_id: 2}\n"
      "  - {joint: c, bus: can0, can_id: 3}\n";
  EXPECT_EQ(errorOf(buses + "motors:\n" + m + "  - {joint: d, bus: can0}\n"),
            "config/hw/arm.yaml: motors[3].can_id: missing");
  EXPECT_EQ(errorOf(buses + "motors:\n  - {joint: a, bus: can0, can_id: x}\n"),
            "config/hw/arm.yaml: motors[0].can_id: expected an integer, got 'x'");
  EXPECT_EQ(errorOf(buses + "motors:\n  - {joint: a, bus: can0, can_id: 200}\n"),
            "config/hw/arm.yaml: motors[0].can_id: must be in 1..127, got 200");
  EXPECT_EQ(errorOf(buses + "motors:\n  - {joint: a, bus: can9, can_id: 1}\n"),
            "config/hw/arm.yaml: motors[0].bus: unknown bus 'can9'");
  EXPECT_EQ(errorOf(buses + "motors:\n  - {joint: a, bus: can0, can_id: 1}\n"
                            "  - {joint: b, bus: can0, can_id: 1}\n"),
            "config/hw/arm.yaml: motors[1].can_id: duplicate id 1 on bus can0");
  EXPECT_EQ(
      errorOf(buses + "motors:\n  - {joint: a, bus: can0, can_id: 1, ranges: {p: [3, -3]}}\n"),
      "config/hw/arm.yaml: motors[0].ranges.p: min must be < max");
  EXPECT_EQ(errorOf(buses + "motors:\n  - {joint: a, bus: can0, can_id: 1, gear_ratio: 0}\n"),
            "config/hw/arm.yaml: motors[0].gear_ratio: must be > 0");
  EXPECT_EQ(errorOf(buses + "motors:\n  - {joint: a, bus: can0, can_id: 1, direction: 2}\n"),
            "config/hw/arm.yaml: motors[0].direction: must be 1 or -1");
  EXPECT_EQ(errorOf("motors: []\n"), "config/hw/arm.yaml: buses: missing");
  EXPECT_EQ(errorOf(buses + "motors: []\n"),
            "config/hw/arm.yaml: motors: expected a non-empty list");
  EXPECT_EQ(
      errorOf(
          "buses: [{name: can0, reply_length: 7}]\nmotors: [{joint: a, bus: can0, can_id: 1}]\n"),
      "config/hw/arm.yaml: buses[0].reply_length: must be 6 or 8");
  EXPECT_EQ(errorOf("safety: {servo_dt: -1}\n" + buses),
            "config/hw/arm.yaml: safety.servo_dt: must be > 0");
}

TEST(BridgeConfig, LoadFileAndMissingFile) {
  const std::string path = testing::TempDir() + "rpc_can_cfg.yaml";
  {
    std::ofstream f(path);
    f << kGood;
  }
  EXPECT_EQ(loadBridgeConfig(path).motors.size(), 3u);
  try {
    loadBridgeConfig("/nonexistent/hw.yaml");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/hw.yaml: cannot open file");
  }
}

}  // namespace
}  // namespace rpc::can
