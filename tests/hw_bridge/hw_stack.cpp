#include "hw_stack.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "../runtime/test_helpers.hpp"

namespace rpc::test {

int unique_udp_port_base(int salt) {
  return 30000 + 2 * ((static_cast<int>(::getpid()) * 11 + salt * 97) % 15000);
}

std::map<std::string, long long> read_report(const std::string& path) {
  std::map<std::string, long long> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    out[line.substr(0, colon)] = std::stoll(line.substr(colon + 1));
  }
  return out;
}

HwStack::HwStack(const std::string& robot, int salt, const std::vector<std::string>& emulator_extra,
                 const std::vector<std::string>& bridge_extra)
    : url(unique_udpm_url(salt)),
      port_base(unique_udp_port_base(salt)),
      report(::testing::TempDir() + "/emu_report_" + std::to_string(::getpid()) + "_" +
             std::to_string(salt) + ".txt"),
      node(url + "&recv_buf_size=8388608") {
  std::remove(report.c_str());
  node.subscribe<rpc::sensors_t>("SENSORS",
                                 [this](const rpc::sensors_t& m, const rpc::test::RxInfo& rx) {
                                   sensors.emplace(m.seq, m);
                                   sensors_mono_us.emplace(m.seq, rx.recv_mono_us);
                                 });
  node.subscribe<rpc::sensors_t>(
      "EMULATOR_SENSORS",
      [this](const rpc::sensors_t& m, const rpc::test::RxInfo&) { truth.emplace(m.seq, m); });
  node.subscribe<rpc::ground_truth_t>(
      "GROUND_TRUTH", [this](const rpc::ground_truth_t& m, const rpc::test::RxInfo&) {
        ground_truth.emplace(m.seq, m);
      });
  node.subscribe<rpc::joint_command_t>(
      "JOINT_COMMAND", [this](const rpc::joint_command_t& m, const rpc::test::RxInfo&) {
        commands.push_back(m);
      });
  node.subscribe<rpc::process_status_t>(
      "PROCESS_STATUS", [this](const rpc::process_status_t& m, const rpc::test::RxInfo&) {
        status[m.name] = m;
        if (m.name == "hw_bridge" && !m.last_error.empty() &&
            std::find(bridge_errors.begin(), bridge_errors.end(), m.last_error) ==
                bridge_errors.end()) {
          bridge_errors.push_back(m.last_error);
        }
      });
  const std::string root = RPC_SOURCE_DIR;
  std::vector<std::string> emu{bin("motor_emulator"),
                               "--config",
                               root + "/config/hw/" + robot + "_emulator.yaml",
                               "--lcm",
                               url,
                               "--name",
                               "motor_emulator",
                               "--udp-port-base",
                               std::to_string(port_base),
                               "--report",
                               report};
  emu.insert(emu.end(), emulator_extra.begin(), emulator_extra.end());
  emulator = spawn(emu);
  spin_until([this] { return status.count("motor_emulator") > 0; }, 20.0);
  std::vector<std::string> hwb{bin("hw_bridge"), "--lcm", url, "--name", "hw_bridge", "--udp-port-base",
                               std::to_string(port_base)};
  // A test may bring its own bridge config (--config in bridge_extra); the shipped one otherwise.
  if (std::find(bridge_extra.begin(), bridge_extra.end(), "--config") == bridge_extra.end())
    hwb.insert(hwb.end(), {"--config", root + "/config/hw/" + robot + ".yaml"});
  hwb.insert(hwb.end(), bridge_extra.begin(), bridge_extra.end());
  bridge = spawn(hwb);
  spin_until([this] { return status.count("hw_bridge") > 0; }, 20.0);
}

HwStack::~HwStack() {
  for (pid_t p : {pd_hold, bridge, emulator}) {
    if (p > 0) kill_and_reap(p);
  }
  std::remove(report.c_str());
}

void HwStack::start_pd_hold(const std::vector<std::string>& args) {
  std::vector<std::string> a{bin("rpc_pd_hold"), "--lcm",   url,      "--name",
                             "pd_hold",          "--input", "SENSORS"};
  a.insert(a.end(), args.begin(), args.end());
  pd_hold = spawn(a);
}

int HwStack::spin_until_exit(pid_t pid, double timeout_s) {
  int status = -1;
  spin_until([&] { return ::waitpid(pid, &status, WNOHANG) == pid; }, timeout_s);
  return status;
}

int HwStack::stop_bridge(double timeout_s) {
  if (bridge <= 0) return -1;
  ::kill(bridge, SIGTERM);
  const int st = spin_until_exit(bridge, timeout_s);
  if (st != -1) bridge = -1;
  return st;
}

std::map<std::string, long long> HwStack::stop_emulator(double timeout_s) {
  if (emulator > 0) {
    ::kill(emulator, SIGTERM);
    if (wait_for(emulator, timeout_s) != -1) emulator = -1;
  }
  return read_report(report);
}

}  // namespace rpc::test
