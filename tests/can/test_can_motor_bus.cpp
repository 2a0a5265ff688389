// MotorBus safety behaviours against the MotorEmulator over an in-process LoopbackCanBus, in
// lockstep (tick -> emulator answers -> collect replies). What the motors actually received is
// read back from the emulator (decoded from the CAN frames), so the assertions see the wire.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "alloc_counter.hpp"
#include "rpc/can/loopback_can_bus.hpp"
#include "rpc/can/motor_bus.hpp"
#include "rpc/can/motor_emulator.hpp"

namespace rpc::can {
namespace {

constexpr int kMotors = 6;
constexpr std::int64_t kDtUs = 1000;

BridgeConfig makeConfig() {
  BridgeConfig c;
  c.source = "test";
  c.buses.push_back(BusConfig{"can0", 0, 8});
  c.safety.max_missed_replies = 3;
  c.safety.gain_ramp_time = 0.1;
  c.safety.command_timeout = 0.05;
  for (int i = 0; i < kMotors; ++i) {
    MotorConfig m;
    m.joint = "j" + std::to_string(i);
    m.bus = "can0";
    m.can_id = static_cast<std::uint32_t>(i + 1);
    m.gear_ratio = (i % 3 == 2) ? 9.0 : 6.0;
    m.direction = (i % 2) ? -1 : 1;
    m.offset = 0.1 * i;
    m.damping_kd = 2.0;
    m.limits = JointLimits{-1.5, 1.5, 5.0, 30.0};
    c.motors.push_back(m);
  }
  return c;
}

std::vector<EmulatedMotor> emulated(const BridgeConfig& c) {
  std::vector<EmulatedMotor> v;
  for (const MotorConfig& m : c.motors) v.push_back(EmulatedMotor{m.can_id, m.ranges, 8, 0});
  return v;
}

/// Motor that sits where it is told its offset is (joint at 0), unless a test moves it.
struct Plant {
  std::vector<double> q;
  std::vector<std::uint8_t> error;
  MotorPlantOutput operator()(std::size_t i, const MotorPlantInput&) const {
    MotorPlantOutput o;
    o.q = q[i];
    o.error_code = error[i];
    return o;
  }
};

class MotorBusTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_ = makeConfig();
    for (const MotorConfig& m : cfg_.motors) plant_.q.push_back(m.offset);
    plant_.error.assign(kMotors, 0);
    bridge_ep_ = loop_.connect("bridge");
    motor_ep_ = loop_.connect("motors");
    emu_ = std::make_unique<MotorEmulator>(
        emulated(cfg_), *motor_ep_,
        [this](std::size_t i, const MotorPlantInput& in) { return plant_(i, in); });
    bus_ = std::make_unique<MotorBus>(cfg_, std::vector<CanTransport*>{bridge_ep_.get()});
    cmd_.assign(kMotors, JointCommand{0.2, 0.0, 1.0, 40.0, 1.0});
  }

  /// One lockstep cycle at time t_us_ with the current cmd_.
  void cycle(bool send_command = true) {
    if (send_command) bus_->setCommand(cmd_.data(), cmd_.size(), t_us_);
    bus_->tick(t_us_);
    emu_->processPending(0);
    bus_->collectReplies(0);
    t_us_ += kDtUs;
  }

  void startAndRamp() {
    bus_->start(t_us_);
    emu_->processPending(0);
    for (int k = 0; k < 120; ++k) cycle();
    ASSERT_EQ(bus_->mode(), CommandMode::kActive);
  }

  bool motorDamped(std::size_t i) const {
    const MotorPlantInput& in = emu_->lastInput(i);
    const double g = cfg_.motors[i].gear_ratio;
    const double kd_step = quantStep(0, cfg_.motors[i].ranges.kd_max, 12);
    return in.kp == 0.0 && std::fabs(in.kd - 2.0 / (g * g)) <= kd_step &&
           std::fabs(in.qd_des) <= quantStep(-50, 50, 12) &&
           std::fabs(in.tau_ff) <= quantStep(-18, 18, 12);
  }
  bool allDamped() const {
    for (std::size_t i = 0; i < kMotors; ++i) {
      if (!motorDamped(i)) return false;
    }
    return true;
  }

  BridgeConfig cfg_;
  Plant plant_;
  LoopbackCanBus loop_;
  std::unique_ptr<LoopbackCanBus::Endpoint> bridge_ep_, motor_ep_;
  std::unique_ptr<MotorEmulator> emu_;
  std::unique_ptr<MotorBus> bus_;
  std::vector<JointCommand> cmd_;
  std::int64_t t_us_ = 1000000;
};

TEST_F(MotorBusTest, StartEntersMotorModeAndActiveCommandReachesMotorsScaled) {
  startAndRamp();
  for (std::size_t i = 0; i < kMotors; ++i) {
    EXPECT_EQ(emu_->specialCount(i, SpecialFrame::kEnterMotorMode), 1u);
    EXPECT_TRUE(emu_->enabled(i));
    const double g = cfg_.motors[i].gear_ratio, s = cfg_.motors[i].direction;
    const MotorPlantInput& in = emu_->lastInput(i);
    EXPECT_NEAR(in.kp, 40.0 / (g * g), quantStep(0, 500, 12));
    EXPECT_NEAR(in.q_des, s * g * 0.2 + cfg_.motors[i].offset, quantStep(-12.5, 12.5, 16));
    EXPECT_NEAR(in.tau_ff, s * 1.0 / g, quantStep(-18, 18, 12));
    EXPECT_NEAR(bus_->status(i).joint.q, 0.0, 1e-3);
    EXPECT_TRUE(bus_->status(i).replied);
  }
  EXPECT_EQ(bus_->faults(), kFaultNone);
  EXPECT_EQ(bus_->stats().missed_replies, 0u);
}

TEST_F(MotorBusTest, NoCommandYetMeansDamping) {
  bus_->start(t_us_);
  cycle(false);
  EXPECT_EQ(bus_->mode(), CommandMode::kDamping);
  EXPECT_TRUE(allDamped());
}

TEST_F(MotorBusTest, SilentMotorPutsEveryMotorInDampingWithinDetectionTime) {
  startAndRamp();
  ASSERT_FALSE(allDamped());
  emu_->setMotorSilent(3, true);
  int ticks = 0;
  while (!allDamped() && ticks < 50) {
    cycle();
    ++ticks;
  }
  EXPECT_LE(ticks, cfg_.safety.max_missed_replies + 1);
  EXPECT_TRUE(bus_->faults() & kFaultMotorSilent);
  EXPECT_TRUE(bus_->status(3).faults & kFaultMotorSilent);
  EXPECT_EQ(bus_->status(0).faults, kFaultNone);
  // Latched: the motor coming back does not re-enable the others.
  emu_->setMotorSilent(3, false);
  for (int k = 0; k < 20; ++k) cycle();
  EXPECT_TRUE(allDamped());
  EXPECT_TRUE(bus_->clearFaults());
  cycle();
  EXPECT_EQ(bus_->mode(), CommandMode::kRamping);
}

TEST_F(MotorBusTest, NonFiniteCommandsRejectedCountedAndPreviousKept) {
  startAndRamp();
  const MotorPlantInput before = emu_->lastInput(2);
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  std::uint64_t rejected = 0;
  for (double b : bad) {
    for (int field = 0; field < 5; ++field) {
      std::vector<JointCommand> c(kMotors, JointCommand{0.9, 0.0, 0.0, 10.0, 0.5});
      double* f[5] = {&c[2].q, &c[2].qd, &c[2].tau_ff, &c[2].kp, &c[2].kd};
      *f[field] = b;
      EXPECT_FALSE(bus_->setCommand(c.data(), c.size(), t_us_));
      ++rejected;
      bus_->tick(t_us_);
      emu_->processPending(0);
      bus_->collectReplies(0);
      t_us_ += kDtUs;
    }
  }
  EXPECT_EQ(bus_->stats().commands_rejected_nonfinite, rejected);
  EXPECT_EQ(emu_->lastInput(2).q_des, before.q_des);  // the old valid command is still in force
  EXPECT_EQ(emu_->lastInput(2).kp, before.kp);
  EXPECT_FALSE(bus_->setCommand(cmd_.data(), kMotors - 1, t_us_));
  EXPECT_EQ(bus_->stats().commands_rejected_invalid, 1u);
  cmd_[0].kp = -1.0;
  EXPECT_FALSE(bus_->setCommand(cmd_.data(), kMotors, t_us_));
  EXPECT_EQ(bus_->stats().commands_rejected_invalid, 2u);
}

TEST_F(MotorBusTest, EstopDampsNextTickAndIsLatched) {
  startAndRamp();
  bus_->setEstop(true);
  cycle();
  EXPECT_TRUE(allDamped());
  EXPECT_TRUE(bus_->faults() & kFaultEstop);
  EXPECT_FALSE(bus_->clearFaults());
  bus_->setEstop(false);
  cycle();
  EXPECT_TRUE(allDamped()) << "released e-stop must not re-enable without clearFaults()";
  EXPECT_TRUE(bus_->clearFaults());
  cycle();
  EXPECT_EQ(bus_->mode(), CommandMode::kRamping);
}

TEST_F(MotorBusTest, GainsRampLinearlyOverConfiguredTime) {
  bus_->start(t_us_);
  const double g = cfg_.motors[0].gear_ratio;
  const double kp_full = 40.0 / (g * g), kd_damp = 2.0 / (g * g), kd_full = 1.0 / (g * g);
  double prev_kp = -1.0;
  for (int k = 0; k <= 100; ++k) {
    cycle();
    const double a = std::min(1.0, k * 1e-3 / 0.1);
    const MotorPlantInput& in = emu_->lastInput(0);
    EXPECT_NEAR(in.kp, a * kp_full, quantStep(0, 500, 12)) << k;
    EXPECT_NEAR(in.kd, (1 - a) * kd_damp + a * kd_full, quantStep(0, 5, 12)) << k;
    EXPECT_GE(in.kp, prev_kp);
    prev_kp = in.kp;
  }
  cycle();
  EXPECT_EQ(bus_->mode(), CommandMode::kActive);
}

TEST_F(MotorBusTest, StopAndDestructorSendExitMotorMode) {
  startAndRamp();
  bus_->stop();
  emu_->processPending(0);
  for (std::size_t i = 0; i < kMotors; ++i) {
    EXPECT_EQ(emu_->specialCount(i, SpecialFrame::kExitMotorMode), 1u);
    EXPECT_FALSE(emu_->enabled(i));
  }
  bus_->tick(t_us_);  // no-op once stopped
  EXPECT_EQ(emu_->processPending(0), 0u);
  bus_->start(t_us_);
  bus_.reset();  // destructor
  emu_->processPending(0);
  for (std::size_t i = 0; i < kMotors; ++i)
    EXPECT_EQ(emu_->specialCount(i, SpecialFrame::kExitMotorMode), 2u);
}

TEST_F(MotorBusTest, CommandTimeoutDampsAndRecoveryRamps) {
  startAndRamp();
  for (int k = 0; k < 60; ++k) cycle(false);  // > 50 ms without a command
  EXPECT_EQ(bus_->mode(), CommandMode::kDamping);
  EXPECT_TRUE(allDamped());
  EXPECT_EQ(bus_->faults(), kFaultNone);  // not latched
  cycle();
  EXPECT_EQ(bus_->mode(), CommandMode::kRamping);
}

TEST_F(MotorBusTest, CommandClampedToJointLimitsAndMeasuredLimitFaults) {
  startAndRamp();
  cmd_[1] = JointCommand{5.0, 100.0, 500.0, 10.0, 0.5};
  cycle();
  EXPECT_GE(bus_->stats().commands_clamped, 1u);
  const JointMotorMap m1(cfg_.motors[1]);
  const MotorPlantInput& in = emu_->lastInput(1);
  EXPECT_NEAR(m1.jointPosition(in.q_des), 1.5, 1e-3);
  EXPECT_NEAR(std::fabs(in.qd_des) / 6.0, 5.0, 0.1);
  EXPECT_NEAR(std::fabs(in.tau_ff) * 6.0, 30.0, 0.1);
  EXPECT_EQ(bus_->faults(), kFaultNone);
  // Measured joint 4 beyond q_max + margin -> fault -> damping everywhere.
  plant_.q[4] = cfg_.motors[4].offset + 6.0 * 1.7;
  cycle();
  cycle();
  EXPECT_TRUE(bus_->faults() & kFaultLimit);
  EXPECT_TRUE(allDamped());
}

TEST_F(MotorBusTest, MotorErrorCodeFaults) {
  startAndRamp();
  plant_.error[5] = 7;
  cycle();
  cycle();
  EXPECT_TRUE(bus_->status(5).faults & kFaultMotorError);
  EXPECT_EQ(bus_->status(5).reply.error_code, 7);
  EXPECT_TRUE(allDamped());
}

TEST_F(MotorBusTest, MultiTurnJointPositionAcrossWrap) {
  startAndRamp();
  // Motor 0 (gear 6) turns slowly through several wraps of its ±12.5 rad field.
  double q = cfg_.motors[0].offset;
  for (int k = 0; k < 3000; ++k) {
    q += 0.03;  // 30 rad/s at 1 kHz
    plant_.q[0] = q;
    cycle();
    ASSERT_NEAR(bus_->status(0).motor_position, q, quantStep(-12.5, 12.5, 16)) << k;
  }
  EXPECT_NEAR(bus_->status(0).joint.q, (q - cfg_.motors[0].offset) / 6.0, 1e-3);
}

TEST_F(MotorBusTest, ForeignAndMalformedRepliesCounted) {
  startAndRamp();
  can_frame f{};
  f.can_id = 0;
  f.can_dlc = 5;
  motor_ep_->send(f);
  f.can_dlc = 6;
  f.data[0] = 99;
  motor_ep_->send(f);
  cycle();
  EXPECT_EQ(bus_->stats().replies_malformed, 1u);
  EXPECT_EQ(bus_->stats().replies_unknown_motor, 1u);
}

// A babbling node floods the bus with garbage (20 frames per 1 ms tick: more than a 1 Mbit/s
// CAN bus carries, ~8 per ms): frames with ids no motor replies on never pass the receive filter
// (as SocketCAN's), those on a reply id with a wrong length are counted as malformed, every
// motor's reply still gets through, nothing faults and the commands keep reaching the motors.
TEST_F(MotorBusTest, GarbageFloodIsFilteredOrCountedAndTheMotorsStillAnswer) {
  startAndRamp();
  const auto malformed0 = bus_->stats().replies_malformed;
  std::uint32_t x = 12345;
  auto rnd = [&x] { return x = x * 1664525u + 1013904223u; };
  int on_reply_id = 0;
  for (int k = 0; k < 500; ++k) {
    for (int j = 0; j < 20; ++j) {
      can_frame f{};
      f.can_id = 0x700 + (rnd() % 0x80);  // ids no motor uses
      f.can_dlc = static_cast<std::uint8_t>(rnd() % 9);
      for (auto& b : f.data) b = static_cast<std::uint8_t>(rnd());
      if (j % 5 == 0) {  // a wrong-length frame on the motors' reply id
        f.can_id = 0;
        f.can_dlc = 3;
        ++on_reply_id;
      }
      motor_ep_->send(f);
    }
    cycle();
    ASSERT_EQ(bus_->mode(), CommandMode::kActive) << "tick " << k;
  }
  EXPECT_EQ(bus_->stats().replies_malformed - malformed0, static_cast<std::uint64_t>(on_reply_id));
  EXPECT_EQ(bus_->faults(), rpc::can::kFaultNone);
  for (std::size_t i = 0; i < kMotors; ++i) EXPECT_FALSE(motorDamped(i)) << "motor " << i << " still commanded";
}

TEST_F(MotorBusTest, TickIsAllocationFree) {
  startAndRamp();
  rpc::test::AllocGuard g;
  for (int k = 0; k < 200; ++k) cycle();
  emu_->setMotorSilent(1, true);
  for (int k = 0; k < 10; ++k) cycle();
  bus_->setEstop(true);
  cycle();
  EXPECT_EQ(g.count(), 0u);
  EXPECT_TRUE(allDamped());
}

}  // namespace
}  // namespace rpc::can
