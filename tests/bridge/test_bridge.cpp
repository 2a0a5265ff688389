// The one bridge policy (rpc::bridge::BridgePolicy) and the one bridge core (BridgeNode), without
// multicast: the policy alone against its documented table, then the SAME table of inputs run
// through the node over both devices — the simulated arm (MuJoCo) and the arm's motor bus (MIT
// motors emulated on a LoopbackCanBus) — with identical modes, rejections and applied gains.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "alloc_counter.hpp"
#include "rpc/bridge/bridge_policy.hpp"
#include "rpc/bridge/bridge_settings.hpp"
#include "rpc/bus/memory_bus.hpp"
#include "rpc/bus/typed.hpp"
#include "rpc/can/loopback_can_bus.hpp"
#include "rpc/can/motor_emulator.hpp"
#include "rpc/codec/codec.hpp"
#include "rpc/estop_t.hpp"
#include "rpc/hw_bridge/hw_bridge_node.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/sim_bridge/sim_bridge_node.hpp"

namespace {

using rpc::bridge::BridgeMode;
using rpc::bridge::BridgePolicy;
using rpc::bridge::CommandVerdict;
using rpc::interface::JointCommand;

// ---- the policy alone -------------------------------------------------------------------------
struct PolicyFixture {
  rpc::robot::RobotDescription robot = rpc::robot::load_robot("arm");
  rpc::bridge::BridgeSettings settings;
  PolicyFixture() {
    settings.command_timeout_s = 0.05;
    settings.hold_time_s = 0.0;
    settings.gain_ramp_time_s = 0.0;
    settings.damping_kd = Eigen::VectorXd::Constant(robot.num_joints(), 2.0);
  }
  JointCommand command(int64_t utime) const {
    JointCommand c;
    c.resize(robot.num_joints());
    c.utime = utime;
    c.q_des = robot.nominal_q;
    c.kp.setConstant(100.0);
    c.kd.setConstant(3.0);
    c.tau_ff.setConstant(0.5);
    return c;
  }
};

TEST(BridgePolicy, ValidationTimeoutHoldDampingAndEstop) {
  PolicyFixture f;
  f.settings.hold_time_s = 0.1;
  BridgePolicy p(f.settings, rpc::bridge::limits_of(f.robot));
  const Eigen::VectorXd q = f.robot.nominal_q;
  p.decide(0, q, false);
  EXPECT_EQ(p.mode(), BridgeMode::kDamping);
  EXPECT_EQ(p.reason(), rpc::bridge::ModeReason::kNoCommand);
  ASSERT_EQ(p.accept(f.command(0)), CommandVerdict::kAccepted);
  const auto& t = p.decide(1000, q, false);
  EXPECT_EQ(p.mode(), BridgeMode::kNormal);
  EXPECT_DOUBLE_EQ(t.kp[0], 100.0);
  JointCommand bad = f.command(1000);
  bad.tau_ff[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(p.accept(bad), CommandVerdict::kNonFinite);
  bad = f.command(1000);
  bad.kd[1] = -1.0;
  EXPECT_EQ(p.accept(bad), CommandVerdict::kNegativeGain);
  bad = f.command(1000);
  bad.resize(3);
  EXPECT_EQ(p.accept(bad), CommandVerdict::kWrongSize);
  ASSERT_EQ(p.accept(f.command(2000)), CommandVerdict::kAccepted);
  EXPECT_EQ(p.accept(f.command(1500)), CommandVerdict::kStale);
  p.decide(3000, q, false);
  EXPECT_EQ(p.mode(), BridgeMode::kNormal) << "rejections keep the previous valid command";
  // 60 ms after the last command: hold (timeout 50 ms, hold 100 ms): last positions and gains.
  const auto& h = p.decide(62000, q + Eigen::VectorXd::Constant(q.size(), 0.1), false);
  EXPECT_EQ(p.mode(), BridgeMode::kHold);
  EXPECT_DOUBLE_EQ(h.q_des[0], f.robot.nominal_q[0]);
  EXPECT_DOUBLE_EQ(h.kp[0], 100.0);
  EXPECT_DOUBLE_EQ(h.qd_des[0], 0.0);
  EXPECT_DOUBLE_EQ(h.tau_ff[0], 0.5);
  const auto& d = p.decide(160000, q, false);
  EXPECT_EQ(p.mode(), BridgeMode::kDamping);
  EXPECT_EQ(p.reason(), rpc::bridge::ModeReason::kTimeout);
  EXPECT_DOUBLE_EQ(d.kp[0], 0.0);
  EXPECT_DOUBLE_EQ(d.kd[0], 2.0);
  EXPECT_DOUBLE_EQ(d.q_des[2], q[2]);
  ASSERT_EQ(p.accept(f.command(170000)), CommandVerdict::kAccepted);
  p.decide(170000, q, false);
  EXPECT_EQ(p.mode(), BridgeMode::kNormal);
  p.set_estop(true);
  p.accept(f.command(171000));
  p.decide(171000, q, false);
  EXPECT_EQ(p.mode(), BridgeMode::kEstop) << "latched";
  p.set_estop(false);
  p.decide(172000, q, false);
  EXPECT_EQ(p.mode(), BridgeMode::kDamping) << "a release needs a fresh command";
  p.accept(f.command(173000));
  p.decide(173000, q, true);
  EXPECT_EQ(p.mode(), BridgeMode::kFault);
  p.decide(174000, q, false);
  EXPECT_EQ(p.mode(), BridgeMode::kNormal);
  EXPECT_EQ(p.rejected_total(), 4);
}

TEST(BridgePolicy, ClampsToLimitsAndRampsGains) {
  PolicyFixture f;
  f.settings.gain_ramp_time_s = 0.2;
  BridgePolicy p(f.settings, rpc::bridge::limits_of(f.robot));
  JointCommand c = f.command(0);
  c.q_des[0] = 10.0;       // joint1 range +-2.8973
  c.tau_ff[0] = 1000.0;    // effort 87
  ASSERT_EQ(p.accept(c), CommandVerdict::kAccepted);
  EXPECT_EQ(p.clamped(), 1);
  const auto& t = p.decide(0, f.robot.nominal_q, false);
  EXPECT_DOUBLE_EQ(t.q_des[0], f.robot.q_max[0]);
  EXPECT_DOUBLE_EQ(t.kp[0], 0.0) << "ramp starts at damping";
  EXPECT_DOUBLE_EQ(t.kd[0], 2.0);
  c.utime = 100000;
  p.accept(c);
  const auto& t2 = p.decide(100000, f.robot.nominal_q, false);
  EXPECT_NEAR(t2.kp[0], 50.0, 1e-9) << "half way";
  EXPECT_NEAR(t2.kd[0], 0.5 * 2.0 + 0.5 * 3.0, 1e-9);
  EXPECT_NEAR(t2.tau_ff[0], 0.5 * f.robot.effort_max[0], 1e-9);
  c.utime = 200000;
  p.accept(c);
  EXPECT_DOUBLE_EQ(p.decide(200000, f.robot.nominal_q, false).kp[0], 100.0);
}

TEST(BridgePolicy, DecideAndAcceptDoNotAllocate) {
  PolicyFixture f;
  BridgePolicy p(f.settings, rpc::bridge::limits_of(f.robot));
  JointCommand c = f.command(0);
  rpc::test::AllocGuard g;
  for (int k = 0; k < 100; ++k) {
    c.utime = 1000 * k;
    p.accept(c);
    p.decide(1000 * k, f.robot.nominal_q, false);
  }
  EXPECT_EQ(g.count(), 0u);
}

// ---- the same table through the bridge node, on both devices ----------------------------------
// A bridge node over a MemoryBus, driven tick by tick: commands go in as JOINT_COMMAND messages,
// SENSORS come out. Lockstep with a tiny lockstep timeout, so a tick without a command steps on.
class Rig {
 public:
  virtual ~Rig() = default;
  virtual rpc::bridge::BridgeNode& node() = 0;
  virtual const char* name() const = 0;
  /// kp the device applied to joint j on the last tick (sim: the policy's targets; hardware:
  /// what the motor received, joint side).
  virtual double applied_kp(int j) = 0;
  rpc::bus::MemoryBus bus;
  rpc::sensors_t last{};
  int sensors = 0;
  int64_t fake_now = rpc::runtime::mono_us();

  void attach() {
    rpc::bus::subscribe<rpc::sensors_t>(bus, "SENSORS", [this](const rpc::sensors_t& s) {
      last = s;
      ++sensors;
    });
  }
  void command(const JointCommand& c) {
    rpc::joint_command_t m{};
    rpc::codec::to_msg(c, m);
    rpc::bus::publish(bus, "JOINT_COMMAND", m);
  }
  void estop(bool engaged) {
    rpc::estop_t e{};
    e.engaged = engaged;
    e.source = "test";
    rpc::bus::publish(bus, "ESTOP", e);
  }
  /// Delivers what was published and runs one tick.
  void tick() {
    bus.handle(0);
    const int64_t before = node().seq();
    for (int i = 0; i < 5 && node().seq() == before; ++i) {
      fake_now += 3000;
      node().poll(fake_now);
    }
    bus.handle(0);
  }
  JointCommand hold(const rpc::robot::RobotDescription& robot, bool fresh = true) const {
    JointCommand c;
    c.resize(robot.num_joints());
    c.seq = node_seq();
    c.utime = fresh ? node_utime() : 0;
    c.q_des = robot.nominal_q;
    c.kp.setConstant(60.0);
    c.kd.setConstant(2.5);
    return c;
  }
  int64_t node_seq() const { return const_cast<Rig*>(this)->node().seq(); }
  int64_t node_utime() const { return const_cast<Rig*>(this)->node().utime(); }
};

rpc::bridge::BridgeSettings test_settings(const rpc::robot::RobotDescription& robot) {
  rpc::bridge::BridgeSettings s;
  s.lockstep = true;
  s.lockstep_timeout_s = 0.002;
  s.command_timeout_s = robot.safety.command_timeout;
  s.hold_time_s = 0.0;
  s.gain_ramp_time_s = 0.0;
  s.damping_kd = robot.safety.damping_kd;
  return s;
}

class SimRig final : public Rig {
 public:
  SimRig() {
    const auto c = rpc::config::Config::load("config/sim/arm_mujoco.yaml");
    robot = rpc::robot::load_robot_of(c);
    rpc::runtime::ProcessArgs args;
    args.name = "sim_bridge";
    rpc::node::NodeContext ctx{bus, args, true};
    node_ = std::make_unique<rpc::sim_bridge::SimBridgeNode>(ctx, robot, test_settings(robot),
                                                             rpc::sim::load_sim_config(c, robot));
    attach();
    node_->start();
    bus.handle(0);
  }
  rpc::bridge::BridgeNode& node() override { return *node_; }
  const char* name() const override { return "sim (MuJoCo)"; }
  double applied_kp(int) override { return last_kp_; }
  rpc::robot::RobotDescription robot;

 private:
  double last_kp_ = 0.0;
  std::unique_ptr<rpc::sim_bridge::SimBridgeNode> node_;
};

class HwRig final : public Rig {
 public:
  HwRig() {
    cfg = rpc::hw_bridge::load_hw_config("config/hw/arm.yaml");
    cfg.imu.source = rpc::hw_bridge::ImuSource::kNone;
    cfg.lockstep_reply_wait_s = 0.05;
    cfg.bridge = test_settings(cfg.description);
    bridge_ep_ = loop_.connect("bridge");
    motor_ep_ = loop_.connect("motors");
    std::vector<rpc::can::EmulatedMotor> motors;
    for (const auto& mc : cfg.can.motors) motors.push_back({mc.can_id, mc.ranges, 8, 0});
    emulator_ = std::make_unique<rpc::can::MotorEmulator>(motors, *motor_ep_, [](std::size_t, const rpc::can::MotorPlantInput&) {
      return rpc::can::MotorPlantOutput{};
    });
    thread_ = std::thread([this] {
      while (!stop_) emulator_->processPending(1000);
    });
    rpc::runtime::ProcessArgs args;
    args.name = "hw_bridge";
    rpc::node::NodeContext ctx{bus, args, true};
    node_ = std::make_unique<rpc::hw_bridge::HwBridgeNode>(
        ctx, cfg, std::make_unique<rpc::hw_bridge::HwDevice>(cfg, std::vector<rpc::can::CanTransport*>{bridge_ep_.get()}));
    attach();
    node_->start();
    bus.handle(0);
  }
  ~HwRig() override {
    node_->stop();
    node_.reset();
    stop_ = true;
    thread_.join();
  }
  rpc::bridge::BridgeNode& node() override { return *node_; }
  const char* name() const override { return "hardware (CAN)"; }
  double applied_kp(int j) override {
    const auto& mc = cfg.can.motors[static_cast<std::size_t>(j)];
    return emulator_->lastInput(static_cast<std::size_t>(j)).kp * mc.gear_ratio * mc.gear_ratio;
  }
  rpc::hw_bridge::HwBridgeConfig cfg;
  rpc::can::MotorEmulator& emulator() { return *emulator_; }

 private:
  rpc::can::LoopbackCanBus loop_;
  std::unique_ptr<rpc::can::LoopbackCanBus::Endpoint> bridge_ep_, motor_ep_;
  std::unique_ptr<rpc::can::MotorEmulator> emulator_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::unique_ptr<rpc::hw_bridge::HwBridgeNode> node_;
};

// What one run of the table observed, step by step.
struct Trace {
  std::vector<BridgeMode> modes;
  std::vector<int8_t> sensor_modes;
  std::vector<bool> gains_on;  // the device applies the command's kp on joint 0
  int64_t rejected_total = 0;
  int64_t accepted = 0;
};

Trace run_table(Rig& r, const rpc::robot::RobotDescription& robot) {
  Trace tr;
  auto record = [&] {
    tr.modes.push_back(r.node().policy().mode());
    tr.sensor_modes.push_back(r.last.bridge_mode);
    tr.gains_on.push_back(r.node().policy().mode() == BridgeMode::kNormal);
  };
  r.tick();  // 1: no command yet
  record();
  r.command(r.hold(robot));  // 2: a valid command
  r.tick();
  record();
  JointCommand bad = r.hold(robot);  // 3: NaN, negative gain, wrong size: rejected, still normal
  bad.q_des[2] = std::numeric_limits<double>::quiet_NaN();
  r.command(bad);
  bad = r.hold(robot);
  bad.kp[1] = -5.0;
  r.command(bad);
  bad = r.hold(robot);
  bad.resize(robot.num_joints() - 1);
  r.command(bad);
  r.command(r.hold(robot));
  r.tick();
  record();
  for (int k = 0; k < 60; ++k) r.tick();  // 4: 60 ms without a command: timeout -> damping
  record();
  r.command(r.hold(robot));  // 5: back to normal
  r.tick();
  record();
  JointCommand damp = r.hold(robot);  // 6: the controller asks for damping
  damp.damping = true;
  r.command(damp);
  r.tick();
  record();
  r.command(r.hold(robot));  // 7: e-stop latches over valid commands
  r.estop(true);
  r.tick();
  r.command(r.hold(robot));
  r.tick();
  record();
  r.estop(false);  // 8: released: damping until a fresh command
  r.tick();
  record();
  r.command(r.hold(robot));  // 9: normal again
  r.tick();
  record();
  tr.rejected_total = r.node().policy().rejected_total();
  tr.accepted = r.node().policy().accepted();
  return tr;
}

TEST(BridgeCore, OnePolicyTableOnBothDevices) {
  SimRig sim;
  HwRig hw;
  const Trace a = run_table(sim, sim.robot);
  const Trace b = run_table(hw, hw.cfg.description);
  const std::vector<BridgeMode> expected = {BridgeMode::kDamping, BridgeMode::kNormal, BridgeMode::kNormal,
                                            BridgeMode::kDamping, BridgeMode::kNormal, BridgeMode::kDamping,
                                            BridgeMode::kEstop,   BridgeMode::kDamping, BridgeMode::kNormal};
  auto str = [](const std::vector<BridgeMode>& v) {
    std::string s;
    for (auto m : v) s += std::string(rpc::interface::to_string(m)) + " ";
    return s;
  };
  EXPECT_EQ(str(a.modes), str(expected)) << sim.name();
  EXPECT_EQ(str(b.modes), str(expected)) << hw.name();
  EXPECT_EQ(a.sensor_modes, b.sensor_modes) << "SENSORS.bridge_mode is the same on both bridges";
  // NaN and negative gain by the policy; the wrong joint count already by the codec at the edge.
  EXPECT_EQ(a.rejected_total, 2);
  EXPECT_EQ(b.rejected_total, 2);
  EXPECT_EQ(a.accepted, b.accepted);
  // The motors really got what the policy decided (kp within the MIT encoding's resolution).
  const auto& mc = hw.cfg.can.motors[0];
  EXPECT_NEAR(hw.applied_kp(0), 60.0, mc.ranges.kp_max / 4095.0 * mc.gear_ratio * mc.gear_ratio);
  // The rejections are counted per channel for PROCESS_STATUS, on both.
  EXPECT_EQ(sim.bus.stats().channel("JOINT_COMMAND").rejected[static_cast<std::size_t>(rpc::bus::Reject::kInvalid)], 3);
  EXPECT_EQ(hw.bus.stats().channel("JOINT_COMMAND").rejected[static_cast<std::size_t>(rpc::bus::Reject::kInvalid)], 3);
}

TEST(BridgeCore, HardwareDampingReachesEveryMotor) {
  HwRig hw;
  hw.command(hw.hold(hw.cfg.description));
  hw.tick();
  hw.tick();
  for (int k = 0; k < 60; ++k) hw.tick();  // commands lost
  ASSERT_EQ(hw.node().policy().mode(), BridgeMode::kDamping);
  for (std::size_t m = 0; m < hw.emulator().size(); ++m) {
    const auto& mc = hw.cfg.can.motors[m];
    EXPECT_EQ(hw.emulator().lastInput(m).kp, 0.0) << mc.joint;
    const double kd_joint = hw.cfg.description.safety.damping_kd[hw.cfg.description.model->joint_index(mc.joint)];
    EXPECT_NEAR(hw.emulator().lastInput(m).kd * mc.gear_ratio * mc.gear_ratio, kd_joint,
                mc.ranges.kd_max / 4095.0 * mc.gear_ratio * mc.gear_ratio)
        << mc.joint;
  }
}

TEST(BridgeCore, LockstepWaitsForTheCommandOfItsTickAndRepublishes) {
  SimRig sim;
  const int before = sim.sensors;
  // Without a command and within the lockstep timeout, nothing steps; a late re-send of
  // SENSORS(k) goes out after the republish period.
  sim.node().poll(sim.fake_now + 1000);
  sim.bus.handle(0);
  EXPECT_EQ(sim.node().seq(), 1);
  sim.node().poll(sim.fake_now + 150000);  // beyond republish (100 ms) and timeout (2 ms)
  sim.bus.handle(0);
  EXPECT_EQ(sim.node().lockstep_timeouts(), 1);
  EXPECT_GT(sim.sensors, before);
  // A command for the current tick steps it at once.
  const int64_t seq = sim.node().seq();
  sim.command(sim.hold(sim.robot));
  sim.bus.handle(0);
  sim.node().poll(sim.fake_now + 150000);
  sim.bus.handle(0);
  EXPECT_EQ(sim.node().seq(), seq + 1);
  EXPECT_EQ(sim.last.seq, seq + 1);
  EXPECT_EQ(sim.last.utime, seq * 1000) << "utime = (k - 1) servo_dt";
}

TEST(BridgeCore, SimTickThroughTheBusDoesNotAllocate) {
  SimRig sim;
  for (int k = 0; k < 300; ++k) {  // warm up: every ring slot and buffer at its size
    sim.command(sim.hold(sim.robot));
    sim.tick();
  }
  std::size_t allocations = 0;
  for (int k = 0; k < 100; ++k) {
    const JointCommand c = sim.hold(sim.robot);
    rpc::joint_command_t m{};
    rpc::codec::to_msg(c, m);
    rpc::test::AllocGuard g;
    rpc::bus::publish(sim.bus, "JOINT_COMMAND", m);
    sim.tick();
    allocations += g.count();
  }
  EXPECT_EQ(allocations, 0u) << "command in, policy, physics, SENSORS + GROUND_TRUTH out";
}

}  // namespace
