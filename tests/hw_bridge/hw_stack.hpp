// Test helper: starts motor_emulator + hw_bridge (+ optionally rpc_pd_hold) as real processes on a
// udpm URL and a UDP CAN port range of their own, records what they publish, stops them.
#pragma once

#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

#include "rpc/ground_truth_t.hpp"
#include "rpc/joint_command_t.hpp"
#include "rpc/process_status_t.hpp"
#include "../common/lcm_test_node.hpp"
#include "rpc/sensors_t.hpp"

namespace rpc::test {

/// An even UDP port base of its own per (pid, salt): bus i uses base + 2 i and base + 2 i + 1.
int unique_udp_port_base(int salt);

/// Parses "key: value" lines (the emulator's --report file). Missing file: empty map.
std::map<std::string, long long> read_report(const std::string& path);

struct HwStack {
  HwStack(const std::string& robot, int salt, const std::vector<std::string>& emulator_extra = {},
          const std::vector<std::string>& bridge_extra = {});
  ~HwStack();  // SIGKILLs whatever is still running

  /// Starts rpc_pd_hold --input SENSORS with these extra args.
  void start_pd_hold(const std::vector<std::string>& args);
  /// Handles LCM until pred() or timeout (wall seconds). Returns pred().
  template <class Pred>
  bool spin_until(Pred pred, double timeout_s);
  /// Handles LCM while waiting for `pid` to exit; returns its raw wait status (-1 on timeout).
  int spin_until_exit(pid_t pid, double timeout_s);
  /// SIGTERM to the bridge; returns its raw wait status (-1 on timeout).
  int stop_bridge(double timeout_s = 10.0);
  /// SIGTERM to the emulator (after the bridge) and returns its report.
  std::map<std::string, long long> stop_emulator(double timeout_s = 10.0);

  std::string url;
  int port_base = 0;
  std::string report;
  pid_t emulator = -1, bridge = -1, pd_hold = -1;
  rpc::test::LcmNode node;
  std::map<int64_t, rpc::sensors_t> sensors;            ///< hw_bridge SENSORS by seq (first seen)
  std::map<int64_t, int64_t> sensors_mono_us;           ///< arrival time of each SENSORS seq
  std::map<int64_t, rpc::sensors_t> truth;              ///< emulator EMULATOR_SENSORS by seq
  std::map<int64_t, rpc::ground_truth_t> ground_truth;  ///< emulator GROUND_TRUTH by seq
  std::vector<rpc::joint_command_t> commands;           ///< every JOINT_COMMAND heard
  std::map<std::string, rpc::process_status_t> status;  ///< newest PROCESS_STATUS per name
  std::vector<std::string> bridge_errors;               ///< distinct hw_bridge last_error texts
};

template <class Pred>
bool HwStack::spin_until(Pred pred, double timeout_s) {
  const int64_t end = rpc::runtime::mono_us() + static_cast<int64_t>(timeout_s * 1e6);
  while (!pred() && rpc::runtime::mono_us() < end) node.handle_timeout(20);
  return pred();
}

}  // namespace rpc::test
