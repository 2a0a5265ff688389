// DCM planner timings: footstep generation, 10-step plan, queries, export for LCM.
#include <benchmark/benchmark.h>

#include "rpc/planning/dcm_planner.hpp"
#include "rpc/planning/footstep_generator.hpp"
#include "rpc/planning/yaw.hpp"

namespace {

using rpc::planning::DcmPlanner;
using rpc::planning::DcmPlannerConfig;
using rpc::planning::DcmState;
using rpc::planning::FootSide;
using rpc::planning::Footstep;
using rpc::planning::FootstepConfig;
using rpc::planning::FootstepGenerator;
using rpc::planning::WalkCommand;

struct Setup {
  Footstep left{Eigen::Vector3d(0, 0.1, 0), rpc::planning::yaw_quaternion(0), FootSide::Left};
  Footstep right{Eigen::Vector3d(0, -0.1, 0), rpc::planning::yaw_quaternion(0), FootSide::Right};
  DcmPlannerConfig pc;
  std::vector<Footstep> steps;
  DcmState init;
  explicit Setup(int n) {
    FootstepConfig fc;
    fc.num_steps = n;
    steps = FootstepGenerator(fc).generate(WalkCommand::Forward, left, right);
    init = DcmState::from_com(Eigen::Vector3d(0, 0, pc.z_vrp), Eigen::Vector3d::Zero(), pc.omega());
  }
};

void BM_FootstepGenerate(benchmark::State& state) {
  Setup s(int(state.range(0)));
  FootstepConfig fc;
  fc.num_steps = int(state.range(0));
  const FootstepGenerator gen(fc);
  std::vector<Footstep> out;
  out.reserve(64);
  for (auto _ : state) {
    gen.generate(WalkCommand::TurnLeft, s.left, s.right, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_FootstepGenerate)->Arg(10)->Unit(benchmark::kMicrosecond);

void BM_DcmPlan(benchmark::State& state) {
  const Setup s(int(state.range(0)));  // num_steps increments -> num_steps + 1 footsteps
  DcmPlanner planner(s.pc);
  planner.reserve(64);
  for (auto _ : state) {
    planner.plan(0.0, s.init, s.left, s.right, s.steps);
    benchmark::DoNotOptimize(planner.phases().data());
  }
  state.counters["footsteps"] = double(s.steps.size());
}
BENCHMARK(BM_DcmPlan)->Arg(4)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

void BM_DcmQuery(benchmark::State& state) {
  const Setup s(10);
  DcmPlanner planner(s.pc);
  planner.plan(0.0, s.init, s.left, s.right, s.steps);
  double t = 0.0;
  const double T = planner.total_duration();
  for (auto _ : state) {
    // What a controller tick reads: DCM, its velocity, CoM, phase, pelvis orientation.
    Eigen::Vector3d a = planner.dcm(t) + planner.dcm_vel(t) + planner.com(t);
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(planner.phase_index(t));
    benchmark::DoNotOptimize(planner.pelvis_orientation(t).coeffs());
    t += 0.001;
    if (t > T) t = 0.0;
  }
}
BENCHMARK(BM_DcmQuery)->Unit(benchmark::kNanosecond);

void BM_DcmExport(benchmark::State& state) {
  const Setup s(10);
  DcmPlanner planner(s.pc);
  planner.plan(0.0, s.init, s.left, s.right, s.steps);
  std::vector<rpc::planning::HermiteSegment> out;
  out.reserve(2000);
  for (auto _ : state) {
    planner.export_dcm_segments(0.02, out);
    planner.export_com_segments(0.02, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["segments"] = double(out.size());
}
BENCHMARK(BM_DcmExport)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
