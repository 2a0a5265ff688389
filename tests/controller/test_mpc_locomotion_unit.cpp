// MPCLocomotion in process (quadruped, config/controller/quadruped.yaml; the humanoid below): mpc-start from
// Balance only, mpc-velocity / increments clamped to the limits, the gait starts (feet swing,
// MPC updates at the configured rate), mpc-stop sets the feet down and returns to Balance, and
// no MPC tick allocates (transitions, MPC solves, lift-offs and touchdowns included). The robot
// is held still (the feet's touchdown comes from the height criterion).
#include <gtest/gtest.h>

#include <fstream>

#include "alloc_counter.hpp"
#include "rpc/config/config.hpp"
#include "rpc/controller/control_architecture.hpp"
#include "rpc/controller/interrupt_handler.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/mpc/reference.hpp"

using namespace rpc::controller;

namespace {
const std::string kRoot = RPC_SOURCE_DIR;

void standing_quadruped(const ControlArchitecture& arch, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  const auto& model = arch.robot().model();
  q = rpc::model::neutral_configuration(model);
  for (const auto& [name, value] : arch.config().nominal_posture) {
    q[model.joints()[static_cast<std::size_t>(model.joint_index(name))].idx_q] = value;
  }
  rpc::model::Data d(model);
  rpc::model::forward_kinematics(model, d, q);
  q[2] = 0.02 - d.X_WF[static_cast<std::size_t>(model.frame_index("fl_foot"))].p.z();
  v = Eigen::VectorXd::Zero(model.nv());
}
}  // namespace

// `ticks` controller ticks from t (advanced by 1 ms each), adding their allocations to
// `allocations`; a tick that allocates is a failure naming its time and state.
void run_ticks(ControlArchitecture& arch, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double& t, int ticks,
               std::size_t& allocations) {
  for (int k = 0; k < ticks; ++k, t += 0.001) {
    rpc::test::AllocGuard guard;
    arch.update(t, q, v);
    allocations += guard.count();
    if (guard.count() != 0) ADD_FAILURE() << "allocation at t = " << t << " in " << arch.locomotion().current_name();
  }
}

TEST(MpcLocomotion, StartVelocityStopAndNoAllocation) {
  ControlArchitecture arch(load_controller_config(kRoot + "/config/controller/quadruped.yaml"));
  ASSERT_NE(arch.mpc(), nullptr);
  InterruptHandler ih(arch);
  Eigen::VectorXd q, v;
  standing_quadruped(arch, q, v);
  const char* reason = "";
  double t = 0.0;
  const double vel[3] = {0.5, 0.0, 0.0};
  for (int k = 0; k < 100; ++k, t += 0.001) arch.update(t, q, v);
  EXPECT_FALSE(ih.handle("mpc-start", t, &reason)) << "only from Balance";
  for (int k = 0; k < 1200; ++k, t += 0.001) arch.update(t, q, v);
  ASSERT_EQ(arch.locomotion().current_name(), "Balance");
  EXPECT_FALSE(ih.handle("mpc-stop", t, &reason));
  EXPECT_STREQ(reason, "MPC locomotion is not running");
  EXPECT_FALSE(ih.handle("mpc-velocity", vel, 3, t, &reason));
  ASSERT_TRUE(ih.handle("mpc-start", t, &reason)) << reason;
  std::size_t allocations = 0;
  auto run = [&](int ticks) { run_ticks(arch, q, v, t, ticks, allocations); };
  run(10);
  EXPECT_EQ(arch.locomotion().current_name(), "MPCLocomotion");
  EXPECT_TRUE(ih.handle("mpc-velocity", vel, 3, t, &reason)) << reason;
  const double too_fast[3] = {5.0, 0.0, 0.0};
  EXPECT_TRUE(ih.handle("mpc-velocity", too_fast, 3, t, &reason));
  EXPECT_NE(std::string(reason).find("clamped"), std::string::npos);
  EXPECT_DOUBLE_EQ(arch.mpc()->velocity_target().x(), 1.0) << "mpc.velocity.max";
  EXPECT_TRUE(ih.handle("mpc-velocity", vel, 3, t, &reason));
  const double dyaw[3] = {0.0, 0.0, 0.1};
  EXPECT_TRUE(ih.handle("mpc-yaw-up", dyaw, 3, t, &reason));
  EXPECT_NEAR(arch.mpc()->velocity_target().z(), 0.1, 1e-12);
  EXPECT_FALSE(ih.handle("mpc-velocity", vel, 2, t, &reason)) << "three values";
  const int64_t updates0 = arch.mpc()->mpc_updates();
  bool swung = false;
  for (int k = 0; k < 600; ++k) {
    run(1);
    for (int c = 0; c < 4; ++c) swung = swung || !arch.mpc()->foot_in_contact(c);
  }
  EXPECT_TRUE(swung) << "the trot lifted a foot";
  EXPECT_NEAR(static_cast<double>(arch.mpc()->mpc_updates() - updates0), 600.0 / 30.0, 1.5) << "33 Hz";
  EXPECT_EQ(arch.mpc()->mpc_failures(), 0);
  EXPECT_NEAR(arch.mpc()->velocity_command().x(), 0.5, 1e-9) << "ramped to the target";
  EXPECT_GT(arch.mpc()->last_solve_us(), 0.0);
  EXPECT_TRUE(ih.handle("mpc-stop", t, &reason));
  for (int k = 0; k < 2000 && arch.locomotion().current_name() != "Balance"; ++k) run(1);
  EXPECT_EQ(arch.locomotion().current_name(), "Balance");
  for (int c = 0; c < 4; ++c) {
    EXPECT_TRUE(arch.tci().contacts()[static_cast<std::size_t>(c)]->active());
    EXPECT_FALSE(arch.tci().task(arch.mpc()->config().feet[static_cast<std::size_t>(c)].pos_task).enabled());
  }
  run(100);
  EXPECT_EQ(allocations, 0u) << "MPC ticks, transitions included";
  EXPECT_EQ(arch.wbc_failures(), 0);
  // again: a second start / stop cycle
  ASSERT_TRUE(ih.handle("mpc-start", t, &reason)) << reason;
  run(400);
  EXPECT_TRUE(ih.handle("balance", t, &reason)) << "balance stops the MPC too";
  for (int k = 0; k < 2000 && arch.locomotion().current_name() != "Balance"; ++k) run(1);
  EXPECT_EQ(arch.locomotion().current_name(), "Balance");
  EXPECT_EQ(allocations, 0u);
}

// The humanoid held still with its soles on the ground, through StandUp into Balance.
void balance_humanoid(ControlArchitecture& arch, Eigen::VectorXd& q, Eigen::VectorXd& v, double& t) {
  const auto& model = arch.robot().model();
  q = rpc::model::neutral_configuration(model);
  for (const auto& [name, value] : arch.config().nominal_posture) {
    q[model.joints()[static_cast<std::size_t>(model.joint_index(name))].idx_q] = value;
  }
  for (const char* p : {"l_knee_proximal", "r_knee_proximal"}) {  // the rolling knee's coupling
    q[model.joints()[static_cast<std::size_t>(model.joint_index(p))].idx_q] = 0.35;
  }
  rpc::model::Data d(model);
  rpc::model::forward_kinematics(model, d, q);
  q[2] = -d.X_WF[static_cast<std::size_t>(model.frame_index("l_foot_contact"))].p.z();
  v = Eigen::VectorXd::Zero(model.nv());
  for (int k = 0; k < 1300; ++k, t += 0.001) arch.update(t, q, v);
  ASSERT_EQ(arch.locomotion().current_name(), "Balance");
}

// The humanoid (IHWBC, surface feet, biped_walk): held still with the soles on the ground,
// mpc-start, 0.3 m/s, a foot swings with its position and orientation tasks, the sole wrenches
// reach the contacts as desired wrenches (6-D), mpc-stop back to Balance, nothing allocates.
TEST(MpcLocomotion, HumanoidWalksWithSoleWrenchesAndNoAllocation) {
  ControlArchitecture arch(load_controller_config(kRoot + "/config/controller/humanoid.yaml"));
  ASSERT_NE(arch.mpc(), nullptr);
  InterruptHandler ih(arch);
  Eigen::VectorXd q, v;
  double t = 0.0;
  ASSERT_NO_FATAL_FAILURE(balance_humanoid(arch, q, v, t));
  const char* reason = "";
  ASSERT_TRUE(ih.handle("mpc-start", t, &reason)) << reason;
  std::size_t allocations = 0;
  auto run = [&](int ticks) { run_ticks(arch, q, v, t, ticks, allocations); };
  run(10);
  EXPECT_EQ(arch.locomotion().current_name(), "MPCLocomotion");
  const double vel[3] = {0.3, 0.0, 0.0};
  EXPECT_TRUE(ih.handle("mpc-velocity", vel, 3, t, &reason)) << reason;
  bool swung = false, ori_on = false;
  double max_moment = 0.0;
  for (int k = 0; k < 1500; ++k) {
    run(1);
    for (int c = 0; c < 2; ++c) {
      const auto& f = arch.mpc()->config().feet[static_cast<std::size_t>(c)];
      if (!arch.mpc()->foot_in_contact(c)) {
        swung = true;
        ori_on = ori_on || arch.tci().task(f.ori_task).enabled();
      }
      const auto& F = arch.tci().contacts()[static_cast<std::size_t>(c)]->desired_force();
      ASSERT_EQ(F.size(), 6);
      max_moment = std::max(max_moment, F.tail<3>().cwiseAbs().maxCoeff());
    }
  }
  EXPECT_TRUE(swung) << "biped_walk lifted a foot";
  EXPECT_TRUE(ori_on) << "the swing sole's orientation task";
  EXPECT_GT(max_moment, 0.0) << "the MPC's sole moments reach the contacts";
  EXPECT_EQ(arch.mpc()->mpc_failures(), 0);
  EXPECT_TRUE(ih.handle("mpc-stop", t, &reason));
  for (int k = 0; k < 4000 && arch.locomotion().current_name() != "Balance"; ++k) run(1);
  EXPECT_EQ(arch.locomotion().current_name(), "Balance");
  for (int c = 0; c < 2; ++c) EXPECT_TRUE(arch.tci().contacts()[static_cast<std::size_t>(c)]->active());
  run(100);
  EXPECT_EQ(allocations, 0u) << "MPC ticks, transitions included";
}

// VI-MPC (mpc.inertia predicted): during posture-arms_out the MPC's inertia grows along the
// horizon by the joint task's planned arm motion (the robot is held still, so the measured arms
// stay down: step 0 is the inertia now); once the posture's curve has ended every step's inertia
// is today's again; walking, the legs' predicted joints (inverse kinematics of the feet's plans)
// keep a stance foot where it stands; nothing allocates.
TEST(MpcLocomotion, ViMpcPredictsTheInertiaOfThePlannedArmAndLegMotion) {
  ControllerConfig cfg = load_controller_config(kRoot + "/config/controller/humanoid.yaml");
  cfg.mpc.predicted_inertia = true;
  ControlArchitecture arch(cfg);
  InterruptHandler ih(arch);
  Eigen::VectorXd q, v;
  double t = 0.0;
  ASSERT_NO_FATAL_FAILURE(balance_humanoid(arch, q, v, t));
  const char* reason = "";
  ASSERT_TRUE(ih.handle("mpc-start", t, &reason)) << reason;
  std::size_t allocations = 0;
  run_ticks(arch, q, v, t, 100, allocations);
  const auto& inertia = arch.mpc()->mpc().problem().inertia;
  const double izz_now = inertia.front()(2, 2);
  EXPECT_NEAR(inertia.back()(2, 2), izz_now, 1e-9) << "no planned motion: the same inertia over the horizon";
  const std::string out = "posture-arms_out";
  ASSERT_TRUE(ih.handle(out, t, &reason)) << reason;
  run_ticks(arch, q, v, t, 120, allocations);  // 0.12 s into the 0.6 s curve, past an MPC update
  const double izz_end = inertia.back()(2, 2);   // 0.6 s ahead: the arms out
  std::printf("VI-MPC inertia I_zz: now %.3f kg m^2, predicted at the horizon's end %.3f kg m^2\n", izz_now,
              izz_end);
  EXPECT_NEAR(inertia.front()(2, 2), izz_now, 1e-6) << "step 0: the measured joints";
  EXPECT_GT(izz_end, izz_now + 0.3) << "shoulder roll 0.15 -> 1.5 rad roughly doubles I_zz";
  for (std::size_t k = 1; k < inertia.size(); ++k) EXPECT_GE(inertia[k](2, 2), inertia[k - 1](2, 2) - 1e-9) << k;
  run_ticks(arch, q, v, t, 600, allocations);  // the curve has ended
  EXPECT_NEAR(inertia.back()(2, 2), izz_now, 1e-6) << "nothing planned any more";
  // Walking: the legs are predicted by inverse kinematics; a stance foot stays where it stands
  // relative to the base moved by the command, and a swinging leg moves.
  const double vel[3] = {0.3, 0.0, 0.0};
  ASSERT_TRUE(ih.handle("mpc-velocity", vel, 3, t, &reason)) << reason;
  const MpcCoordinator& mpc = *arch.mpc();
  const auto& model = arch.robot().model();
  const int nj = model.nq() - 7;
  rpc::model::Data d(model);
  bool checked = false;
  double worst_stance = 0.0, swing_motion = 0.0;
  for (int k = 0; k < 2000 && !checked; ++k) {
    const int64_t updates = mpc.mpc_updates();
    run_ticks(arch, q, v, t, 1, allocations);
    if (mpc.mpc_updates() == updates || mpc.foot_in_contact(0) == mpc.foot_in_contact(1)) continue;
    const Eigen::MatrixXd& plan = mpc.joint_plan();
    const int N = static_cast<int>(plan.cols()) - 1;
    const double tau = N * mpc.config().dt;
    const rpc::mpc::VelocityCommand cmd{mpc.velocity_command().x(), mpc.velocity_command().y(),
                                        mpc.velocity_command().z()};
    Eigen::VectorXd q_N = q;  // the base moved by the command (yaw 0, held still: no yaw rate)
    q_N.head<3>() += rpc::mpc::heading_displacement(cmd, 0.0, tau);
    q_N.tail(nj) = plan.col(N);
    rpc::model::forward_kinematics(model, d, q_N);
    for (int c = 0; c < 2; ++c) {
      const std::string& frame = arch.config().contacts[static_cast<std::size_t>(c)].frame;
      const Eigen::Vector3d now = arch.robot().frame_pose(arch.robot().tracked_index(frame)).p;
      const Eigen::Vector3d predicted = d.X_WF[static_cast<std::size_t>(model.frame_index(frame))].p;
      if (mpc.foot_in_contact(c)) worst_stance = std::max(worst_stance, (predicted - now).norm());
      else swing_motion = (plan.col(N) - plan.col(0)).norm();
    }
    checked = cmd.vx > 0.05;
  }
  ASSERT_TRUE(checked) << "a single-support MPC update while walking";
  std::printf("VI-MPC legs: stance foot at the horizon's end %.2e m from where it stands; joints move %.3f rad\n",
              worst_stance, swing_motion);
  EXPECT_LT(worst_stance, 1e-3);
  EXPECT_GT(swing_motion, 0.05) << "the legs' predicted joints change over the horizon";
  EXPECT_EQ(arch.mpc()->mpc_failures(), 0);
  EXPECT_EQ(allocations, 0u);
}

TEST(MpcLocomotion, ConfigErrorsNameFileAndKey) {
  const std::string path = testing::TempDir() + "/bad_mpc_controller.yaml";
  auto expect_error = [&](const std::string& mpc, const std::string& needle) {
    {
      std::ofstream f(path);
      f << "robot: quadruped\nwbc: wbic\njoint_gains: {kp: 5, kd: 0.2}\n"
           "contacts:\n  - {foot: fl_foot, mu: 0.6, max_fz: 150}\n  - {foot: fr_foot, mu: 0.6, max_fz: 150}\n"
           "  - {foot: hl_foot, mu: 0.6, max_fz: 150}\n  - {foot: hr_foot, mu: 0.6, max_fz: 150}\n"
           "tasks:\n  - {name: com, type: com}\n  - {name: fl, type: link_pos, frame: fl_foot}\n"
           "  - {name: fr, type: link_pos, frame: fr_foot}\n  - {name: hl, type: link_pos, frame: hl_foot}\n"
           "  - {name: hr, type: link_pos, frame: hr_foot}\n  - {name: joint, type: joint}\n"
        << mpc;
    }
    try {
      load_controller_config(path);
      FAIL() << "expected an error containing " << needle;
    } catch (const rpc::config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const std::string feet =
      "mpc:\n  feet:\n    - {contact: fl_foot, pos_task: fl}\n    - {contact: fr_foot, pos_task: fr}\n"
      "    - {contact: hl_foot, pos_task: hl}\n    - {contact: hr_foot, pos_task: hr}\n";
  expect_error(feet + "  dt: 0\n", path + ": mpc.dt: must be > 0");
  expect_error(feet + "  gait: gallop\n", path + ": mpc.gait: unknown gait 'gallop'");
  expect_error(feet + "  velocity: {max: [1, 0, 1]}\n", path + ": mpc.velocity.max: every value must be > 0");
  expect_error(feet + "  swing: {apex: 0.1}\n", path + ": mpc.swing.apex: unknown key");
  expect_error(feet + "  inertia: learned\n", path + ": mpc.inertia: must be nominal or predicted");
  expect_error(feet + "  angular_velocity: body\n", path + ": mpc.angular_velocity: must be base or average");
  expect_error(feet + "  foot_placement: {rule: capture_point}\n",
               path + ": mpc.foot_placement.rule: capture_point needs the gait biped_walk");
  expect_error(feet + "  foot_placement: {rule: dcm}\n", path + ": mpc.foot_placement.rule: unknown rule 'dcm'");
  expect_error("mpc:\n  feet:\n    - {contact: paw, pos_task: fl}\n", path + ": mpc.feet[0].contact: 'paw' is not a foot");
  expect_error("mpc:\n  gait: stand\n  feet:\n    - {contact: fl_foot, pos_task: joint}\n", path + ": mpc.feet: pos_task 'joint'");
  expect_error("mpc:\n  feet:\n    - {contact: fl_foot, pos_task: fl}\n", path + ": mpc.feet: the quadruped gait 'trot' needs 4 feet");
  expect_error(feet + "  process: {enabled: true, plan_timeout: 0}\n", path + ": mpc.process.plan_timeout: must be > 0");
  expect_error(feet + "  process: {plan_timeout: 3}\n", path + ": mpc.process.plan_timeout: must be <= 1.5 s");
  expect_error(feet + "  process: {max_misses: 0}\n", path + ": mpc.process.max_misses: must be >= 1");
  expect_error(feet + "  process: {timeout: 0.1}\n", path + ": mpc.process.timeout: unknown key");
}
