// Estimator update time per tick (StateEstimator::update: validation, IMU
// orientation, leg kinematics + CoM, contact hysteresis, simple or KF estimator,
// STATE fill). Per-tick wall times are recorded and reported as p50/p99 counters
// [us] beside Google Benchmark's mean.
//   build/bench/bench_estimation [--benchmark_filter=humanoid]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "rpc/estimation/state_estimator.hpp"
#include "../../tests/estimation/estimator_msgs.hpp"

namespace re = rpc::estimation;

namespace {

re::EstimatorConfig config(const std::string& robot, re::EstimatorMode mode) {
  re::EstimatorConfig c = re::load_estimator_config(std::string(RPC_SOURCE_DIR) +
                                                    "/config/estimator/" + robot + ".yaml");
  c.urdf = std::string(RPC_SOURCE_DIR) + "/" + c.urdf;
  c.mode = mode;
  return c;
}

// A swaying standing sample at tick k (joint angles and IMU vary smoothly).
void fill_sample(const re::StateEstimator& est, int64_t k, rpc::sensors_t& s) {
  const auto nj = static_cast<std::size_t>(est.num_joints());
  const double t = static_cast<double>(k) * 1e-3;
  s.utime = k * 1000;
  s.seq = k;
  s.num_joints = static_cast<int16_t>(nj);
  s.q.resize(nj);
  s.qd.resize(nj);
  s.tau.assign(nj, 0.0);
  for (std::size_t j = 0; j < nj; ++j) {
    s.q[j] = 0.2 * std::sin(t + 0.1 * static_cast<double>(j));
    s.qd[j] = 0.2 * std::cos(t + 0.1 * static_cast<double>(j));
  }
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.05 * std::sin(t), Eigen::Vector3d::UnitX()));
  s.imu_quat[0] = q.w();
  s.imu_quat[1] = q.x();
  s.imu_quat[2] = q.y();
  s.imu_quat[3] = q.z();
  s.imu_gyro[0] = 0.05 * std::cos(t);
  s.imu_accel[2] = 9.81;
  s.num_feet = static_cast<int8_t>(est.num_feet());
  s.foot_wrench.assign(static_cast<std::size_t>(est.num_feet()),
                       std::vector<double>{0, 0, 150, 0, 0, 0});
}

void run(benchmark::State& state, const std::string& robot, re::EstimatorMode mode) {
  re::StateEstimator est(config(robot, mode));
  rpc::state_t out{};
  rpc::test::init_state(est, out);
  constexpr int kSamples = 4096;  // precomputed inputs, cycled
  std::vector<rpc::sensors_t> in(kSamples);
  for (int k = 0; k < kSamples; ++k) fill_sample(est, k + 1, in[static_cast<std::size_t>(k)]);
  rpc::ground_truth_t gt{};
  gt.num_feet = static_cast<int8_t>(est.num_feet());
  gt.foot_contact.assign(static_cast<std::size_t>(est.num_feet()), true);
  gt.base_quat[0] = 1.0;
  std::vector<double> us;
  us.reserve(1 << 20);
  int64_t k = 0;
  for (auto _ : state) {
    rpc::sensors_t& s = in[static_cast<std::size_t>(k % kSamples)];
    s.seq = k + 1;  // keep seq/utime increasing when the inputs cycle
    s.utime = (k + 1) * 1000;
    gt.seq = s.seq;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r =
        mode == re::EstimatorMode::kCheater ? rpc::test::update_cheater(est, s, gt, out) : rpc::test::update(est, s, out);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(out.base_pos[0]);
    if (us.size() < us.capacity())
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    ++k;
  }
  std::sort(us.begin(), us.end());
  if (!us.empty()) {
    state.counters["p50_us"] = us[us.size() / 2];
    state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  }
}

}  // namespace

BENCHMARK_CAPTURE(run, humanoid_simple, std::string("humanoid"), re::EstimatorMode::kSimple)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(run, humanoid_kf, std::string("humanoid"), re::EstimatorMode::kKf)->MinTime(1.0);
BENCHMARK_CAPTURE(run, humanoid_cheater, std::string("humanoid"), re::EstimatorMode::kCheater)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(run, quadruped_simple, std::string("quadruped"), re::EstimatorMode::kSimple)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(run, quadruped_kf, std::string("quadruped"), re::EstimatorMode::kKf)
    ->MinTime(1.0);

BENCHMARK_MAIN();
