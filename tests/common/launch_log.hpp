// End-to-end helper shared by the tests that run a launch: start it through the real supervisor
// (multi-process with lcm-logger, or in process with the log written from the memory bus), wait
// for it, and read the log back (lcm::LogFile) into decoded time series of the channels the
// tests measure. A message that does not decode is left out (the tests count what they read).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "../runtime/test_helpers.hpp"
#include "launch_mode.hpp"
#include "rpc/controller_status_t.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/locomotion_plan_t.hpp"
#include "rpc/mpc_plan_t.hpp"
#include "rpc/plan_request_t.hpp"
#include "rpc/process_status_t.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/teleop_target_t.hpp"

namespace rpc::test {

struct LaunchLog {
  int exit_status = -1;
  std::vector<rpc::ground_truth_t> truth;           ///< GROUND_TRUTH
  std::vector<rpc::sensors_t> sensors;              ///< SENSORS
  std::vector<rpc::controller_status_t> status;     ///< CONTROLLER_STATUS
  std::vector<rpc::process_status_t> process;       ///< PROCESS_STATUS
  std::vector<rpc::teleop_target_t> teleop;         ///< TELEOP
  std::vector<rpc::locomotion_plan_t> plans;        ///< LOCOMOTION_PLAN
  std::vector<rpc::plan_request_t> requests;        ///< PLAN_REQUEST
  std::vector<rpc::mpc_plan_t> mpc_plans;           ///< MPC_PLAN
  bool exited_ok() const { return WIFEXITED(exit_status) && WEXITSTATUS(exit_status) == 0; }
};

template <class Msg>
void decode_into(const lcm::LogEvent* ev, std::vector<Msg>& out) {
  Msg m;
  if (m.decode(ev->data, 0, ev->datalen) == ev->datalen) out.push_back(std::move(m));
}

/// Runs `launch` (LAUNCH.yaml in `launch_dir`) under the supervisor on a URL of its own (`salt`),
/// killing it after `timeout_s`, and reads its log (removed unless RPC_TEST_KEEP_LOGS is set).
inline LaunchLog run_launch(const std::string& launch_dir, const std::string& launch, int salt, double timeout_s,
                            LaunchMode mode = LaunchMode::kMultiProcess) {
  LaunchLog r;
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
    const std::string& c = ev->channel;
    if (c == "GROUND_TRUTH") decode_into(ev, r.truth);
    else if (c == "SENSORS") decode_into(ev, r.sensors);
    else if (c == "CONTROLLER_STATUS") decode_into(ev, r.status);
    else if (c == "PROCESS_STATUS") decode_into(ev, r.process);
    else if (c == "TELEOP") decode_into(ev, r.teleop);
    else if (c == "LOCOMOTION_PLAN") decode_into(ev, r.plans);
    else if (c == "PLAN_REQUEST") decode_into(ev, r.requests);
    else if (c == "MPC_PLAN") decode_into(ev, r.mpc_plans);
  }
  if (!std::getenv("RPC_TEST_KEEP_LOGS")) std::remove(log.c_str());
  return r;
}

inline double seconds(int64_t utime) { return static_cast<double>(utime) * 1e-6; }

/// Heading of a (w, x, y, z) quaternion: the yaw of its x axis.
inline double yaw_of(const double* q) {
  const Eigen::Quaterniond Q(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3d x = Q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

}  // namespace rpc::test
