// End-to-end helpers for the MPC locomotion tests: run a launch of tests/mpc_e2e/launch through
// the real supervisor with lcm-logger, read the log back (lcm::LogFile) and measure the base.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "../common/launch_mode.hpp"
#include "../runtime/test_helpers.hpp"
#include "rpc/controller_status_t.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/mpc_plan_t.hpp"
#include "rpc/process_status_t.hpp"

namespace rpc::test {

struct MpcLog {
  int exit_status = -1;
  std::vector<rpc::ground_truth_t> truth;
  std::vector<rpc::controller_status_t> status;
  std::vector<rpc::mpc_plan_t> plans;
  std::vector<rpc::process_status_t> process;
  bool exited_ok() const { return WIFEXITED(exit_status) && WEXITSTATUS(exit_status) == 0; }
};

template <class Msg>
void decode_into(const lcm::LogEvent* ev, std::vector<Msg>& out) {
  Msg m;
  if (m.decode(ev->data, 0, ev->datalen) == ev->datalen) out.push_back(std::move(m));
}

inline MpcLog run_mpc_launch(const std::string& launch, int salt, double timeout_s,
                             LaunchMode mode = LaunchMode::kMultiProcess) {
  MpcLog r;
  const std::string log = testing::TempDir() + "/mpc_" + launch + "_" + std::to_string(::getpid()) + ".lcm";
  std::vector<std::string> argv{bin("rpc_supervisor"), "up", launch, "--launch-dir",
                                std::string(RPC_SOURCE_DIR) + "/tests/mpc_e2e/launch", "--lcm",
                                unique_udpm_url(salt), "--log", log};
  add_mode_args(argv, mode);
  const pid_t pid = spawn(argv);
  r.exit_status = wait_for(pid, timeout_s);
  if (r.exit_status == -1) kill_and_reap(pid);
  lcm::LogFile file(log, "r");
  if (!file.good()) return r;
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    if (ev->channel == "GROUND_TRUTH")
      decode_into(ev, r.truth);
    else if (ev->channel == "CONTROLLER_STATUS")
      decode_into(ev, r.status);
    else if (ev->channel == "MPC_PLAN")
      decode_into(ev, r.plans);
    else if (ev->channel == "PROCESS_STATUS")
      decode_into(ev, r.process);
  }
  if (!std::getenv("RPC_TEST_KEEP_LOGS")) std::remove(log.c_str());
  return r;
}

inline double seconds(int64_t utime) { return static_cast<double>(utime) * 1e-6; }

inline double yaw_of(const double* q) {
  const Eigen::Quaterniond Q(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3d x = Q * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

/// Mean heading-frame CoM velocity (x, y) and mean yaw rate over [t0, t1] (ground truth).
struct MeanVelocity {
  double vx = 0.0, vy = 0.0, yaw_rate = 0.0;
  double min_base_z = 1e9, max_tilt = 0.0;
  int samples = 0;
};

inline MeanVelocity mean_velocity(const MpcLog& r, double t0, double t1) {
  MeanVelocity m;
  double yaw_prev = 0.0, yaw_sum = 0.0, t_first = -1.0, t_last = 0.0;
  for (const auto& g : r.truth) {
    const double t = seconds(g.utime);
    if (t < t0 || t > t1) continue;
    const double yaw = yaw_of(g.base_quat);
    if (t_first < 0.0) {
      t_first = t;
    } else {
      yaw_sum += std::remainder(yaw - yaw_prev, 2.0 * M_PI);
    }
    yaw_prev = yaw;
    t_last = t;
    const double c = std::cos(yaw), s = std::sin(yaw);
    m.vx += c * g.com_vel[0] + s * g.com_vel[1];
    m.vy += -s * g.com_vel[0] + c * g.com_vel[1];
    m.min_base_z = std::min(m.min_base_z, g.base_pos[2]);
    const Eigen::Quaterniond Q(g.base_quat[0], g.base_quat[1], g.base_quat[2], g.base_quat[3]);
    const Eigen::Vector3d z = Q * Eigen::Vector3d::UnitZ();
    m.max_tilt = std::max(m.max_tilt, std::acos(std::min(1.0, z.z())));
    ++m.samples;
  }
  if (m.samples > 0) {
    m.vx /= m.samples;
    m.vy /= m.samples;
  }
  if (t_last > t_first) m.yaw_rate = yaw_sum / (t_last - t_first);
  return m;
}

}  // namespace rpc::test
