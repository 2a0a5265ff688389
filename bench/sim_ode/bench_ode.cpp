// Step time of the ODE backend (dWorldStep + ground collision + readings-ready
// contact feedback) per robot, standing/resting on the ground under a joint PD.
#include <benchmark/benchmark.h>

#include <string>

#include "rpc/model/dynamics.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/sim/ode_backend.hpp"

namespace {

using rpc::sim::BaseState;
using rpc::sim::OdeBackend;
using rpc::sim::SimRobotSpec;

std::string urdf(const std::string& robot) {
  return std::string(RPC_SOURCE_DIR) + "/config/robots/" + robot + "/" + robot + ".urdf";
}

// rows: 0 none, 1 joint damping, 2 joint damping + armature (the passive motor row).
SimRobotSpec spec_for(int robot, int rows) {
  SimRobotSpec s;
  if (robot == 0) {
    s.urdf_path = urdf("humanoid");
    s.foot_frames = {"l_foot_contact", "r_foot_contact"};
    s.coupled = {{"l_knee_proximal", "l_knee_distal"}, {"r_knee_proximal", "r_knee_distal"}};
  } else if (robot == 1) {
    s.urdf_path = urdf("quadruped");
    s.foot_frames = {"fl_foot", "fr_foot", "hl_foot", "hr_foot"};
  } else {
    s.urdf_path = urdf("arm");
    s.floating_base = false;
    s.imu_frame = "";
  }
  // Joint damping adds one (implicit) motor row per joint to ODE's LCP;
  // armature shares that row but sets its target and CFM before every step.
  s.joint_damping = rows >= 1 ? 0.5 : 0.0;
  s.joint_armature = rows >= 2 ? 0.01 : 0.0;
  return s;
}

/// Base height putting the lowest foot frame at `z` (neutral posture).
double base_height(const OdeBackend& b, const Eigen::VectorXd& q, const SimRobotSpec& s, double z) {
  const auto& m = b.model();
  rpc::model::Data d(m);
  Eigen::VectorXd qm = rpc::model::neutral_configuration(m);
  for (int j = 0; j < b.num_joints(); ++j) qm[m.joints()[j].idx_q] = q[j];
  rpc::model::forward_kinematics(m, d, qm);
  double lowest = 1e9;
  for (const auto& f : s.foot_frames) lowest = std::min(lowest, d.X_WF[m.frame_index(f)].p.z());
  return s.foot_frames.empty() ? 0.0 : z - lowest + qm[2];
}

void BM_OdeStep(benchmark::State& state) {
  const int robot = static_cast<int>(state.range(0));
  const int rows = static_cast<int>(state.range(1));
  const SimRobotSpec spec = spec_for(robot, rows);
  OdeBackend b(spec);
  Eigen::VectorXd q_des = Eigen::VectorXd::Zero(b.num_joints());
  for (int j = 0; j < b.num_joints(); ++j) {
    const auto& mj = b.model().joints()[j];
    q_des[j] = std::clamp(0.0, mj.lower, mj.upper);
  }
  BaseState base;
  base.pos_W.z() = base_height(b, q_des, spec, robot == 1 ? 0.02 : 0.0);
  b.set_state(base, q_des, Eigen::VectorXd::Zero(b.num_joints()));
  // PD gains bounded by each joint's locked inertia M_jj so the explicit PD is
  // stable at 1 kHz on the light wrist/ankle links (see tests/sim_ode).
  Eigen::VectorXd kp(b.num_joints()), kd(b.num_joints());
  {
    const auto& m = b.model();
    rpc::model::Data d(m);
    Eigen::VectorXd qm = rpc::model::neutral_configuration(m);
    for (int j = 0; j < b.num_joints(); ++j) qm[m.joints()[j].idx_q] = q_des[j];
    const Eigen::MatrixXd& M = rpc::model::crba(m, d, qm);
    const double dt = b.timestep();
    for (int j = 0; j < b.num_joints(); ++j) {
      const double I = M(m.joints()[j].idx_v, m.joints()[j].idx_v);
      kp[j] = std::min(1000.0, (0.7 / dt) * (0.7 / dt) * I);
      kd[j] = std::min(5.0, 0.5 * I / dt);
    }
  }
  Eigen::VectorXd q, qd, tau(b.num_joints());
  auto tick = [&] {
    b.joint_state(q, qd);
    tau = kp.cwiseProduct(q_des - q) - kd.cwiseProduct(qd);
    b.step(tau);
  };
  for (int i = 0; i < 500; ++i) tick();  // settle on the ground
  for (auto _ : state) tick();
  state.counters["contacts"] = b.num_contacts();
  state.counters["realtime_factor"] = benchmark::Counter(
      b.timestep() * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(robot == 0   ? "humanoid"
                             : robot == 1 ? "quadruped"
                                          : "arm") +
                 (rows == 0 ? " no-damping" : rows == 1 ? " damping" : " damping+armature"));
}
// Args: robot (0 humanoid, 1 quadruped, 2 arm), passive rows (0 none, 1 damping, 2 damping + armature).
BENCHMARK(BM_OdeStep)->ArgsProduct({{0, 1, 2}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
