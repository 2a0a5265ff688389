// End-to-end helpers for the walking tests: run a launch of tests/walking/launch
// (rpc::test::run_launch, tests/common/launch_log.hpp) and measure the pelvis and the plans.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "../common/launch_log.hpp"

namespace rpc::test {

using WalkLog = LaunchLog;

/// launch_dir: the folder of LAUNCH.yaml (default tests/walking/launch).
inline WalkLog run_walk_launch(const std::string& launch, int salt, double timeout_s,
                               LaunchMode mode = LaunchMode::kMultiProcess, const std::string& launch_dir = "") {
  return run_launch(launch_dir.empty() ? std::string(RPC_SOURCE_DIR) + "/tests/walking/launch" : launch_dir, launch,
                    salt, timeout_s, mode);
}

/// First ground-truth sample at or after robot time t (the last one if none).
inline const rpc::ground_truth_t& truth_at(const WalkLog& r, double t) {
  for (const auto& g : r.truth) {
    if (seconds(g.utime) >= t) return g;
  }
  return r.truth.back();
}

inline Eigen::Vector2d xy(const rpc::ground_truth_t& g) { return {g.base_pos[0], g.base_pos[1]}; }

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
