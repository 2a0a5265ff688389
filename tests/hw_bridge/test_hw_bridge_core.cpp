// HwBridgeCore in-process: the arm's bridge config over a LoopbackCanBus against a MotorEmulator
// (static plant in a thread). Joint order and mapping into SENSORS, command validation,
// MODE_DAMPING commands, e-stop, and the IMU staleness fault (none of which needs LCM).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "alloc_counter.hpp"
#include "rpc/can/joint_motor_map.hpp"
#include "rpc/can/loopback_can_bus.hpp"
#include "rpc/can/motor_emulator.hpp"
#include "rpc/hw_bridge/hw_bridge_core.hpp"
#include "rpc/model/model.hpp"
#include "rpc/runtime/clock.hpp"

namespace {

using namespace rpc::hw_bridge;

class CoreFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_ = load_hw_config("config/hw/arm.yaml");
    cfg_.imu.stale_action = StaleAction::kFault;
    cfg_.imu.timeout_s = 0.05;
    cfg_.num_feet = 2;  // a foot force source on the arm, to test its handling
    cfg_.foot_force.lcm = true;
    cfg_.foot_force.timeout_s = 0.05;
    const auto model = rpc::model::Model::from_urdf(cfg_.urdf, rpc::model::BaseType::kFixed);
    layout_ = build_joint_layout(model, cfg_.can, cfg_.coupled, cfg_.file);
    bridge_ep_ = loop_.connect("bridge");
    motor_ep_ = loop_.connect("motors");
    std::vector<rpc::can::EmulatedMotor> motors;
    for (std::size_t m = 0; m < cfg_.can.motors.size(); ++m) {
      const auto& mc = cfg_.can.motors[m];
      motors.push_back({mc.can_id, mc.ranges, 8, 0});
      q_joint_.push_back(0.1 * static_cast<double>(m + 1) *
                         (m == 3 ? -1.0 : 1.0));  // joint4 range is negative
      q_motor_.push_back(rpc::can::JointMotorMap(mc).motorPosition(q_joint_.back()));
    }
    q_joint_[7] = 0.02;  // finger: metres
    q_motor_[7] = rpc::can::JointMotorMap(cfg_.can.motors[7]).motorPosition(0.02);
    emulator_ = std::make_unique<rpc::can::MotorEmulator>(
        motors, *motor_ep_, [this](std::size_t i, const rpc::can::MotorPlantInput&) {
          rpc::can::MotorPlantOutput out;
          out.q = q_motor_[i];
          return out;
        });
    core_ = std::make_unique<HwBridgeCore>(cfg_, layout_,
                                           std::vector<rpc::can::CanTransport*>{bridge_ep_.get()});
    thread_ = std::thread([this] {
      while (!stop_) emulator_->processPending(1000);
    });
    ASSERT_TRUE(core_->start(0, 1000000)) << core_->missing_motors();
  }
  void TearDown() override {
    core_.reset();  // exit motor mode while the emulator still runs
    stop_ = true;
    thread_.join();
  }
  rpc::joint_command_t hold_command() const {
    rpc::joint_command_t c;
    const auto n = static_cast<std::size_t>(layout_.num_joints());
    c.num_joints = static_cast<int16_t>(n);
    c.q_des = q_joint_;
    c.qd_des.assign(n, 0.0);
    c.kp.assign(n, 100.0);
    c.kd.assign(n, 2.0);
    c.tau_ff.assign(n, 0.0);
    return c;
  }
  void tick() {
    t_us_ += 1000;
    core_->tick(t_us_, 50000);
  }

  HwBridgeConfig cfg_;
  JointLayout layout_;
  rpc::can::LoopbackCanBus loop_;
  std::unique_ptr<rpc::can::LoopbackCanBus::Endpoint> bridge_ep_, motor_ep_;
  std::vector<double> q_joint_, q_motor_;
  std::unique_ptr<rpc::can::MotorEmulator> emulator_;
  std::unique_ptr<HwBridgeCore> core_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  int64_t t_us_ = 0;
};

TEST_F(CoreFixture, SensorsAreInUrdfOrderThroughTheMotorMap) {
  core_->on_imu(rpc::imu_t{}, t_us_);
  tick();
  rpc::sensors_t s;
  core_->fill_sensors(s, t_us_, 2);
  ASSERT_EQ(s.num_joints, 8);
  for (std::size_t j = 0; j < 8; ++j) {
    const auto& mc = cfg_.can.motors[static_cast<std::size_t>(layout_.motor_of_joint[j])];
    const double step = (mc.ranges.p_max - mc.ranges.p_min) / 65535.0 / mc.gear_ratio;
    EXPECT_NEAR(s.q[j], q_joint_[j], step) << layout_.joint_names[j];
  }
  EXPECT_EQ(s.num_feet, 2);
  EXPECT_EQ(s.bridge_mode, +rpc::sensors_t::MODE_DAMPING) << "no command yet";
}

TEST_F(CoreFixture, CommandsAreValidatedAndDampingCommandsDamp) {
  core_->on_imu(rpc::imu_t{}, t_us_);
  rpc::joint_command_t c = hold_command();
  c.utime = t_us_;
  EXPECT_EQ(core_->accept_command(c, t_us_), CommandResult::kAccepted);
  tick();
  EXPECT_EQ(core_->bridge_mode(), +rpc::sensors_t::MODE_NORMAL);
  rpc::joint_command_t bad = c;
  bad.tau_ff[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(core_->accept_command(bad, t_us_), CommandResult::kRejectedNonFinite);
  bad = c;
  bad.num_joints = 7;
  EXPECT_EQ(core_->accept_command(bad, t_us_), CommandResult::kRejectedSize);
  EXPECT_EQ(core_->rejected_nonfinite(), 1);
  EXPECT_EQ(core_->rejected_size(), 1);
  c.mode = rpc::joint_command_t::MODE_DAMPING;
  EXPECT_EQ(core_->accept_command(c, t_us_), CommandResult::kAccepted);
  tick();
  tick();
  for (std::size_t m = 0; m < emulator_->size(); ++m) {
    const auto& mc = cfg_.can.motors[m];
    EXPECT_EQ(emulator_->lastInput(m).kp, 0.0) << mc.joint;
    EXPECT_NEAR(emulator_->lastInput(m).kd, mc.damping_kd / (mc.gear_ratio * mc.gear_ratio),
                mc.ranges.kd_max / 4095.0)
        << mc.joint;
  }
}

TEST_F(CoreFixture, EstopLatchesUntilReleased) {
  core_->on_imu(rpc::imu_t{}, t_us_);
  rpc::joint_command_t c = hold_command();
  core_->accept_command(c, t_us_);
  tick();
  core_->set_estop(true);
  tick();
  tick();
  EXPECT_EQ(core_->bridge_mode(), +rpc::sensors_t::MODE_ESTOP);
  EXPECT_EQ(emulator_->lastInput(0).kp, 0.0);
  EXPECT_NE(core_->describe_faults().find("e-stop"), std::string::npos);
  core_->set_estop(false);
  c.utime = t_us_;
  core_->accept_command(c, t_us_);
  tick();
  EXPECT_EQ(core_->bridge_mode(), +rpc::sensors_t::MODE_NORMAL);
}

TEST_F(CoreFixture, StaleImuIsAFaultThatDampsEveryMotor) {
  core_->on_imu(rpc::imu_t{}, t_us_);
  rpc::joint_command_t c = hold_command();
  core_->accept_command(c, t_us_);
  tick();
  EXPECT_FALSE(core_->imu_stale());
  EXPECT_EQ(core_->bridge_mode(), +rpc::sensors_t::MODE_NORMAL);
  t_us_ += 60000;  // 60 ms of robot time without IMU > 50 ms timeout
  c.utime = t_us_;
  core_->accept_command(c, t_us_);
  tick();
  tick();
  EXPECT_TRUE(core_->imu_stale());
  EXPECT_TRUE(core_->imu_fault());
  EXPECT_EQ(core_->bridge_mode(), +rpc::sensors_t::MODE_FAULT);
  EXPECT_NE(core_->describe_faults().find("IMU fault"), std::string::npos)
      << core_->describe_faults();
  for (std::size_t m = 0; m < emulator_->size(); ++m) EXPECT_EQ(emulator_->lastInput(m).kp, 0.0);
  core_->on_imu(rpc::imu_t{}, t_us_);
  core_->set_estop(false);
  tick();
  EXPECT_EQ(core_->bridge_mode(), +rpc::sensors_t::MODE_FAULT) << "an IMU fault stays latched";
}

TEST_F(CoreFixture, FootForceSourceReachesSensorsAndGoesToZeroWhenStale) {
  rpc::sensors_t f;
  f.num_feet = 2;
  f.foot_wrench = {{1, 2, 150, 0.1, 0.2, 0.3}, {0, 0, 250, 0, 0, 0}};
  EXPECT_TRUE(core_->on_foot_wrench(f, t_us_));
  tick();
  rpc::sensors_t s;
  core_->fill_sensors(s, t_us_, 2);
  ASSERT_EQ(s.foot_wrench.size(), 2u);
  EXPECT_EQ(s.foot_wrench[0][2], 150.0);
  EXPECT_EQ(s.foot_wrench[1][2], 250.0);
  EXPECT_FALSE(core_->foot_force_stale());
  rpc::sensors_t bad = f;
  bad.num_feet = 1;
  bad.foot_wrench.resize(1);
  EXPECT_FALSE(core_->on_foot_wrench(bad, t_us_)) << "wrong foot count";
  bad = f;
  bad.foot_wrench[1][0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(core_->on_foot_wrench(bad, t_us_)) << "NaN";
  t_us_ += 60000;
  tick();
  core_->fill_sensors(s, t_us_, 3);
  EXPECT_TRUE(core_->foot_force_stale());
  EXPECT_EQ(s.foot_wrench[1][2], 0.0) << "stale force -> zeros";
  EXPECT_NE(core_->describe_faults().find("foot force stale"), std::string::npos);
}

// The servo-tick path of the bridge (command in, tick, SENSORS out) does not touch the heap once
// the message vectors have their size.
TEST_F(CoreFixture, TickIsAllocationFree) {
  core_->on_imu(rpc::imu_t{}, t_us_);
  rpc::joint_command_t c = hold_command();
  rpc::sensors_t s;
  core_->accept_command(c, t_us_);
  tick();
  core_->fill_sensors(s, t_us_, 1);
  std::size_t allocations = 0;
  for (int k = 0; k < 100; ++k) {
    c.utime = t_us_;
    core_->on_imu(rpc::imu_t{}, t_us_);
    rpc::test::AllocGuard g;
    core_->accept_command(c, t_us_);
    tick();
    core_->fill_sensors(s, t_us_, k + 2);
    allocations += g.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(s.bridge_mode, +rpc::sensors_t::MODE_NORMAL);
}

}  // namespace
