// End-to-end helpers for the walking tests: run a launch of tests/walking/launch
// through the real supervisor with lcm-logger, read the log back (lcm::LogFile)
// and measure the pelvis, the plans and the hand.
#pragma once

#include <Eigen/Geometry>
#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <cstdlib>
#include <string>
#include <vector>

#include "../common/launch_mode.hpp"
#include "../runtime/test_helpers.hpp"
#include "rpc/controller_status_t.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/locomotion_plan_t.hpp"
#include "rpc/plan_request_t.hpp"
#include "rpc/process_status_t.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/teleop_target_t.hpp"

namespace rpc::test {

struct WalkLog {
  int exit_status = -1;
  std::vector<rpc::ground_truth_t> truth;
  std::vector<rpc::sensors_t> sensors;
  std::vector<rpc::locomotion_plan_t> plans;
  std::vector<rpc::plan_request_t> requests;
  std::vector<rpc::controller_status_t> status;
  std::vector<rpc::process_status_t> process;
  std::vector<rpc::teleop_target_t> teleop;
  bool exited_ok() const { return WIFEXITED(exit_status) && WEXITSTATUS(exit_status) == 0; }
};

template <class Msg>
void decode_into(const lcm::LogEvent* ev, std::vector<Msg>& out) {
  Msg m;
  if (m.decode(ev->data, 0, ev->datalen) == ev->datalen) out.push_back(std::move(m));
}

/// launch_dir: the folder of LAUNCH.yaml (default tests/walking/launch).
inline WalkLog run_walk_launch(const std::string& launch, int salt, double timeout_s,
                               LaunchMode mode = LaunchMode::kMultiProcess, const std::string& launch_dir = "") {
  WalkLog r;
  const std::string log =
      testing::TempDir() + "/walk_" + launch + "_" + std::to_string(::getpid()) + ".lcm";
  std::vector<std::string> argv{bin("rpc_supervisor"), "up", launch, "--launch-dir",
                                launch_dir.empty() ? std::string(RPC_SOURCE_DIR) + "/tests/walking/launch" : launch_dir,
                                "--lcm", unique_udpm_url(salt), "--log", log};
  add_mode_args(argv, mode);
  const pid_t pid = spawn(argv);
  r.exit_status = wait_for(pid, timeout_s);
  if (r.exit_status == -1) kill_and_reap(pid);
  lcm::LogFile file(log, "r");
  if (!file.good()) return r;
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    if (ev->channel == "GROUND_TRUTH")
      decode_into(ev, r.truth);
    else if (ev->channel == "SENSORS")
      decode_into(ev, r.sensors);
    else if (ev->channel == "LOCOMOTION_PLAN")
      decode_into(ev, r.plans);
    else if (ev->channel == "PLAN_REQUEST")
      decode_into(ev, r.requests);
    else if (ev->channel == "CONTROLLER_STATUS")
      decode_into(ev, r.status);
    else if (ev->channel == "PROCESS_STATUS")
      decode_into(ev, r.process);
    else if (ev->channel == "TELEOP")
      decode_into(ev, r.teleop);
  }
  if (!std::getenv("RPC_TEST_KEEP_LOGS")) std::remove(log.c_str());
  return r;
}

inline double seconds(int64_t utime) { return static_cast<double>(utime) * 1e-6; }

/// First ground-truth sample at or after robot time t (the last one if none).
inline const rpc::ground_truth_t& truth_at(const WalkLog& r, double t) {
  for (const auto& g : r.truth) {
    if (seconds(g.utime) >= t) return g;
  }
  return r.truth.back();
}

inline Eigen::Vector2d xy(const rpc::ground_truth_t& g) { return {g.base_pos[0], g.base_pos[1]}; }

inline double yaw_of(const double* q) {
  const Eigen::Quaterniond Q(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3d x = Q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

/// Robot time at which plan `p` ends, s.
inline double plan_end(const rpc::locomotion_plan_t& p) {
  return seconds(p.t_plan_start_utime) + p.duration;
}

/// Worst xy distance between the pelvis at the end of each plan and the plan's
/// final pelvis position (m); `count` = plans checked.
inline double worst_final_pelvis_error(const WalkLog& r, int& count) {
  double worst = 0.0;
  count = 0;
  for (const auto& p : r.plans) {
    if (!p.accepted) continue;
    const auto& g = truth_at(r, plan_end(p));
    if (seconds(g.utime) < plan_end(p) - 1e-3) continue;  // the log ended first
    const Eigen::Vector2d e = xy(g) - Eigen::Vector2d(p.final_pelvis.pos[0], p.final_pelvis.pos[1]);
    worst = std::max(worst, e.norm());
    ++count;
  }
  return worst;
}

struct FallCheck {
  double min_base_z = 1e9;
  int max_other_contacts = 0;
};

inline FallCheck fall_check(const WalkLog& r) {
  FallCheck f;
  for (const auto& g : r.truth) {
    f.min_base_z = std::min(f.min_base_z, g.base_pos[2]);
    f.max_other_contacts = std::max<int>(f.max_other_contacts, g.num_other_contacts);
  }
  return f;
}

}  // namespace rpc::test
