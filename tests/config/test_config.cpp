// Config errors: every class of mistake gives "<file>: <key path>: <what>".
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "rpc/config/config.hpp"

using rpc::config::Config;
using rpc::config::ConfigError;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

const char* kYaml = R"(
servo_dt: 0.001
name: humanoid
use_kf: true
tasks:
  com:
    kp: [40, 40, 50]
    weight: 10
  torso:
    kp: fast
processes:
  - name: a
  - name: b
    args: [1, 2]
)";

}  // namespace

TEST(Config, TypedGettersAndDefaults) {
  const Config c = Config::from_string(kYaml, "test.yaml");
  EXPECT_DOUBLE_EQ(c.get<double>("servo_dt"), 0.001);
  EXPECT_EQ(c.get<std::string>("name"), "humanoid");
  EXPECT_TRUE(c.get<bool>("use_kf"));
  EXPECT_EQ(c.get_or<int>("num_steps", 4), 4);
  const auto kp = c.child("tasks.com").get_eigen("kp", 3);
  EXPECT_DOUBLE_EQ(kp[2], 50.0);
  EXPECT_EQ(c.child("tasks").get_eigen("com.weight", 3, true), Eigen::Vector3d::Constant(10));
  const auto procs = c.list("processes");
  ASSERT_EQ(procs.size(), 2u);
  EXPECT_EQ(procs[1].get<std::string>("name"), "b");
  EXPECT_EQ(procs[1].path(), "processes[1]");
}

TEST(Config, MissingKeyNamesFileAndPath) {
  const Config c = Config::from_string(kYaml, "robot.yaml");
  EXPECT_EQ(error_of([&] { c.get<double>("tasks.com.kd"); }), "robot.yaml: tasks.com.kd: missing");
  EXPECT_EQ(error_of([&] { c.child("tasks").child("foot"); }), "robot.yaml: tasks.foot: missing");
  EXPECT_EQ(error_of([&] { c.list("processes")[0].get<std::string>("exec"); }),
            "robot.yaml: processes[0].exec: missing");
}

TEST(Config, WrongTypeNamesExpectedAndActual) {
  const Config c = Config::from_string(kYaml, "robot.yaml");
  EXPECT_EQ(error_of([&] { c.get<double>("tasks.torso.kp"); }),
            "robot.yaml: tasks.torso.kp: expected a number, got 'fast'");
  EXPECT_EQ(error_of([&] { c.get<int>("servo_dt"); }),
            "robot.yaml: servo_dt: expected an integer, got '0.001'");
  EXPECT_EQ(error_of([&] { c.get<double>("tasks.com.kp"); }),
            "robot.yaml: tasks.com.kp: expected a number, got a list");
  EXPECT_EQ(error_of([&] { c.child("name"); }), "robot.yaml: name: expected a map, got 'humanoid'");
  EXPECT_EQ(error_of([&] { c.get<bool>("name"); }),
            "robot.yaml: name: expected true or false, got 'humanoid'");
}

TEST(Config, WrongVectorSize) {
  const Config c = Config::from_string(kYaml, "robot.yaml");
  EXPECT_EQ(error_of([&] { c.get_eigen("tasks.com.kp", 2); }),
            "robot.yaml: tasks.com.kp: expected 2 values, got 3");
  EXPECT_EQ(error_of([&] { Config::from_string("v: [1, x]", "v.yaml").get_vector<double>("v"); }),
            "v.yaml: v[1]: expected a number, got 'x'");
}

TEST(Config, UnknownKeyIsATypo) {
  const Config c = Config::from_string("kp: 1\nkdd: 2\n", "gains.yaml");
  EXPECT_EQ(error_of([&] { c.check_keys({"kp", "kd"}); }),
            "gains.yaml: kdd: unknown key (allowed: kp, kd)");
}

TEST(Config, MalformedFileNamesLine) {
  const std::string path = testing::TempDir() + "/malformed.yaml";
  {
    std::ofstream f(path);
    f << "a: 1\nb: [1, 2\nc: 3\n";
  }
  const std::string err = error_of([&] { Config::load(path); });
  EXPECT_EQ(err.rfind(path + ": line ", 0), 0u) << err;
  EXPECT_NE(err.find("malformed YAML"), std::string::npos) << err;
  std::remove(path.c_str());
}

TEST(Config, MissingFile) {
  EXPECT_EQ(error_of([] { Config::load("/nonexistent/x.yaml"); }), "/nonexistent/x.yaml: cannot open file");
}

TEST(Config, TopLevelMustBeAMap) {
  EXPECT_EQ(error_of([] { Config::from_string("- 1\n- 2\n", "list.yaml"); }),
            "list.yaml: top level must be a map of keys, got a list");
}

TEST(Config, PairsRangesMapsAndFallbacks) {
  const char* yaml = R"(
coupled: [[l_knee_proximal, l_knee_distal], [r_knee_proximal, r_knee_distal]]
bad_pair: [[a, b, c]]
limits: {q: [-1.5, 2.0], inverted: [1, -1]}
posture: {l_hip_pitch: -0.35, l_knee: 0.7}
defaults: {gear_ratio: 6.0, ranges: {p: [-12.5, 12.5]}}
motors:
  - {joint: a}
  - {joint: b, gear_ratio: 9.33}
  - {joint: c, gear_ratio: x}
)";
  const Config c = Config::from_string(yaml, "robot.yaml");
  const auto pairs = c.get_pairs<std::string>("coupled");
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[1].first, "r_knee_proximal");
  EXPECT_EQ(pairs[1].second, "r_knee_distal");
  EXPECT_EQ(error_of([&] { c.get_pairs<std::string>("bad_pair"); }),
            "robot.yaml: bad_pair[0]: expected a pair [a, b], got a list");
  const auto q = c.get_range("limits.q");
  EXPECT_DOUBLE_EQ(q.first, -1.5);
  EXPECT_DOUBLE_EQ(q.second, 2.0);
  EXPECT_EQ(error_of([&] { c.get_range("limits.inverted"); }),
            "robot.yaml: limits.inverted: expected [min, max] with min < max, got [1, -1]");
  const auto posture = c.get_map<double>("posture");
  ASSERT_EQ(posture.size(), 2u);
  EXPECT_EQ(posture[0].first, "l_hip_pitch");  // file order
  EXPECT_DOUBLE_EQ(posture[1].second, 0.7);
  const auto motors = c.list("motors");
  const Config defaults = c.child("defaults");
  EXPECT_DOUBLE_EQ(motors[0].with_fallback(defaults).get<double>("gear_ratio"), 6.0);
  EXPECT_DOUBLE_EQ(motors[1].with_fallback(defaults).get<double>("gear_ratio"), 9.33);
  EXPECT_EQ(motors[0].with_fallback(defaults).get_vector<double>("ranges.p", 2)[1], 12.5);
  EXPECT_FALSE(motors[0].with_fallback(defaults).has("offset"));
  // An error in the motor itself names the motor; an absent key is reported where it is missing.
  EXPECT_EQ(error_of([&] { motors[2].with_fallback(defaults).get<double>("gear_ratio"); }),
            "robot.yaml: motors[2].gear_ratio: expected a number, got 'x'");
  EXPECT_EQ(error_of([&] { motors[0].with_fallback(defaults).get<double>("offset"); }),
            "robot.yaml: motors[0].offset: missing");
}
