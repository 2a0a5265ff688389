// Fault campaign, configuration (issue 14): every config-error class, for every process of the
// humanoid (sim_bridge, hw_bridge, motor_emulator, estimator, controller, planner) and the robot
// file, through the same node factories the processes' mains call. Each shipped file is mutated
// leaf by leaf:
//   - missing file, malformed YAML               -> an error naming the file (and line);
//   - every leaf set to a value of another type  -> an error naming file and key path, so no key
//     is dead config and none is read unchecked;
//   - an unknown key in every map (a typo)       -> an error naming file and that key;
//   - every top-level key removed                -> an error naming file and key, or the node
//     starts on a documented default (counted, printed).
// What reached the user is the exception's message (the mains print it and exit 1).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rpc/bus/memory_bus.hpp"
#include "rpc/controller/controller_node.hpp"
#include "rpc/estimator/estimator_node.hpp"
#include "rpc/hw_bridge/hw_bridge_node.hpp"
#include "rpc/hw_bridge/motor_emulator_node.hpp"
#include "rpc/planner/planner_node.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/sim_bridge/sim_bridge_node.hpp"

namespace {

using Factory = std::function<std::unique_ptr<rpc::node::Node>(rpc::node::NodeContext&)>;

struct Target {
  const char* name;
  Factory make;
  const char* config;             ///< the shipped file mutated
  std::vector<std::string> args;  ///< other arguments (the file under test replaces {cfg})
  const char* via = nullptr;      ///< a process config whose `robot:` names the file under test
};

// A leaf of a YAML tree and its key path as the loaders print it ("kf.accel_std", "buses[2].name").
struct Leaf {
  std::vector<std::string> path;  ///< map keys; "[i]" for sequence elements
  std::string dotted;
  bool scalar_number = false, scalar_bool = false;
};

void leaves(const YAML::Node& n, std::vector<std::string> path, std::string dotted, std::vector<Leaf>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      auto p = path;
      p.push_back(k);
      leaves(kv.second, p, dotted.empty() ? k : dotted + "." + k, out);
    }
    return;
  }
  if (n.IsSequence() && n.size() > 0 && n[0].IsMap()) {
    // Sequences of maps: the first and the last element stand for the rest.
    for (std::size_t i : {std::size_t{0}, n.size() - 1}) {
      auto p = path;
      p.push_back("[" + std::to_string(i) + "]");
      leaves(n[i], p, dotted + "[" + std::to_string(i) + "]", out);
      if (n.size() == 1) break;
    }
    return;
  }
  Leaf l{path, dotted};
  if (n.IsScalar()) {
    const std::string s = n.Scalar();
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    l.scalar_number = !s.empty() && end != nullptr && *end == '\0';
    l.scalar_bool = s == "true" || s == "false";
  }
  out.push_back(l);
}

YAML::Node at(YAML::Node root, const std::vector<std::string>& path, std::size_t upto) {
  YAML::Node n = root;
  for (std::size_t i = 0; i < upto; ++i) {
    const std::string& k = path[i];
    // (reset: a YAML::Node's operator= writes through to the node it refers to)
    n.reset(k[0] == '[' ? n[std::stoul(k.substr(1))] : n[k]);
  }
  return n;
}

std::string write(const YAML::Node& n, const std::string& name) {
  const std::string path = testing::TempDir() + "/cfgerr_" + std::to_string(::getpid()) + "_" + name + ".yaml";
  std::ofstream(path) << YAML::Dump(n) << "\n";
  return path;
}

// "" when the node was made; otherwise the error's message.
std::string make_node(const Target& t, const std::string& cfg) {
  std::string process_cfg = cfg;
  if (t.via != nullptr) {  // the robot file, through a process config naming it
    YAML::Node c = YAML::LoadFile(t.via);
    c["robot"] = cfg;
    process_cfg = testing::TempDir() + "/cfgerr_" + std::to_string(::getpid()) + "_via.yaml";
    std::ofstream(process_cfg) << YAML::Dump(c) << "\n";
  }
  std::vector<std::string> argv_s{t.name};
  for (const auto& a : t.args) argv_s.push_back(a == "{cfg}" ? process_cfg : a);
  argv_s.insert(argv_s.end(), {"--name", t.name});
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  rpc::bus::MemoryBus bus;
  try {
    auto args = rpc::runtime::parse_process_args(static_cast<int>(argv.size()), argv.data(), t.name);
    rpc::node::NodeContext ctx{bus, args, true};
    auto node = t.make(ctx);
    return node ? "" : "no node";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    return m.empty() ? "(empty message)" : m;
  }
}

std::vector<Target> targets() {
  const auto sim = &rpc::sim_bridge::SimBridgeNode::make;
  const auto est = &rpc::estimator::EstimatorNode::make;
  const auto ctl = &rpc::controller::ControllerNode::make;
  const auto hw = &rpc::hw_bridge::HwBridgeNode::make;
  const auto emu = &rpc::hw_bridge::MotorEmulatorNode::make;
  const std::vector<std::string> c{"--config", "{cfg}"};
  return {
      {"sim_bridge_humanoid_mujoco", sim, "config/sim/humanoid_mujoco.yaml", c},
      {"sim_bridge_humanoid_ode", sim, "config/sim/humanoid_ode.yaml", c},
      {"sim_bridge_quadruped_mujoco", sim, "config/sim/quadruped_mujoco.yaml", c},
      {"sim_bridge_arm_ode", sim, "config/sim/arm_ode.yaml", c},
      {"estimator_humanoid", est, "config/estimator/humanoid.yaml", c},
      {"estimator_quadruped", est, "config/estimator/quadruped.yaml", c},
      {"controller_humanoid", ctl, "config/controller/humanoid.yaml", c},
      {"controller_quadruped", ctl, "config/controller/quadruped.yaml", c},
      {"controller_arm", ctl, "config/controller/arm.yaml", c},
      {"planner_humanoid", &rpc::planner::PlannerNode::make, "config/planner/humanoid.yaml", c},
      {"hw_bridge_humanoid", hw, "config/hw/humanoid.yaml", {"--config", "{cfg}", "--udp-port-base", "48600"}},
      {"hw_bridge_arm", hw, "config/hw/arm.yaml", {"--config", "{cfg}", "--udp-port-base", "48650"}},
      {"motor_emulator_humanoid", emu, "config/hw/humanoid_emulator.yaml", {"--config", "{cfg}", "--udp-port-base", "48700"}},
      {"motor_emulator_arm", emu, "config/hw/arm_emulator.yaml", {"--config", "{cfg}", "--udp-port-base", "48750"}},
      {"robot_file_humanoid", est, "config/robots/humanoid/robot.yaml", c, "config/estimator/humanoid.yaml"},
      {"robot_file_quadruped", est, "config/robots/quadruped/robot.yaml", c, "config/estimator/quadruped.yaml"},
      {"robot_file_arm", ctl, "config/robots/arm/robot.yaml", c, "config/controller/arm.yaml"},
  };
}

class ConfigErrors : public ::testing::TestWithParam<Target> {};

TEST_P(ConfigErrors, EveryClassNamesFileAndKey) {
  const Target& t = GetParam();
  ASSERT_EQ(make_node(t, t.config), "") << "the shipped config must load";

  // Missing file; malformed YAML.
  const std::string missing = testing::TempDir() + "/no_such_config.yaml";
  EXPECT_NE(make_node(t, missing).find(missing), std::string::npos) << make_node(t, missing);
  {
    const std::string bad = testing::TempDir() + "/cfgerr_" + std::to_string(::getpid()) + "_syntax.yaml";
    std::ifstream in(t.config);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(bad) << text << "\nbroken: [1, 2\n";
    const std::string m = make_node(t, bad);
    EXPECT_NE(m.find(bad + ": line"), std::string::npos) << m;
    std::remove(bad.c_str());
  }

  YAML::Node shipped = YAML::LoadFile(t.config);
  // (the robot file names its URDF relative to its folder: the copies live elsewhere)
  if (t.via != nullptr) {
    const std::string dir = std::string(t.config).substr(0, std::string(t.config).rfind('/') + 1);
    shipped["urdf"] = std::string(RPC_SOURCE_DIR) + "/" + dir + shipped["urdf"].as<std::string>();
  }
  ASSERT_EQ(make_node(t, write(shipped, "copy")), "") << "the copied config must load";
  std::vector<Leaf> all;
  leaves(shipped, {}, "", all);
  int wrong_type = 0, unknown = 0, removed_required = 0, removed_optional = 0;
  std::vector<std::string> optional;
  for (const Leaf& l : all) {
    // A value of another type: a number or a bool gets a word; a word (or a list) gets a map.
    YAML::Node doc = YAML::Clone(shipped);
    YAML::Node parent = at(doc, l.path, l.path.size() - 1);
    const std::string& k = l.path.back();
    YAML::Node bad;
    if (l.scalar_number || l.scalar_bool) {
      bad = YAML::Node("oops");
    } else {
      bad["oops"] = 1;
    }
    if (k[0] == '[') parent[std::stoul(k.substr(1))] = bad; else parent[k] = bad;
    const std::string f = write(doc, "type");
    const std::string m = make_node(t, f);
    EXPECT_NE(m, "") << t.config << ": '" << l.dotted << "' set to another type and the node still started";
    if (!m.empty()) {
      EXPECT_NE(m.find(f), std::string::npos) << l.dotted << ": " << m;
      // The key is named: its last component (list elements by their index).
      const std::string last = k[0] == '[' ? l.dotted.substr(l.dotted.rfind('[')) : k;
      EXPECT_NE(m.find(last), std::string::npos) << "'" << l.dotted << "' not named in: " << m;
    }
    ++wrong_type;
    std::remove(f.c_str());
  }
  // An unknown key in every map (the root and each map on the way to a leaf).
  std::vector<std::vector<std::string>> maps{{}};
  for (const Leaf& l : all) {
    for (std::size_t i = 1; i < l.path.size(); ++i) {
      std::vector<std::string> p(l.path.begin(), l.path.begin() + static_cast<long>(i));
      if (at(YAML::Clone(shipped), p, p.size()).IsMap() && std::find(maps.begin(), maps.end(), p) == maps.end())
        maps.push_back(p);
    }
  }
  for (const auto& p : maps) {
    YAML::Node doc = YAML::Clone(shipped);
    at(doc, p, p.size())["tyop_key"] = 1;
    const std::string f = write(doc, "unknown");
    const std::string m = make_node(t, f);
    std::string where;
    for (const auto& s : p) where += (where.empty() || s[0] == '[' ? "" : ".") + s;
    EXPECT_NE(m.find(f), std::string::npos) << "unknown key in '" << where << "' accepted: " << m;
    EXPECT_NE(m.find("tyop_key"), std::string::npos) << "unknown key in '" << where << "' not named: " << m;
    ++unknown;
    std::remove(f.c_str());
  }
  // Every top-level key removed.
  for (const auto& kv : shipped) {
    const std::string k = kv.first.as<std::string>();
    YAML::Node doc = YAML::Clone(shipped);
    doc.remove(k);
    const std::string f = write(doc, "removed");
    const std::string m = make_node(t, f);
    if (m.empty()) {
      ++removed_optional;
      optional.push_back(k);
    } else {
      ++removed_required;
      // The file and a key path: the key itself when it is required, or what its absence broke
      // (hw_bridge without motor_defaults: "motors[0].ranges.t: gear * t range ... cannot express").
      EXPECT_EQ(m.rfind(f + ": ", 0), 0u) << k << " removed: " << m;
      if (m.find(k) == std::string::npos) std::printf("[config] %s: %s removed -> %s\n", t.name, k.c_str(), m.c_str());
    }
    std::remove(f.c_str());
  }
  std::string opt;
  for (const auto& o : optional) opt += " " + o;
  std::printf("[config] %s (%s): %d wrong-type leaves, %d maps with an unknown key, %d top-level keys required, "
              "%d optional:%s\n",
              t.name, t.config, wrong_type, unknown, removed_required, removed_optional, opt.c_str());
}

INSTANTIATE_TEST_SUITE_P(Processes, ConfigErrors, ::testing::ValuesIn(targets()),
                         [](const ::testing::TestParamInfo<Target>& i) { return std::string(i.param.name); });

}  // namespace
