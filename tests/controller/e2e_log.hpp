// End-to-end helpers: run a launch through the real supervisor with
// lcm-logger, then read the log back into time series.
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <string>
#include <vector>

#include "../common/launch_mode.hpp"
#include "../runtime/test_helpers.hpp"
#include "rpc/controller_status_t.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/teleop_target_t.hpp"

namespace rpc::test {

struct RunLog {
  int exit_status = -1;
  std::vector<rpc::ground_truth_t> truth;
  std::vector<rpc::sensors_t> sensors;
  std::vector<rpc::controller_status_t> status;
  std::vector<rpc::teleop_target_t> teleop;
  bool exited_ok() const { return WIFEXITED(exit_status) && WEXITSTATUS(exit_status) == 0; }
};

template <class Msg>
bool decode_into(const lcm::LogEvent* ev, std::vector<Msg>& out) {
  Msg m;
  if (m.decode(ev->data, 0, ev->datalen) != ev->datalen) return false;
  out.push_back(std::move(m));
  return true;
}

/// Runs `launch` from `launch_dir` under the supervisor and reads its log.
inline RunLog run_launch(const std::string& launch_dir, const std::string& launch, int salt, double timeout_s,
                         LaunchMode mode = LaunchMode::kMultiProcess) {
  RunLog r;
  const std::string log = testing::TempDir() + "/e2e_" + launch + "_" + std::to_string(::getpid()) + ".lcm";
  std::vector<std::string> argv{bin("rpc_supervisor"), "up", launch, "--launch-dir", launch_dir, "--lcm",
                                unique_udpm_url(salt), "--log", log};
  add_mode_args(argv, mode);
  const pid_t pid = spawn(argv);
  r.exit_status = wait_for(pid, timeout_s);
  if (r.exit_status == -1) kill_and_reap(pid);
  lcm::LogFile file(log, "r");
  if (!file.good()) return r;
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    if (ev->channel == "GROUND_TRUTH") decode_into(ev, r.truth);
    else if (ev->channel == "SENSORS") decode_into(ev, r.sensors);
    else if (ev->channel == "CONTROLLER_STATUS") decode_into(ev, r.status);
    else if (ev->channel == "TELEOP") decode_into(ev, r.teleop);
  }
  std::remove(log.c_str());
  return r;
}

inline double seconds(int64_t utime) { return static_cast<double>(utime) * 1e-6; }

}  // namespace rpc::test
