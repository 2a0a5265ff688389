// MuJoCo backend and SimRobot (lib/sim), in process: free fall matches g, the arm holds a pose
// with the steady-state error gravity/kp predicts, effort limits hold, the humanoid starts on the
// ground in its posture, scheduled pushes act from their start time for their duration, and the
// physics tick allocates nothing. (The command policy is tests/bridge.)
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "alloc_counter.hpp"
#include "rpc/model/dynamics.hpp"
#include "rpc/model/model.hpp"
#include "rpc/sim/mujoco_backend.hpp"
#include "rpc/sim/sim_robot.hpp"
#include "rpc/sim/terrain.hpp"

using namespace rpc::sim;

namespace {

SimConfig config(const std::string& name) {
  const auto c = rpc::config::Config::load("config/sim/" + name + ".yaml");
  return load_sim_config(c, rpc::robot::load_robot_of(c));
}

rpc::interface::JointTargets hold(const Eigen::VectorXd& q, double kp, double kd) {
  rpc::interface::JointTargets t;
  t.resize(static_cast<int>(q.size()));
  t.q_des = q;
  t.kp.setConstant(kp);
  t.kd.setConstant(kd);
  return t;
}

// Steps `n` ticks holding `t`; returns the robot time reached.
int64_t run(SimRobot& r, const rpc::interface::JointTargets& t, int n, int64_t utime = 0) {
  for (int k = 0; k < n; ++k, utime += 1000) r.step(t, utime);
  return utime;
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
    const Eigen::VectorXd q0 = cfg.initial_q;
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
  SimRobot r(cfg);
  const Eigen::VectorXd q_des = cfg.initial_q;
  const double kp = 200.0;
  run(r, hold(q_des, kp, 20.0), 5000);
  const auto model = rpc::model::Model::from_urdf(cfg.spec.urdf_path, rpc::model::BaseType::kFixed);
  rpc::model::Data data(model);
  const Eigen::VectorXd q = r.q();
  const Eigen::VectorXd g = rpc::model::generalized_gravity(model, data, q);
  double max_g = 0.0;
  for (int j = 0; j < q.size(); ++j) {
    // 6 significant digits of MJCF masses: relative error ~1e-6 of g/kp.
    EXPECT_NEAR(q_des[j] - q[j], g[j] / kp, 1e-5 + 1e-4 * std::abs(g[j] / kp)) << model.joints()[j].name;
    max_g = std::max(max_g, std::abs(g[j]));
  }
  EXPECT_GT(max_g, 1.0) << "the pose must load the joints for the test to mean something";
  EXPECT_LT(r.qd().norm(), 1e-4);
}

TEST(MujocoBackend, EffortLimitsAreNeverExceeded) {
  SimConfig cfg = config("arm_mujoco");
  SimRobot r(cfg);
  const auto model = rpc::model::Model::from_urdf(cfg.spec.urdf_path, rpc::model::BaseType::kFixed);
  Eigen::VectorXd far = cfg.initial_q;
  far.array() += 2.0;
  auto* backend = dynamic_cast<MujocoBackend*>(&r.backend());
  ASSERT_NE(backend, nullptr);
  const auto t = hold(far, 1e5, 0.0);
  for (int k = 0; k < 200; ++k) {
    r.step(t, 1000 * k);
    for (int j = 0; j < model.nv(); ++j) {
      const double lim = model.joints()[j].effort_limit;
      ASSERT_LE(std::abs(r.applied_tau()[j]), lim + 1e-12) << model.joints()[j].name;
    }
    for (int a = 0; a < backend->mj_model()->nu; ++a) {
      const double lim = backend->mj_model()->actuator_ctrlrange[2 * a + 1];
      ASSERT_LE(std::abs(backend->mj_data()->actuator_force[a]), lim + 1e-12);
    }
  }
  // The first joint is saturated: the 1e5 gain asks for far more than 87 N m.
  EXPECT_NEAR(std::abs(r.applied_tau()[0]), model.joints()[0].effort_limit, 1e-12);
}

// Damping targets (kp 0, kd_damp, q_des = q) give tau = -kd_damp qd exactly (the bridge policy's
// damping law as the simulator applies it).
TEST(SimRobot, DampingTargetsGiveMinusKdTimesRate) {
  SimConfig cfg = config("arm_mujoco");
  SimRobot r(cfg);
  run(r, hold(cfg.initial_q + Eigen::VectorXd::Constant(cfg.initial_q.size(), 0.3), 50.0, 1.0), 50);
  ASSERT_GT(r.qd().norm(), 0.05) << "moving, so damping has something to act on";
  rpc::interface::JointTargets d = hold(r.q(), 0.0, 2.0);
  const Eigen::VectorXd qd_before = r.qd();
  r.step(d, 50000);
  const Eigen::VectorXd expected = (-2.0 * qd_before).cwiseMax(-cfg.effort_limit).cwiseMin(cfg.effort_limit);
  EXPECT_LT((r.applied_tau() - expected).norm(), 1e-12);
}

TEST(SimRobot, HumanoidStartsOnTheGroundInItsPosture) {
  SimConfig cfg = config("humanoid_mujoco");
  SimRobot r(cfg);
  const auto model = rpc::model::Model::from_urdf(cfg.spec.urdf_path, rpc::model::BaseType::kFloating);
  const Eigen::VectorXd q0 = cfg.initial_q;
  EXPECT_DOUBLE_EQ(q0[model.joint_index("l_knee_distal")], 0.35);
  EXPECT_DOUBLE_EQ(q0[model.joint_index("l_knee_proximal")], 0.35) << "the coupled joint follows";
  // Stiff hold (kd below the explicit-PD stability bound 2 I/dt of the lightest joint).
  run(r, hold(q0, 2000, 10), 300);
  rpc::interface::GroundTruth gt;
  gt.resize(2);
  r.read_truth(gt);
  EXPECT_TRUE(gt.foot_contact[0]);
  EXPECT_TRUE(gt.foot_contact[1]);
  EXPECT_EQ(gt.num_other_contacts, 0);
  const double weight = model.total_mass() * 9.81;
  EXPECT_NEAR(gt.foot_force_W(2, 0) + gt.foot_force_W(2, 1), weight, 0.02 * weight);
  rpc::interface::SensorData s;
  s.resize(r.num_joints(), 2);
  r.read(s);
  // Sole-frame wrenches: normal force up, CoP inside the 0.16 x 0.08 foot.
  for (int f = 0; f < 2; ++f) {
    const auto w = s.foot_wrench_S.col(f);
    ASSERT_GT(w[2], 0.0);
    EXPECT_LT(std::abs(-w[4] / w[2]), 0.08);
    EXPECT_LT(std::abs(w[3] / w[2]), 0.04);
  }
  EXPECT_NEAR(s.imu_accel_I.z(), 9.81, 0.2);  // at rest: specific force = +g up
}

// The payload scene option (issue 17): a 2 kg cube welded to the right hand in the simulated
// robot only. Standing, the feet carry the robot's weight plus the payload's, in both engines
// (2 % of the robot's weight is 8 N, the payload weighs 19.6 N); a link the URDF does not have is
// an error naming the config key.
TEST(SimRobot, PayloadWeighsOnTheFeetInBothEngines) {
  for (const char* engine : {"humanoid_mujoco", "humanoid_ode"}) {
    SimConfig cfg = config(engine);
    cfg.payload.link = "r_hand";
    cfg.payload.mass = 2.0;
    cfg.payload.offset = Eigen::Vector3d(0.0, 0.0, -0.1);
    SimRobot r(cfg);
    const auto model = rpc::model::Model::from_urdf(cfg.spec.urdf_path, rpc::model::BaseType::kFloating);
    run(r, hold(cfg.initial_q, 2000, 10), 500);
    rpc::interface::GroundTruth gt;
    gt.resize(2);
    r.read_truth(gt);
    const double weight = (model.total_mass() + 2.0) * 9.81;
    EXPECT_NEAR(gt.foot_force_W(2, 0) + gt.foot_force_W(2, 1), weight, 0.01 * weight) << engine;
    EXPECT_EQ(gt.num_other_contacts, 0) << engine << ": the payload has no collision geometry";
    cfg.payload.link = "no_such_link";
    try {
      SimRobot bad(cfg);
      ADD_FAILURE() << "accepted a payload on a missing link";
    } catch (const rpc::config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("payload.link"), std::string::npos) << e.what();
    }
  }
}

// The terrain scene option (issue 17): every box's top face lies on the profile (closed form), and
// the box reaches below the ground, so the surface has no gap at a join.
TEST(Terrain, BoxTopFacesLieOnTheProfile) {
  TerrainProfile p;
  const double rise = 0.8 * std::tan(5.0 * M_PI / 180.0);
  p.points = {{1.0, 0.0}, {1.8, rise}, {2.4, rise}, {3.2, 0.0}, {4.0, 0.0}, {4.0, 0.02}, {4.6, 0.02}, {4.6, 0.0}};
  const std::vector<TerrainBox> boxes = terrain_boxes(p);
  ASSERT_EQ(boxes.size(), 4u) << "ramp up, plateau, ramp down, step";
  for (const TerrainBox& b : boxes) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(b.pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
    for (double u : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
      const Eigen::Vector3d top = b.center + R * Eigen::Vector3d(u * b.half_size.x(), 0.0, b.half_size.z());
      EXPECT_NEAR(top.z(), terrain_height(p, top.x(), 0.0), 1e-12) << "x " << top.x();
      const Eigen::Vector3d bottom = b.center + R * Eigen::Vector3d(u * b.half_size.x(), 0.0, -b.half_size.z());
      EXPECT_LT(bottom.z(), -0.05);
    }
  }
  EXPECT_NEAR(boxes[0].pitch, -5.0 * M_PI / 180.0, 1e-12) << "rising towards +x";
  EXPECT_DOUBLE_EQ(terrain_height(p, 0.5, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(terrain_height(p, 4.0, 0.0), 0.02) << "a vertical step: the higher side";
  EXPECT_DOUBLE_EQ(terrain_height(p, 2.0, 2.0), 0.0) << "beside the terrain";
  TerrainProfile bad = p;
  bad.points[3].x() = 1.5;
  EXPECT_THROW(terrain_boxes(bad), std::invalid_argument);
}

// The robot stands on a 0.1 m plateau in both engines exactly as on the flat ground, 0.1 m higher:
// the feet carry its weight, no other body touches, and after 0.5 s the base is 0.1 m above where
// it is on the flat ground to 1 mm (the joints' sag under kp is the same on both); a profile whose
// x decreases is an error naming the key.
TEST(SimRobot, StandsOnTerrainInBothEngines) {
  for (const char* engine : {"humanoid_mujoco", "humanoid_ode"}) {
    double z_flat = 0.0;
    for (const bool plateau : {false, true}) {
      SimConfig cfg = config(engine);
      if (plateau) {
        cfg.terrain.points = {{-1.0, 0.0}, {-1.0, 0.1}, {1.0, 0.1}, {1.0, 0.0}};
        cfg.spec.terrain = terrain_boxes(cfg.terrain);
      }
      SimRobot r(cfg);
      run(r, hold(cfg.initial_q, 2000, 10), 500);
      rpc::interface::GroundTruth gt;
      gt.resize(2);
      r.read_truth(gt);
      if (!plateau) {
        z_flat = gt.base_pos_W.z();
        continue;
      }
      const auto model = rpc::model::Model::from_urdf(cfg.spec.urdf_path, rpc::model::BaseType::kFloating);
      const double weight = model.total_mass() * 9.81;
      EXPECT_NEAR(gt.foot_force_W(2, 0) + gt.foot_force_W(2, 1), weight, 0.02 * weight) << engine;
      EXPECT_TRUE(gt.foot_contact[0] && gt.foot_contact[1]) << engine;
      EXPECT_EQ(gt.num_other_contacts, 0) << engine;
      EXPECT_NEAR(gt.base_pos_W.z() - z_flat, 0.1, 0.001) << engine << ": standing on the box";
    }
  }
  const auto c = rpc::config::Config::from_string(
      "robot: humanoid\nengine: mujoco\nterrain: {profile: [[1, 0], [0.5, 0.1]]}\n", "scene.yaml");
  try {
    load_sim_config(c, rpc::robot::load_robot("humanoid"));
    ADD_FAILURE() << "accepted a profile whose x decreases";
  } catch (const rpc::config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("terrain.profile"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scene.yaml"), std::string::npos) << e.what();
  }
}

// A push starts at its effect time (not at reception) and lasts its duration of robot time.
TEST(SimRobot, PushActsFromItsStartTimeForItsDuration) {
  SimConfig cfg = config("humanoid_mujoco");
  SimRobot r(cfg);
  Push p;
  p.body = "pelvis";
  p.force_W = Eigen::Vector3d(0, 100.0, 0);
  p.start_utime = 20000;
  p.duration = 0.05;
  std::string err;
  ASSERT_TRUE(r.push(p, &err)) << err;
  Push bad = p;
  bad.body = "no_such_link";
  EXPECT_FALSE(r.push(bad, &err));
  EXPECT_NE(err.find("no_such_link"), std::string::npos);
  bad = p;
  bad.force_W.x() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(r.push(bad, &err));
  rpc::interface::GroundTruth gt;
  gt.resize(2);
  const auto t = hold(cfg.initial_q, 400, 8);
  run(r, t, 20);  // before the start: no push
  r.read_truth(gt);
  EXPECT_LT(std::abs(gt.com_vel_W.y()), 0.005);
  run(r, t, 50, 20000);  // during
  r.read_truth(gt);
  EXPECT_GT(gt.com_vel_W.y(), 0.02) << "pushed sideways";
}

TEST(MujocoBackend, StepDoesNotAllocate) {
  SimConfig cfg = config("humanoid_mujoco");
  SimRobot r(cfg);
  rpc::interface::SensorData s;
  s.resize(r.num_joints(), 2);
  rpc::interface::GroundTruth gt;
  gt.resize(2);
  const auto t = hold(cfg.initial_q, 400, 8);
  r.read(s);
  r.read_truth(gt);
  rpc::test::AllocGuard guard;
  for (int k = 0; k < 100; ++k) {
    r.step(t, 1000 * k);
    r.read(s);
    r.read_truth(gt);
  }
  EXPECT_EQ(guard.count(), 0u);
}
