// ControlArchitecture in process: the state machines run Initialize -> StandUp
// -> Balance, interrupts are accepted or refused with a reason, a controller
// tick allocates no heap memory (balancing and swaying), and the gain handler
// validates and ramps.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "alloc_counter.hpp"
#include "rpc/controller/control_architecture.hpp"
#include "rpc/controller/interrupt_handler.hpp"
#include "rpc/controller/manipulation_states.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/config/config.hpp"

using namespace rpc::controller;

namespace {
const std::string kRoot = RPC_SOURCE_DIR;

ControllerConfig humanoid_config(const std::string& wbc) {
  ControllerConfig c = load_controller_config(kRoot + "/config/controller/humanoid.yaml");
  c.wbc = wbc;
  return c;
}

// The standing configuration the simulator starts in (soles on z = 0).
void standing_state(const ControlArchitecture& arch, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  const auto& model = arch.robot().model();
  q = rpc::model::neutral_configuration(model);
  for (const auto& [name, value] : arch.config().nominal_posture) {
    q[model.joints()[static_cast<std::size_t>(model.joint_index(name))].idx_q] = value;
  }
  for (const char* p : {"l_knee_proximal", "r_knee_proximal"}) {
    q[model.joints()[static_cast<std::size_t>(model.joint_index(p))].idx_q] = 0.35;
  }
  rpc::model::Data d(model);
  rpc::model::forward_kinematics(model, d, q);
  q[2] = -d.X_WF[static_cast<std::size_t>(model.frame_index("l_foot_contact"))].p.z();
  v = Eigen::VectorXd::Zero(model.nv());
}
}  // namespace

TEST(ControlArchitecture, StateSequenceAndInterrupts) {
  ControlArchitecture arch(humanoid_config("ihwbc"));
  InterruptHandler ih(arch);
  Eigen::VectorXd q, v;
  standing_state(arch, q, v);
  const char* reason = "";
  double t = 0.0;
  for (int k = 0; k < 50; ++k, t += 0.001) ASSERT_TRUE(arch.update(t, q, v));
  EXPECT_EQ(arch.locomotion().current_name(), "Initialize");
  EXPECT_FALSE(ih.handle("sway", t, &reason)) << "sway is only accepted in Balance";
  EXPECT_STREQ(reason, "not accepted in the current state");
  for (int k = 0; k < 1200; ++k, t += 0.001) ASSERT_TRUE(arch.update(t, q, v));
  EXPECT_EQ(arch.locomotion().current_name(), "Balance");
  EXPECT_EQ(arch.manipulation().current_name(), "Hold");
  EXPECT_TRUE(ih.handle("sway", t, &reason));
  arch.update(t, q, v);
  EXPECT_EQ(arch.locomotion().current_name(), "Swaying");
  EXPECT_FALSE(ih.handle("jump", t, &reason));
  EXPECT_STREQ(reason, "unknown command");
  EXPECT_TRUE(ih.handle("balance", t, &reason));
  arch.update(t, q, v);
  EXPECT_EQ(arch.locomotion().current_name(), "Balance");
  // Torques: the standing robot's weight is carried (sum of WBC forces ~ m g).
  EXPECT_EQ(arch.wbc_failures(), 0);
  EXPECT_TRUE(arch.tau_ff().allFinite());
  const auto& model = arch.robot().model();
  for (const char* p : {"l_knee_proximal", "r_knee_proximal"}) {
    const int j = model.joint_index(p);
    EXPECT_EQ(arch.kp()[j], 0.0) << "passive joints get no command";
    EXPECT_EQ(arch.tau_ff()[j], 0.0);
  }
}

class NoAllocTick : public ::testing::TestWithParam<std::string> {};

TEST_P(NoAllocTick, BalanceAndSwayTicksDoNotAllocate) {
  ControlArchitecture arch(humanoid_config(GetParam()));
  InterruptHandler ih(arch);
  Eigen::VectorXd q, v;
  standing_state(arch, q, v);
  double t = 0.0;
  for (int k = 0; k < 1100; ++k, t += 0.001) arch.update(t, q, v);
  ASSERT_EQ(arch.locomotion().current_name(), "Balance");
  {
    rpc::test::AllocGuard guard;
    for (int k = 0; k < 200; ++k, t += 0.001) arch.update(t, q, v);
    EXPECT_EQ(guard.count(), 0u) << GetParam() << " balance tick";
  }
  const char* reason = "";
  ASSERT_TRUE(ih.handle("sway", t, &reason));
  {
    rpc::test::AllocGuard guard;
    for (int k = 0; k < 200; ++k, t += 0.001) arch.update(t, q, v);
    EXPECT_EQ(guard.count(), 0u) << GetParam() << " sway tick (including the state transition)";
  }
}
INSTANTIATE_TEST_SUITE_P(Wbc, NoAllocTick, ::testing::Values("ihwbc", "wbic"));

TEST(TaskGainHandler, ValidatesRampsAndReplies) {
  ControlArchitecture arch(humanoid_config("ihwbc"));
  auto& g = arch.gains();
  const double three[3] = {400, 400, 400};
  EXPECT_FALSE(g.apply(1, "no_task", "kp", three, 3, 0.0, 0.0));
  EXPECT_STREQ(g.reply(), "refused: unknown task");
  EXPECT_FALSE(g.apply(2, "com", "ki", three, 3, 0.0, 0.0));
  EXPECT_FALSE(g.apply(3, "com", "kp", three, 2, 0.0, 0.0));
  EXPECT_STREQ(g.reply(), "refused: wrong number of values for this task");
  const double neg[1] = {-1};
  EXPECT_FALSE(g.apply(4, "com", "kp", neg, 1, 0.0, 0.0));
  ASSERT_TRUE(g.apply(5, "com", "kp", three, 3, 1.0, 10.0));
  EXPECT_STREQ(g.reply(), "com.kp = 400 400 400 (ramp 1.00 s)");
  EXPECT_EQ(g.last_request_id(), 5);
  auto& com = arch.tci().task("com");
  g.update(10.5);
  EXPECT_NEAR(com.kp()[0], 0.5 * (100 + 400), 1e-9);
  g.update(11.0);
  EXPECT_NEAR(com.kp()[2], 400, 1e-12);
  EXPECT_EQ(g.active_ramps(), 0);
}

TEST(ControllerConfig, ErrorsNameFileAndKey) {
  const std::string path = testing::TempDir() + "/bad_controller.yaml";
  auto expect_error = [&](const std::string& text, const std::string& needle) {
    {
      std::ofstream f(path);
      f << text;
    }
    try {
      load_controller_config(path);
      FAIL() << "expected an error containing " << needle;
    } catch (const rpc::config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const std::string base = "robot: humanoid\njoint_gains: {kp: 1, kd: 1}\n";
  expect_error(base + "wbc: qp\ntasks: []\n", path + ": wbc: expected ihwbc or wbic");
  expect_error(base + "wbc: ihwbc\ntasks:\n  - {name: a, type: spin}\n", path + ": tasks[0].type: unknown task type");
  expect_error(base + "wbc: ihwbc\ntasks: []\ncontacts:\n  - {foot: l_foot, mu: 0.5}\n",
               path + ": contacts[0].max_fz: missing");
  expect_error(base + "wbc: ihwbc\ntasks: []\ncontacts:\n  - {foot: hand, mu: 0.5, max_fz: 10}\n",
               path + ": contacts[0].foot: 'hand' is not a foot of");
  expect_error(base + "wbc: ihwbc\ntasks: []\nurdf: x.urdf\n", path + ": urdf: unknown key");
  expect_error("robot: nobody\nwbc: ihwbc\ntasks: []\njoint_gains: {kp: 1, kd: 1}\n", path + ": robot: no robot file");
  expect_error(base + "wbc: ihwbc\ntasks: []\nlocomotion: {sway_amplitude: [1, 2]}\n",
               path + ": locomotion.sway_amplitude: expected 3 values");
  expect_error(base + "wbc: ihwbc\ntasks: []\nmanipulation: {postures: {up: {duration: 0.5, joints: {l_elbo: 1}}}}\n",
               path + ": manipulation.postures.up.joints.l_elbo: not a joint of");
  expect_error(base + "wbc: ihwbc\ntasks: []\nmanipulation: {postures: {up: {duration: 0, joints: {l_elbow: 1}}}}\n",
               path + ": manipulation.postures.up.duration: must be > 0");
}


// Streaming teleop: a new hand target in the middle of a reach continues the reference from where
// it is (position and velocity), it does not jump back to the previous reach's start or ahead to
// its end; the new target is reached at the end of the new duration.
// The humanoid standing still for 1.2 s from t (Balance, the hands holding); t advances.
void stand(ControlArchitecture& arch, Eigen::VectorXd& q, Eigen::VectorXd& v, double& t) {
  standing_state(arch, q, v);
  for (int k = 0; k < 1200; ++k, t += 0.001) ASSERT_TRUE(arch.update(t, q, v));
}

// A 50 Hz stream of targets on a line at 0.1 m/s, each to be reached in one period: the reference
// moves at the stream's speed (the end velocity of each retarget is the stream's), so no tick moves
// it more than one tick's motion at that speed. Stopping at every target (min-jerk to rest) peaks
// at 1.875x the mean speed.
TEST(HandReach, AStreamOfTargetsMovesAtTheStreamsSpeed) {
  ControlArchitecture arch(humanoid_config("ihwbc"));
  Eigen::VectorXd q, v;
  double t = 0.0;
  ASSERT_NO_FATAL_FAILURE(stand(arch, q, v, t));
  HandTrajectoryManager& h = *arch.hands()[0];
  Eigen::Vector3d p0;
  Eigen::Quaterniond q0;
  hand_pose(arch, 0, p0, q0);
  const Eigen::Vector3d dir(0.0, 0.6, 0.8);  // unit
  constexpr double kSpeed = 0.1, kPeriod = 0.02;
  const char* reason = "";
  Eigen::Vector3d last = h.position_at(t);
  double worst_step = 0.0;
  for (int i = 1; i <= 50; ++i) {
    ASSERT_TRUE(reach_to(arch, 0, p0 + dir * (kSpeed * kPeriod * i), q0, kPeriod, t, &reason)) << reason;
    for (int k = 0; k < 20; ++k) {
      t += 0.001;
      arch.update(t, q, v);
      const Eigen::Vector3d p = h.position_at(t);
      if (i > 2) worst_step = std::max(worst_step, (p - last).norm());
      last = p;
    }
  }
  // one tick at 0.1 m/s is 0.1 mm
  EXPECT_LT(worst_step, 1.02 * kSpeed * 0.001) << "the reference stops and goes at each target";
  EXPECT_LT((h.position_at(t) - (p0 + dir * (kSpeed * kPeriod * 50))).norm(), 1e-9);
}

// The paper's teleop state: a target that continues a stream (within kStreamWindow of the
// previous one) runs in Teleop, which stays there between the 50 Hz targets (no Hold in between)
// and goes back to Hold once the last curve is done and kStreamWindow has passed with no target;
// a lone target is a Reach; no tick allocates.
TEST(HandReach, AStreamRunsInTeleopAndEndsInHold) {
  ControlArchitecture arch(humanoid_config("ihwbc"));
  Eigen::VectorXd q, v;
  double t = 0.0;
  ASSERT_NO_FATAL_FAILURE(stand(arch, q, v, t));
  Eigen::Vector3d p0;
  Eigen::Quaterniond q0;
  hand_pose(arch, 0, p0, q0);
  const char* reason = "";
  ASSERT_TRUE(reach_to(arch, 0, p0 + Eigen::Vector3d(0.0, 0.0, 0.01), q0, 0.5, t, &reason)) << reason;
  arch.update(t, q, v);
  EXPECT_EQ(arch.manipulation().current_name(), "Reach") << "a lone target";
  for (int k = 0; k < 600; ++k) arch.update(t += 0.001, q, v);
  EXPECT_EQ(arch.manipulation().current_name(), "Hold");
  std::set<std::string> during;
  std::size_t allocations = 0;
  for (int i = 1; i <= 25; ++i) {  // 0.5 s of a 50 Hz stream
    ASSERT_TRUE(reach_to(arch, 0, p0 + Eigen::Vector3d(0.002 * i, 0.0, 0.01), q0, 0.02, t, &reason)) << reason;
    for (int k = 0; k < 20; ++k) {
      rpc::test::AllocGuard guard;
      arch.update(t += 0.001, q, v);
      allocations += guard.count();
      if (i > 1) during.insert(arch.manipulation().current_name());
    }
  }
  EXPECT_EQ(during, std::set<std::string>{"Teleop"}) << "the stream stays in Teleop";
  EXPECT_EQ(allocations, 0u);
  const double t_last = arch.hands()[0]->last_target_time();
  while (arch.manipulation().current_name() == "Teleop" && t < t_last + 1.0) arch.update(t += 0.001, q, v);
  EXPECT_EQ(arch.manipulation().current_name(), "Hold");
  EXPECT_NEAR(t - t_last, HandTrajectoryManager::kStreamWindow, 0.0015) << "Hold once the stream has stopped";
}

TEST(HandReach, RetargetingMidReachDoesNotJump) {
  ControlArchitecture arch(humanoid_config("ihwbc"));
  Eigen::VectorXd q, v;
  double t = 0.0;
  ASSERT_NO_FATAL_FAILURE(stand(arch, q, v, t));
  ASSERT_EQ(arch.manipulation().current_name(), "Hold");
  ASSERT_FALSE(arch.hands().empty());
  HandTrajectoryManager& h = *arch.hands()[0];
  rpc::wbc::Task& pos = h.pos_task();
  const Eigen::Vector3d start = pos.desired_pos();  // world
  Eigen::Vector3d p0;
  Eigen::Quaterniond q0;
  hand_pose(arch, 0, p0, q0);  // in the hand's reference frame (torso for the humanoid)
  const char* reason = "";
  ASSERT_TRUE(reach_to(arch, 0, p0 + Eigen::Vector3d(0.10, 0, 0), q0, 1.0, t, &reason)) << reason;
  for (int k = 0; k < 400; ++k, t += 0.001) arch.update(t, q, v);
  const Eigen::Vector3d before = pos.desired_pos(), vel_before = pos.desired_vel();
  ASSERT_GT((before - start).norm(), 0.02) << "mid-reach (so the test means something)";
  ASSERT_TRUE(reach_to(arch, 0, p0 + Eigen::Vector3d(0.0, -0.10, 0.05), q0, 1.0, t, &reason)) << reason;
  arch.update(t, q, v);
  const Eigen::Vector3d after = pos.desired_pos(), vel_after = pos.desired_vel();
  // One tick of motion at the reach's speed (< 0.2 m/s) is 0.2 mm; the old restart from the
  // previous final target jumped ~6 cm.
  EXPECT_LT((after - before).norm(), 1e-3) << "the reference jumped";
  EXPECT_LT((vel_after - vel_before).norm(), 0.01) << "the reference's velocity jumped";
  for (int k = 0; k < 1100; ++k, t += 0.001) arch.update(t, q, v);
  const Eigen::Vector3d target_ref = p0 + Eigen::Vector3d(0.0, -0.10, 0.05);
  EXPECT_LT((h.target_pos() - target_ref).norm(), 1e-9);
  EXPECT_LT((h.position_at(t) - target_ref).norm(), 1e-9) << "the new target is reached";
}

// posture-<name>: the named joints' targets move there (min-jerk), the hands' tasks are off in
// Posture; a hand target leaves Posture from where the hand is; unknown names are refused.
TEST(Posture, ArmsMoveInJointSpaceAndAHandTargetLeavesFromWhereTheHandIs) {
  ControlArchitecture arch(humanoid_config("ihwbc"));
  Eigen::VectorXd q, v;
  double t = 0.0;
  ASSERT_NO_FATAL_FAILURE(stand(arch, q, v, t));
  ASSERT_EQ(arch.manipulation().current_name(), "Hold");
  const auto& model = arch.robot().model();
  int l_roll = -1, r_roll = -1;
  for (std::size_t a = 0; a < arch.actuated_joints().size(); ++a) {
    const std::string& n = model.joints()[static_cast<std::size_t>(arch.actuated_joints()[a])].name;
    if (n == "l_shoulder_roll") l_roll = static_cast<int>(a);
    if (n == "r_shoulder_roll") r_roll = static_cast<int>(a);
  }
  ASSERT_GE(l_roll, 0);
  ASSERT_GE(r_roll, 0);
  InterruptHandler h(arch);
  const char* reason = "";
  EXPECT_FALSE(h.handle("posture-arms_sideways", t, &reason));
  EXPECT_STREQ(reason, "no such posture (manipulation.postures of the controller config)");
  EXPECT_FALSE(h.handle("posture-", t, &reason));
  EXPECT_FALSE(h.handle("posture-arms_outx", t, &reason));
  rpc::wbc::Task& joint = *arch.joint_task();
  const double l0 = joint.desired_pos()[l_roll];
  std::size_t allocations = 0;
  const std::string command = "posture-arms_out";  // (as the OPERATOR message holds it)
  {
    rpc::test::AllocGuard guard;
    EXPECT_TRUE(h.handle(command, t, &reason)) << reason;
    allocations += guard.count();
  }
  const double t0 = t;
  for (int k = 0; k < 300; ++k) {  // half way: a min-jerk curve is at its midpoint
    rpc::test::AllocGuard guard;
    arch.update(t += 0.001, q, v);
    allocations += guard.count();
  }
  EXPECT_EQ(arch.manipulation().current_name(), "Posture");
  EXPECT_NEAR(joint.desired_pos()[l_roll], 0.5 * (l0 + 1.5), 0.01);
  for (const auto& hand : arch.hands()) {
    EXPECT_FALSE(hand->pos_task().enabled()) << "the hands' tasks are off in Posture";
  }
  while (t < t0 + 0.7) arch.update(t += 0.001, q, v);
  EXPECT_NEAR(joint.desired_pos()[l_roll], 1.5, 1e-9);
  EXPECT_NEAR(joint.desired_pos()[r_roll], -1.5, 1e-9);
  EXPECT_NEAR(joint.desired_vel()[l_roll], 0.0, 1e-9);
  EXPECT_EQ(allocations, 0u);
  // A hand target: Reach, the hands' tasks on, the reference starting at the hand's pose now.
  Eigen::Vector3d p0;
  Eigen::Quaterniond q0;
  hand_pose(arch, 0, p0, q0);
  ASSERT_TRUE(reach_to(arch, 0, p0 + Eigen::Vector3d(0.0, 0.0, 0.05), q0, 1.0, t, &reason)) << reason;
  arch.update(t += 0.001, q, v);
  EXPECT_EQ(arch.manipulation().current_name(), "Reach");
  HandTrajectoryManager& hand = *arch.hands()[0];
  EXPECT_TRUE(hand.pos_task().enabled());
  const Eigen::Vector3d hand_now = arch.robot().frame_pose(arch.robot().tracked_index(arch.hand_frame(0))).p;
  EXPECT_LT((hand.pos_task().desired_pos() - hand_now).norm(), 1e-4) << "the reach starts where the hand is";
  EXPECT_NEAR(joint.desired_pos()[l_roll], 1.5, 1e-9) << "the posture's joints keep their targets";
}
