// Fault-campaign helpers: a launch under the real supervisor (stdout captured to a file, for the
// pids and the supervisor's own lines), and an LCM observer of the robot (GROUND_TRUTH base
// height, SENSORS bridge mode, CONTROLLER_STATUS state) in this process.
#pragma once

#include <fcntl.h>
#include <spawn.h>

#include <chrono>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../common/lcm_test_node.hpp"
#include "../runtime/test_helpers.hpp"
#include "rpc/controller_status_t.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/sensors_t.hpp"

namespace rpc::test {

struct Supervised {
  pid_t pid = -1;
  std::string out_path;
  std::string output() const {
    std::ifstream f(out_path);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
  /// The pid printed in "started NAME pid N" (the first one), -1 if none yet.
  pid_t pid_of(const std::string& name) const {
    std::smatch m;
    const std::string out = output();
    return std::regex_search(out, m, std::regex("started " + name + " +pid ([0-9]+)")) ? std::stoi(m[1]) : -1;
  }
};

inline Supervised start_launch(const std::string& launch_dir, const std::string& launch, const std::string& url,
                               const std::vector<std::string>& extra = {}) {
  Supervised r;
  r.out_path = testing::TempDir() + "/faults_" + launch + "_" + std::to_string(::getpid()) + ".txt";
  std::vector<std::string> args{bin("rpc_supervisor"), "up", launch, "--launch-dir", launch_dir, "--lcm", url};
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, r.out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn(&r.pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return r;
}

/// What the robot does, seen over LCM.
struct RobotWatch {
  // The bridge's channels are bound to the first publisher for good: the bridge is never
  // restarted in these runs, while a fuzzer, bound after a stall of the host (kOnePublisher
  // rebinds after 100 ms of silence), would make the observer see its NaN heights and damping
  // modes (CI, a loaded machine). The controller's status follows a restarted controller.
  static constexpr rpc::bus::SourcePolicy kPinned{true, std::numeric_limits<int64_t>::max()};
  explicit RobotWatch(const std::string& url) : node(url) {
    node.subscribe<rpc::ground_truth_t>("GROUND_TRUTH", [this](const rpc::ground_truth_t& g, const RxInfo&) {
      utime = g.utime;
      base_z = g.base_pos[2];
      base_x = g.base_pos[0];
      min_base_z = std::min(min_base_z, base_z);
      other_contacts = std::max(other_contacts, static_cast<int>(g.num_other_contacts));
    }, kPinned);
    node.subscribe<rpc::sensors_t>("SENSORS", [this](const rpc::sensors_t& s, const RxInfo&) {
      ++mode_ticks[s.bridge_mode];
      mode = s.bridge_mode;
    }, kPinned);
    node.subscribe<rpc::controller_status_t>("CONTROLLER_STATUS", [this](const rpc::controller_status_t& c,
                                                                         const RxInfo&) {
      state = c.locomotion_state;
    }, rpc::bus::kOnePublisher);
  }
  template <class Pred>
  bool spin_until(Pred pred, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!pred() && std::chrono::steady_clock::now() < end) node.handle_timeout(10);
    return pred();
  }
  void spin_for(double s) {
    spin_until([] { return false; }, s);
  }
  /// Mean base height over `s` seconds of wall time.
  double mean_base_z(double s) {
    double sum = 0.0;
    int n = 0;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(s);
    int64_t last = -1;
    while (std::chrono::steady_clock::now() < end) {
      node.handle_timeout(5);
      if (utime != last) {
        sum += base_z;
        ++n;
        last = utime;
      }
    }
    return n > 0 ? sum / n : 0.0;
  }
  void reset_counts() {
    mode_ticks.clear();
    min_base_z = 1e9;
  }

  LcmNode node;
  int64_t utime = -1;
  double base_z = 0.0, base_x = 0.0, min_base_z = 1e9;
  int other_contacts = 0;
  int8_t mode = -1;
  std::map<int8_t, int64_t> mode_ticks;
  std::string state;
};

}  // namespace rpc::test
