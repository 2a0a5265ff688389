// The two ways an end-to-end test runs a lockstep launch through the real supervisor: the
// processes of the launch file over real LCM (multi-process), or the same nodes in the supervisor
// over the in-memory bus, mirrored onto LCM for the logger (`rpc up LAUNCH --in-process`). Tests
// instantiate their cases for both (TEST_P + INSTANTIATE_TEST_SUITE_P(..., kBothModes, mode_name)).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace rpc::test {

enum class LaunchMode { kMultiProcess, kInProcess };

inline const auto kBothModes = ::testing::Values(LaunchMode::kMultiProcess, LaunchMode::kInProcess);
// The ODE humanoid steps at ~2x real time (its Dantzig LCP, docs/performance.md), so its
// scenarios run in process only: the process plumbing is engine-independent and is covered by
// the MuJoCo cases in both modes, and the two modes give the same bytes (test_determinism).
// (Running the ODE cases multi-process too cost the suite ~2 minutes.) Likewise each suite runs
// its representative MuJoCo scenarios in both modes and the variations of a scenario (other
// directions, the quadruped, the gain change) in process only.
inline const auto kInProcessOnly = ::testing::Values(LaunchMode::kInProcess);

inline std::string mode_name(const ::testing::TestParamInfo<LaunchMode>& info) {
  return info.param == LaunchMode::kInProcess ? "InProcess" : "MultiProcess";
}

/// Adds the supervisor arguments of `mode` to an `rpc_supervisor up ...` command line.
inline void add_mode_args(std::vector<std::string>& argv, LaunchMode mode) {
  if (mode == LaunchMode::kInProcess) argv.emplace_back("--in-process");
}

}  // namespace rpc::test
