// HwDevice in-process: the arm's bridge config over a LoopbackCanBus against a MotorEmulator
// (static plant in a thread). Joint order and mapping into SensorData, the policy's damping and
// e-stop reaching the motors, the IMU staleness fault and the foot force source (none of which
// needs LCM; the command policy itself is tests/bridge).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "alloc_counter.hpp"
#include "rpc/can/joint_motor_map.hpp"
#include "rpc/can/loopback_can_bus.hpp"
#include "rpc/can/motor_emulator.hpp"
#include "rpc/hw_bridge/hw_device.hpp"

namespace {

using namespace rpc::hw_bridge;

class DeviceFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_ = load_hw_config("config/hw/arm.yaml");
    cfg_.imu.stale_action = StaleAction::kFault;
    cfg_.imu.timeout_s = 0.05;
    cfg_.num_feet = 2;  // a foot force source on the arm, to test its handling
    cfg_.foot_force.lcm = true;
    cfg_.foot_force.timeout_s = 0.05;
    cfg_.lockstep_reply_wait_s = 0.05;
    bridge_ep_ = loop_.connect("bridge");
    motor_ep_ = loop_.connect("motors");
    std::vector<rpc::can::EmulatedMotor> motors;
    for (std::size_t m = 0; m < cfg_.can.motors.size(); ++m) {
      const auto& mc = cfg_.can.motors[m];
      motors.push_back({mc.can_id, mc.ranges, 8, 0});
      q_joint_.push_back(0.1 * static_cast<double>(m + 1) * (m == 3 ? -1.0 : 1.0));  // joint4 range is negative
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
    dev_ = std::make_unique<HwDevice>(cfg_, std::vector<rpc::can::CanTransport*>{bridge_ep_.get()});
    thread_ = std::thread([this] {
      while (!stop_) emulator_->processPending(1000);
    });
    std::string err;
    ASSERT_TRUE(dev_->start(&err)) << err;
    sensors_.resize(cfg_.description.num_joints(), cfg_.num_feet);
    targets_.resize(cfg_.description.num_joints());
  }
  void TearDown() override {
    dev_.reset();  // exit motor mode while the emulator still runs
    stop_ = true;
    thread_.join();
  }
  void hold(double kp) {
    for (int j = 0; j < targets_.num_joints(); ++j) targets_.q_des[j] = q_joint_[static_cast<std::size_t>(j)];
    targets_.kp.setConstant(kp);
    targets_.kd.setConstant(2.0);
  }
  void tick() {
    t_us_ += 1000;
    dev_->step(targets_, t_us_);
    dev_->read(sensors_);
  }

  HwBridgeConfig cfg_;
  rpc::can::LoopbackCanBus loop_;
  std::unique_ptr<rpc::can::LoopbackCanBus::Endpoint> bridge_ep_, motor_ep_;
  std::vector<double> q_joint_, q_motor_;
  std::unique_ptr<rpc::can::MotorEmulator> emulator_;
  std::unique_ptr<HwDevice> dev_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  int64_t t_us_ = 0;
  rpc::interface::SensorData sensors_;
  rpc::interface::JointTargets targets_;
};

TEST_F(DeviceFixture, SensorsAreInUrdfOrderThroughTheMotorMap) {
  dev_->on_imu(ImuSample{}, t_us_);
  tick();
  ASSERT_EQ(sensors_.num_joints(), 8);
  const auto& layout = dev_->layout();
  for (int j = 0; j < 8; ++j) {
    const auto& mc = cfg_.can.motors[static_cast<std::size_t>(layout.motor_of_joint[static_cast<std::size_t>(j)])];
    const double step = (mc.ranges.p_max - mc.ranges.p_min) / 65535.0 / mc.gear_ratio;
    EXPECT_NEAR(sensors_.q[j], q_joint_[static_cast<std::size_t>(j)], step) << layout.joint_names[static_cast<std::size_t>(j)];
  }
  EXPECT_EQ(sensors_.num_feet(), 2);
}

TEST_F(DeviceFixture, TargetsReachTheMotorsAndTheEstopDampsThemOnTheBus) {
  dev_->on_imu(ImuSample{}, t_us_);
  hold(100.0);
  tick();
  tick();
  const auto& mc0 = cfg_.can.motors[0];
  EXPECT_NEAR(emulator_->lastInput(0).kp * mc0.gear_ratio * mc0.gear_ratio, 100.0,
              mc0.ranges.kp_max / 4095.0 * mc0.gear_ratio * mc0.gear_ratio);
  dev_->set_estop(true);
  tick();
  tick();
  EXPECT_FALSE(dev_->fault()) << "the e-stop alone is the policy's mode, not a device fault";
  for (std::size_t m = 0; m < emulator_->size(); ++m) EXPECT_EQ(emulator_->lastInput(m).kp, 0.0) << "bus e-stop";
  dev_->set_estop(false);
  tick();
  tick();
  EXPECT_GT(emulator_->lastInput(0).kp, 0.0) << "released: the bus takes commands again";
}

TEST_F(DeviceFixture, StaleImuIsAFaultThatDampsEveryMotor) {
  dev_->on_imu(ImuSample{}, t_us_);
  hold(100.0);
  tick();
  EXPECT_FALSE(dev_->imu_stale());
  EXPECT_FALSE(dev_->fault());
  t_us_ += 60000;  // 60 ms of robot time without IMU > 50 ms timeout
  tick();
  tick();
  EXPECT_TRUE(dev_->imu_stale());
  EXPECT_TRUE(dev_->fault());
  EXPECT_NE(dev_->describe_fault().find("IMU fault"), std::string::npos) << dev_->describe_fault();
  for (std::size_t m = 0; m < emulator_->size(); ++m) EXPECT_EQ(emulator_->lastInput(m).kp, 0.0);
  dev_->on_imu(ImuSample{}, t_us_);
  dev_->set_estop(false);
  tick();
  EXPECT_TRUE(dev_->fault()) << "an IMU fault stays latched";
  ImuSample nan;
  nan.gyro_I.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(dev_->on_imu(nan, t_us_));
}

TEST_F(DeviceFixture, FootForceSourceReachesSensorsAndGoesToZeroWhenStale) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> w(6, 2);
  w.col(0) << 1, 2, 150, 0.1, 0.2, 0.3;
  w.col(1) << 0, 0, 250, 0, 0, 0;
  EXPECT_TRUE(dev_->on_foot_wrench(w, t_us_));
  tick();
  EXPECT_EQ(sensors_.foot_wrench_S(2, 0), 150.0);
  EXPECT_EQ(sensors_.foot_wrench_S(2, 1), 250.0);
  EXPECT_FALSE(dev_->foot_force_stale());
  Eigen::Matrix<double, 6, Eigen::Dynamic> one(6, 1);
  one.setZero();
  EXPECT_FALSE(dev_->on_foot_wrench(one, t_us_)) << "wrong foot count";
  Eigen::Matrix<double, 6, Eigen::Dynamic> bad = w;
  bad(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(dev_->on_foot_wrench(bad, t_us_)) << "NaN";
  t_us_ += 60000;
  tick();
  EXPECT_TRUE(dev_->foot_force_stale());
  EXPECT_EQ(sensors_.foot_wrench_S(2, 1), 0.0) << "stale force -> zeros";
  EXPECT_NE(dev_->describe_fault().find("foot force stale"), std::string::npos);
}

// The servo-tick path of the device (targets in, CAN round trip, sensors out) does not touch the
// heap.
TEST_F(DeviceFixture, TickIsAllocationFree) {
  dev_->on_imu(ImuSample{}, t_us_);
  hold(50.0);
  tick();
  std::size_t allocations = 0;
  for (int k = 0; k < 100; ++k) {
    dev_->on_imu(ImuSample{}, t_us_);
    rpc::test::AllocGuard g;
    tick();
    allocations += g.count();
  }
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
