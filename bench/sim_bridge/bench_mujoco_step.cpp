// MuJoCo backend step time per robot (one physics step incl. the bridge's
// sensor bookkeeping), and one full servo tick of SimBridgeApp (impedance law,
// step, SENSORS + GROUND_TRUTH fill).
#include <benchmark/benchmark.h>

#include "rpc/sim/mujoco_backend.hpp"
#include "rpc/sim_bridge/sim_bridge_app.hpp"

namespace {
using namespace rpc::sim_bridge;

SimConfig config(const std::string& name) {
  SimConfig c = load_sim_config(std::string(RPC_SOURCE_DIR) + "/config/sim/" + name + ".yaml");
  c.spec.urdf_path = std::string(RPC_SOURCE_DIR) + "/" + c.spec.urdf_path;
  return c;
}

rpc::joint_command_t hold(const Eigen::VectorXd& q) {
  rpc::joint_command_t c;
  const auto n = static_cast<std::size_t>(q.size());
  c.num_joints = static_cast<int16_t>(n);
  c.q_des.assign(q.data(), q.data() + n);
  c.qd_des.assign(n, 0.0);
  c.kp.assign(n, 300.0);
  c.kd.assign(n, 5.0);
  c.tau_ff.assign(n, 0.0);
  c.mode = 0;
  return c;
}

void BM_MujocoStep(benchmark::State& st, const char* robot) {
  SimConfig cfg = config(robot);
  SimBridgeApp app(cfg);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(app.backend().num_joints());
  for (auto _ : st) app.backend().step(tau);
}

void BM_SimBridgeTick(benchmark::State& st, const char* robot) {
  SimConfig cfg = config(robot);
  SimBridgeApp app(cfg);
  auto cmd = hold(app.initial_q());
  rpc::sensors_t s;
  rpc::ground_truth_t g;
  for (auto _ : st) {
    cmd.seq = app.seq();
    cmd.utime = app.utime();
    app.core().accept_command(cmd);
    app.tick();
    app.fill_sensors(s);
    app.fill_truth(g);
  }
}
}  // namespace

BENCHMARK_CAPTURE(BM_MujocoStep, humanoid, "humanoid_mujoco")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MujocoStep, quadruped, "quadruped_mujoco")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_MujocoStep, arm, "arm_mujoco")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SimBridgeTick, humanoid, "humanoid_mujoco")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SimBridgeTick, quadruped, "quadruped_mujoco")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SimBridgeTick, arm, "arm_mujoco")->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
