// VI-MPC: the predicted inertias against lib/model's I_g, and the variable-inertia MPC
// against the fixed-inertia MPC on a humanoid manoeuvre whose inertia changes (arms swinging
// out and back while walking and turning).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mpc_fixtures.hpp"
#include "rpc/model/centroidal.hpp"
#include "rpc/mpc/inertia_predictor.hpp"
#include "rpc/mpc/locomotion_mpc.hpp"
#include "srbd_sim.hpp"

namespace rpc::mpc {
namespace {

TEST(InertiaPredictor, EqualsTheCentroidalInertiaOfTheModel) {
  for (const test::RobotFixture& robot : {test::humanoid(), test::quadruped()}) {
    const rpc::model::Model& model = robot.rs->model();
    InertiaPredictor predictor(model);
    rpc::model::Data data(model);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd q = robot.q;
      for (int j = 7; j < model.nq(); ++j) q(j) += 0.5 * U(rng);
      const Eigen::Vector3d rpy(0.2 * U(rng), 0.2 * U(rng), 3.0 * U(rng));
      const Eigen::Quaterniond quat(rotation_from_rpy(rpy));
      q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
      q.head<3>() << U(rng), U(rng), 1.0;  // the base position does not matter
      rpc::model::centroidal_momentum(model, data, q, Eigen::VectorXd::Zero(model.nv()));
      const Eigen::Matrix3d I_g = data.I_g.bottomRightCorner<3, 3>();
      const Eigen::Matrix3d& I = predictor.compute(rpy, q.tail(model.nq() - 7));
      EXPECT_LE((I - I_g).norm(), 1e-12 * I_g.norm()) << model.name() << " trial " << trial;
    }
  }
}

TEST(InertiaPredictor, FillsEveryStepOfTheHorizonAtItsReferenceOrientation) {
  const test::RobotFixture robot = test::humanoid();
  const MpcConfig cfg = test::humanoid_mpc_config(robot);
  MpcProblem p(cfg);
  p.x0.segment<3>(kTheta) << 0.05, -0.02, 0.3;
  for (int k = 0; k < cfg.horizon; ++k) p.x_ref.col(k).segment<3>(kTheta) << 0, 0, 0.3 + 0.1 * k;
  InertiaPredictor predictor(robot.rs->model());
  Eigen::MatrixXd joints(predictor.num_joints(), cfg.horizon + 1);
  for (int k = 0; k <= cfg.horizon; ++k) joints.col(k) = robot.q.tail(predictor.num_joints());
  joints.row(robot.rs->model().joints()[robot.rs->model().joint_index("l_shoulder_roll")].idx_q - 7)
      .setLinSpaced(cfg.horizon + 1, 0.2, 1.4);
  predictor.fill(joints, p);
  InertiaPredictor check(robot.rs->model());
  for (int k = 0; k <= cfg.horizon; ++k) {
    const Eigen::Vector3d rpy = k == 0 ? Eigen::Vector3d(p.x0.segment<3>(kTheta))
                                       : Eigen::Vector3d(p.x_ref.col(k - 1).segment<3>(kTheta));
    EXPECT_LE((p.inertia[static_cast<std::size_t>(k)] - check.compute(rpy, joints.col(k))).norm(),
              1e-14);
  }
  // The arm going out raises the inertia about the vertical axis.
  EXPECT_GT(p.inertia.back()(2, 2), p.inertia.front()(2, 2) + 0.05);
}

// ---------------------------------------------------------------------------------------
// Manoeuvre: the humanoid walks (0.3 m/s, alternating single / double support) and turns
// (0.6 rad/s) while both arms swing out sideways and back (shoulder roll 0.2 -> 1.5 rad,
// period 1.2 s). The plant's inertia follows the arms exactly (I_B(t) from the model).
// Variants: fixed nominal inertia (arms down, Di Carlo), fixed current inertia (the inertia
// at the MPC tick held over the horizon), VI-MPC (the inertia at the predicted arm
// configuration of every step).
enum class InertiaModel { FixedNominal, FixedCurrent, Variable };

struct ViErrors {
  double yaw_rate = 0.0, roll = 0.0, pitch = 0.0, height = 0.0, velocity = 0.0;  // RMS
  double mean_vx = 0.0, mean_vy = 0.0, mean_yaw_rate = 0.0;
  int failed = 0;
};

ViErrors run_humanoid(InertiaModel model, double yaw_rate = 0.6, bool arms_swing = true) {
  const test::RobotFixture robot = test::humanoid();
  const test::ArmSwing arms(robot, arms_swing);
  const LocomotionMpcConfig cfg = test::humanoid_locomotion_config(robot);
  InertiaPredictor body(robot.rs->model());  // the plant's inertia (base axes: rpy = 0)
  InertiaPredictor predictor(robot.rs->model());
  SwingConfig swing;
  swing.apex_height = 0.05;
  test::StandingRig rig(robot, cfg, GaitTable::biped_walk(0.3, 0.1), swing, [&](double t) {
    return Eigen::Matrix3d(body.compute(Eigen::Vector3d::Zero(), arms.joints(t)));
  });
  if (model != InertiaModel::FixedNominal) rig.loco.use_inertia_predictor(&predictor);
  Eigen::MatrixXd plan(arms.nj, cfg.mpc.horizon + 1);
  const auto command = [yaw_rate](double t) {
    const double s = std::min(1.0, t / 0.5);
    return VelocityCommand{0.3 * s, 0.0, yaw_rate * s};
  };
  test::ClosedLoop loop{rig.plant, rig.feet, rig.loco, command,
                        [&](double t) -> const Eigen::MatrixXd* {
                          // Variable: the arms' future; current: today's held over the horizon.
                          arms.plan(t, model == InertiaModel::Variable ? cfg.mpc.dt : 0.0, plan);
                          return &plan;
                        }};
  ViErrors e;
  int samples = 0;
  loop.run(0.0, 4.1, [&](double t) {
    const Eigen::Vector3d rpy = rig.plant.rpy(), w = rig.plant.omega();
    if (t < 1.1) return;  // after the ramp and the first arm half-swing
    const VelocityCommand c = command(t);
    const Eigen::Vector3d v_H = rotation_z(rpy.z()).transpose() * rig.plant.v();
    e.yaw_rate += std::pow(w.z() - c.yaw_rate, 2);
    e.roll += rpy.x() * rpy.x();
    e.pitch += rpy.y() * rpy.y();
    e.height += std::pow(rig.plant.p().z() - robot.com.z(), 2);
    e.velocity += std::pow(v_H.x() - c.vx, 2) + std::pow(v_H.y() - c.vy, 2);
    e.mean_vx += v_H.x();
    e.mean_vy += v_H.y();
    e.mean_yaw_rate += w.z();
    ++samples;
  });
  for (double* x : {&e.yaw_rate, &e.roll, &e.pitch, &e.height, &e.velocity}) {
    *x = std::sqrt(*x / samples);
  }
  for (double* x : {&e.mean_vx, &e.mean_vy, &e.mean_yaw_rate}) *x /= samples;
  e.failed = loop.failed_solves;
  return e;
}

TEST(HumanoidWalking, WrenchMpcTracksVelocityAndYawRate) {
  for (const double yaw_rate : {0.0, 0.6}) {
    const ViErrors r = run_humanoid(InertiaModel::FixedNominal, yaw_rate, false);
    std::printf(
        "humanoid walk 0.3 m/s, %.1f rad/s: mean v_H (%.3f, %.3f) m/s, mean yaw rate %.3f "
        "rad/s, RMS roll %.4f pitch %.4f rad\n",
        yaw_rate, r.mean_vx, r.mean_vy, r.mean_yaw_rate, r.roll, r.pitch);
    EXPECT_EQ(r.failed, 0);
    EXPECT_NEAR(r.mean_vx, 0.3, 0.03);
    EXPECT_NEAR(r.mean_vy, 0.0, 0.03);
    EXPECT_NEAR(r.mean_yaw_rate, yaw_rate, 0.05);
    EXPECT_LT(r.roll, 0.03);
    EXPECT_LT(r.pitch, 0.03);
  }
}

TEST(ViMpc, TracksBetterThanFixedInertiaWhenTheArmsSwingWhileTurning) {
  const ViErrors nominal = run_humanoid(InertiaModel::FixedNominal);
  const ViErrors current = run_humanoid(InertiaModel::FixedCurrent);
  const ViErrors vi = run_humanoid(InertiaModel::Variable);
  std::printf(
      "| inertia model | RMS yaw-rate error [rad/s] | RMS roll [rad] | RMS pitch [rad] | RMS "
      "height error [m] | RMS velocity error [m/s] | failed solves "
      "|\n|---|---:|---:|---:|---:|---:|---:|\n");
  const std::pair<const char*, const ViErrors*> rows[] = {
      {"fixed, nominal (arms down)", &nominal},
      {"fixed, current (held over the horizon)", &current},
      {"VI-MPC (predicted arm configurations)", &vi}};
  for (const auto& [name, r] : rows) {
    std::printf("| %s | %.4f | %.4f | %.4f | %.4f | %.4f | %d |\n", name, r->yaw_rate, r->roll,
                r->pitch, r->height, r->velocity, r->failed);
  }
  for (const auto& [name, r] : rows) EXPECT_EQ(r->failed, 0) << name;
  EXPECT_LT(vi.yaw_rate, nominal.yaw_rate);
  EXPECT_LT(vi.yaw_rate, current.yaw_rate);
  EXPECT_LT(vi.roll, 0.05);
  EXPECT_LT(vi.pitch, 0.05);
}

}  // namespace
}  // namespace rpc::mpc
