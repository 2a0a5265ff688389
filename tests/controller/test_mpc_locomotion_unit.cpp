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

// The humanoid (IHWBC, surface feet, biped_walk): held still with the soles on the ground,
// mpc-start, 0.3 m/s, a foot swings with its position and orientation tasks, the sole wrenches
// reach the contacts as desired wrenches (6-D), mpc-stop back to Balance, nothing allocates.
TEST(MpcLocomotion, HumanoidWalksWithSoleWrenchesAndNoAllocation) {
  ControlArchitecture arch(load_controller_config(kRoot + "/config/controller/humanoid.yaml"));
  ASSERT_NE(arch.mpc(), nullptr);
  InterruptHandler ih(arch);
  const auto& model = arch.robot().model();
  Eigen::VectorXd q = rpc::model::neutral_configuration(model);
  for (const auto& [name, value] : arch.config().nominal_posture) {
    q[model.joints()[static_cast<std::size_t>(model.joint_index(name))].idx_q] = value;
  }
  rpc::model::Data d(model);
  rpc::model::forward_kinematics(model, d, q);
  q[2] = -d.X_WF[static_cast<std::size_t>(model.frame_index("l_foot_contact"))].p.z();
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv());
  const char* reason = "";
  double t = 0.0;
  for (int k = 0; k < 1300; ++k, t += 0.001) arch.update(t, q, v);
  ASSERT_EQ(arch.locomotion().current_name(), "Balance");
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
  expect_error(feet + "  foot_placement: {rule: capture_point}\n",
               path + ": mpc.foot_placement.rule: capture_point needs the gait biped_walk");
  expect_error(feet + "  foot_placement: {rule: dcm}\n", path + ": mpc.foot_placement.rule: unknown rule 'dcm'");
  expect_error("mpc:\n  feet:\n    - {contact: paw, pos_task: fl}\n", path + ": mpc.feet[0].contact: 'paw' is not a foot");
  expect_error("mpc:\n  gait: stand\n  feet:\n    - {contact: fl_foot, pos_task: joint}\n", path + ": mpc.feet: pos_task 'joint'");
  expect_error("mpc:\n  feet:\n    - {contact: fl_foot, pos_task: fl}\n", path + ": mpc.feet: the quadruped gait 'trot' needs 4 feet");
}
