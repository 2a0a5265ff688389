// MuJoCo backend step time per robot (one physics step), and one full servo tick of SimRobot
// (impedance law at every substep, step, SENSORS + GROUND_TRUTH readings).
#include <benchmark/benchmark.h>

#include "rpc/sim/mujoco_backend.hpp"
#include "rpc/sim/sim_robot.hpp"

namespace {
using namespace rpc::sim;

SimConfig config(const std::string& name) {
  const auto c = rpc::config::Config::load(std::string(RPC_SOURCE_DIR) + "/config/sim/" + name + ".yaml");
  return load_sim_config(c, rpc::robot::load_robot_of(c));
}

void BM_MujocoStep(benchmark::State& st, const char* robot) {
  SimRobot r(config(robot));
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(r.num_joints());
  for (auto _ : st) r.backend().step(tau);
}

void BM_SimBridgeTick(benchmark::State& st, const char* robot) {
  const SimConfig cfg = config(robot);
  SimRobot r(cfg);
  rpc::interface::JointTargets t;
  t.resize(r.num_joints());
  t.q_des = cfg.initial_q;
  t.kp.setConstant(300.0);
  t.kd.setConstant(5.0);
  rpc::interface::SensorData s;
  s.resize(r.num_joints(), r.num_feet());
  rpc::interface::GroundTruth g;
  g.resize(r.num_feet());
  int64_t utime = 0;
  for (auto _ : st) {
    r.step(t, utime);
    utime += 1000;
    r.read(s);
    r.read_truth(g);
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
