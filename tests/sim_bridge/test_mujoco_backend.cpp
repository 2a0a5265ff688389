// MuJoCo backend and bridge core, in process: free fall matches g, the arm
// holds a pose with the steady-state error gravity/kp predicts, effort limits
// hold, timeouts / NaN commands / e-stop put the robot in damping.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "alloc_counter.hpp"
#include "rpc/model/dynamics.hpp"
#include "rpc/model/model.hpp"
#include "rpc/sim/mujoco_backend.hpp"
#include "rpc/sim_bridge/sim_bridge_app.hpp"

using namespace rpc::sim_bridge;
using namespace rpc::sim;

namespace {
const std::string kRoot = RPC_SOURCE_DIR;

SimConfig config(const std::string& name) {
  SimConfig c = load_sim_config(kRoot + "/config/sim/" + name + ".yaml");
  c.spec.urdf_path = kRoot + "/" + c.spec.urdf_path;
  return c;
}

rpc::joint_command_t hold_command(const Eigen::VectorXd& q, double kp, double kd, int64_t seq, int64_t utime) {
  rpc::joint_command_t c;
  const auto n = static_cast<std::size_t>(q.size());
  c.num_joints = static_cast<int16_t>(n);
  c.q_des.assign(q.data(), q.data() + n);
  c.qd_des.assign(n, 0.0);
  c.kp.assign(n, kp);
  c.kd.assign(n, kd);
  c.tau_ff.assign(n, 0.0);
  c.seq = seq;
  c.utime = utime;
  c.mode = rpc::joint_command_t::MODE_RUN;
  return c;
}
}  // namespace

// Free fall: with semi-implicit Euler, z_n = z0 - g dt^2 n (n + 1) / 2 exactly;
// the continuous g t^2 / 2 is within g t dt of it. Check both.
TEST(MujocoBackend, FreeFallMatchesGravity) {
  for (const char* robot : {"humanoid_mujoco", "quadruped_mujoco"}) {
    SimConfig cfg = config(robot);
    // No passive joint damping: MuJoCo's Euler integrates it implicitly, which
    // couples it into the base; joints inside their limits (no limit forces).
    cfg.spec.joint_damping = 0.0;
    const Eigen::VectorXd q0 = SimBridgeApp(cfg).initial_q();
    MujocoBackend b(cfg.spec);
    BaseState base;
    base.pos_W = Eigen::Vector3d(0, 0, 2.0);
    b.set_state(base, q0, Eigen::VectorXd::Zero(b.num_joints()));
    Eigen::Vector3d c0, v0;
    b.com(c0, v0);
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(b.num_joints());
    const double dt = b.timestep(), g = 9.81;
    const int n = 300;
    for (int i = 0; i < n; ++i) b.step(tau);
    Eigen::Vector3d c, v;
    b.com(c, v);
    const double t = n * dt;
    EXPECT_NEAR(c.z(), c0.z() - 0.5 * g * t * t, g * t * dt) << robot;
    EXPECT_NEAR(c.z(), c0.z() - g * dt * dt * n * (n + 1) / 2.0, 1e-9) << robot;
    EXPECT_NEAR(v.z(), -g * t, 1e-9) << robot;
    EXPECT_NEAR(c.x(), c0.x(), 1e-9);
    // In free fall the IMU's accelerometer reads ~0 (specific force).
    ImuReading imu;
    b.imu(imu);
    EXPECT_LT(imu.accel_I.norm(), 1e-6) << robot;
    EXPECT_EQ(b.non_foot_ground_contacts(), 0);
  }
}

// Arm under joint PD: at rest kp (q_des - q) = g(q), so the error equals the
// gravity torque over kp (g from our own RNEA on the URDF).
TEST(MujocoBackend, ArmHoldsPoseWithGravityOverKpError) {
  SimConfig cfg = config("arm_mujoco");
  SimBridgeApp app(cfg);
  const Eigen::VectorXd q_des = app.initial_q();
  const double kp = 200.0, kd = 20.0;
  for (int k = 0; k < 5000; ++k) {
    ASSERT_TRUE(app.core().accept_command(hold_command(q_des, kp, kd, app.seq(), app.utime())));
    app.tick();
  }
  const auto model = rpc::model::Model::from_urdf(cfg.spec.urdf_path, rpc::model::BaseType::kFixed);
  rpc::model::Data data(model);
  const Eigen::VectorXd q = app.core().q();
  const Eigen::VectorXd g = rpc::model::generalized_gravity(model, data, q);
  double max_g = 0.0;
  for (int j = 0; j < q.size(); ++j) {
    // 6 significant digits of MJCF masses: relative error ~1e-6 of g/kp.
    EXPECT_NEAR(q_des[j] - q[j], g[j] / kp, 1e-5 + 1e-4 * std::abs(g[j] / kp)) << model.joints()[j].name;
    max_g = std::max(max_g, std::abs(g[j]));
  }
  EXPECT_GT(max_g, 1.0) << "the pose must load the joints for the test to mean something";
  EXPECT_LT(app.core().qd().norm(), 1e-4);
}

TEST(MujocoBackend, EffortLimitsAreNeverExceeded) {
  SimConfig cfg = config("arm_mujoco");
  SimBridgeApp app(cfg);
  const auto model = rpc::model::Model::from_urdf(cfg.spec.urdf_path, rpc::model::BaseType::kFixed);
  Eigen::VectorXd far = app.initial_q();
  far.array() += 2.0;
  auto* backend = dynamic_cast<MujocoBackend*>(&app.backend());
  ASSERT_NE(backend, nullptr);
  for (int k = 0; k < 200; ++k) {
    ASSERT_TRUE(app.core().accept_command(hold_command(far, 1e5, 0.0, app.seq(), app.utime())));
    app.tick();
    for (int j = 0; j < model.nv(); ++j) {
      const double lim = model.joints()[j].effort_limit;
      ASSERT_LE(std::abs(app.core().applied_tau()[j]), lim + 1e-12) << model.joints()[j].name;
    }
    for (int a = 0; a < backend->mj_model()->nu; ++a) {
      const double lim = backend->mj_model()->actuator_ctrlrange[2 * a + 1];
      ASSERT_LE(std::abs(backend->mj_data()->actuator_force[a]), lim + 1e-12);
    }
  }
  // The first joint is saturated: the 1e5 gain asks for far more than 87 N m.
  EXPECT_NEAR(std::abs(app.core().applied_tau()[0]), model.joints()[0].effort_limit, 1e-12);
}

TEST(SimBridgeCore, TimeoutNanAndEstopMeanDamping) {
  SimConfig cfg = config("arm_mujoco");
  cfg.command_timeout_s = 0.02;
  SimBridgeApp app(cfg);
  auto& core = app.core();
  EXPECT_EQ(core.mode(), BridgeMode::kNoCommand);
  const Eigen::VectorXd q0 = app.initial_q();
  ASSERT_TRUE(core.accept_command(hold_command(q0, 100, 5, app.seq(), app.utime())));
  app.tick();
  EXPECT_EQ(core.mode(), BridgeMode::kNormal);
  // No new command: after 20 ms of robot time the bridge damps.
  for (int k = 0; k < 25; ++k) app.tick();
  EXPECT_EQ(core.mode(), BridgeMode::kTimeout);
  EXPECT_EQ(core.damping_entries(), 1);
  // Damping torque -kd qd (qd measured before the step, within one step of core.qd()).
  const Eigen::VectorXd tau = core.applied_tau();
  EXPECT_LE((tau + cfg.damping_kd * core.qd()).norm(), 0.05 * (cfg.damping_kd * core.qd()).norm() + 1e-6);
  // A fresh valid command resumes.
  ASSERT_TRUE(core.accept_command(hold_command(q0, 100, 5, app.seq(), app.utime())));
  app.tick();
  EXPECT_EQ(core.mode(), BridgeMode::kNormal);
  // NaN is rejected, counted, and damps until the next valid command.
  auto bad = hold_command(q0, 100, 5, app.seq(), app.utime());
  bad.tau_ff[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(core.accept_command(bad));
  auto inf = hold_command(q0, 100, 5, app.seq(), app.utime());
  inf.kp[0] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(core.accept_command(inf));
  EXPECT_EQ(core.commands_rejected(), 2);
  app.tick();
  EXPECT_EQ(core.mode(), BridgeMode::kRejected);
  for (int j = 0; j < core.applied_tau().size(); ++j) EXPECT_TRUE(std::isfinite(core.applied_tau()[j]));
  auto wrong_size = hold_command(q0.head(3), 100, 5, app.seq(), app.utime());
  EXPECT_FALSE(core.accept_command(wrong_size));
  ASSERT_TRUE(core.accept_command(hold_command(q0, 100, 5, app.seq(), app.utime())));
  app.tick();
  EXPECT_EQ(core.mode(), BridgeMode::kNormal);
  // E-stop latches until released, whatever the commands say.
  core.set_estop(true);
  ASSERT_TRUE(core.accept_command(hold_command(q0, 100, 5, app.seq(), app.utime())));
  app.tick();
  EXPECT_EQ(core.mode(), BridgeMode::kEstop);
  core.set_estop(false);
  ASSERT_TRUE(core.accept_command(hold_command(q0, 100, 5, app.seq(), app.utime())));
  app.tick();
  EXPECT_EQ(core.mode(), BridgeMode::kNormal);
}

// The humanoid starts standing on its soles: right after start-up the feet
// carry the weight and nothing else touches the ground.
TEST(SimBridgeApp, HumanoidStartsOnTheGroundInItsPosture) {
  SimConfig cfg = config("humanoid_mujoco");
  SimBridgeApp app(cfg);
  const auto model = rpc::model::Model::from_urdf(cfg.spec.urdf_path, rpc::model::BaseType::kFloating);
  const Eigen::VectorXd q0 = app.initial_q();
  EXPECT_DOUBLE_EQ(q0[model.joint_index("l_knee_distal")], 0.35);
  // Stiff hold (kd below the explicit-PD stability bound 2 I/dt of the lightest joint).
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(app.core().accept_command(hold_command(q0, 2000, 10, app.seq(), app.utime())));
    app.tick();
  }
  rpc::ground_truth_t gt;
  app.fill_truth(gt);
  EXPECT_TRUE(gt.foot_contact[0]);
  EXPECT_TRUE(gt.foot_contact[1]);
  EXPECT_EQ(gt.num_other_contacts, 0);
  const double weight = model.total_mass() * 9.81;
  EXPECT_NEAR(gt.foot_force_world[0][2] + gt.foot_force_world[1][2], weight, 0.02 * weight);
  rpc::sensors_t s;
  app.fill_sensors(s);
  // Sole-frame wrenches: normal force up, CoP inside the 0.16 x 0.08 foot.
  for (int f = 0; f < 2; ++f) {
    const auto& w = s.foot_wrench[static_cast<std::size_t>(f)];
    ASSERT_GT(w[2], 0.0);
    EXPECT_LT(std::abs(-w[4] / w[2]), 0.08);
    EXPECT_LT(std::abs(w[3] / w[2]), 0.04);
  }
  EXPECT_NEAR(s.imu_accel[2], 9.81, 0.2);  // at rest: specific force = +g up
}

TEST(SimBridgeApp, DisturbancePushesTheBaseForItsDuration) {
  SimConfig cfg = config("humanoid_mujoco");
  SimBridgeApp app(cfg);
  rpc::wrench_disturbance_t d;
  d.body = "pelvis";
  d.force[1] = 100.0;
  d.duration = 0.05;
  std::string err;
  ASSERT_TRUE(app.apply_disturbance(d, &err)) << err;
  rpc::wrench_disturbance_t bad = d;
  bad.body = "no_such_link";
  EXPECT_FALSE(app.apply_disturbance(bad, &err));
  EXPECT_NE(err.find("no_such_link"), std::string::npos);
  const Eigen::VectorXd q0 = app.initial_q();
  for (int k = 0; k < 50; ++k) {
    app.core().accept_command(hold_command(q0, 400, 8, app.seq(), app.utime()));
    app.tick();
  }
  rpc::ground_truth_t gt;
  app.fill_truth(gt);
  EXPECT_GT(gt.com_vel[1], 0.02);  // pushed sideways
}

TEST(MujocoBackend, StepDoesNotAllocate) {
  SimConfig cfg = config("humanoid_mujoco");
  SimBridgeApp app(cfg);
  rpc::sensors_t s;
  rpc::ground_truth_t gt;
  app.fill_sensors(s);
  app.fill_truth(gt);
  const auto cmd = hold_command(app.initial_q(), 400, 8, 1, 0);
  rpc::test::AllocGuard guard;
  for (int k = 0; k < 100; ++k) {
    app.core().accept_command(cmd);
    app.tick();
    app.fill_sensors(s);
    app.fill_truth(gt);
  }
  EXPECT_EQ(guard.count(), 0u);
}
