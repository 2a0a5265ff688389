// MotorBus over several buses, loaded from the example YAML (tests/can/data/quadruped_bridge.yaml):
// 12 motors on 4 buses, one MotorEmulator per bus. Runs once with in-process LoopbackCanBus
// transports and once with UdpCanTransport pairs (the ppoll path over several fds). Checks that
// every motor is commanded and replies through its own bus, that 6- and 8-byte replies are both
// decoded, that the ticks are allocation-free, and that one silent bus puts every motor of every
// bus in damping.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "rpc/can/bridge_config_loader.hpp"
#include "rpc/can/loopback_can_bus.hpp"
#include "rpc/can/motor_bus.hpp"
#include "rpc/can/motor_emulator.hpp"
#include "rpc/can/udp_can_transport.hpp"

namespace rpc::can {
namespace {

const std::string kConfig = std::string(RPC_SOURCE_DIR) + "/tests/can/data/quadruped_bridge.yaml";

class MultiBus : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    cfg_ = loadBridgeConfig(kConfig);
    ASSERT_EQ(cfg_.motors.size(), 12u);
    ASSERT_EQ(cfg_.buses.size(), 4u);
    std::vector<CanTransport*> bridge_side;
    for (std::size_t b = 0; b < cfg_.buses.size(); ++b) {
      if (GetParam()) {
        auto bt = std::make_unique<UdpCanTransport>(cfg_.buses[b].name, 0, 0);
        auto mt = std::make_unique<UdpCanTransport>("m" + cfg_.buses[b].name, 0, bt->localPort());
        bt->setRemotePort(mt->localPort());
        bridge_.push_back(std::move(bt));
        motors_.push_back(std::move(mt));
      } else {
        loops_.push_back(std::make_unique<LoopbackCanBus>());
        bridge_.push_back(loops_.back()->connect("bridge"));
        motors_.push_back(loops_.back()->connect("motors"));
      }
      bridge_side.push_back(bridge_.back().get());
      std::vector<EmulatedMotor> em;
      std::vector<double> home;
      for (const MotorConfig& m : cfg_.motors) {
        if (m.bus != cfg_.buses[b].name) continue;
        em.push_back(EmulatedMotor{m.can_id, m.ranges, cfg_.buses[b].reply_length, 0});
        // Motor position of the joint at the middle of its range.
        home.push_back(JointMotorMap(m).motorPosition(0.5 * (m.limits.q_min + m.limits.q_max)));
      }
      emus_.push_back(std::make_unique<MotorEmulator>(
          em, *motors_.back(), [home](std::size_t i, const MotorPlantInput&) {
            return MotorPlantOutput{home[i], 0.0, 1.0, 40, 0};
          }));
    }
    bus_ = std::make_unique<MotorBus>(cfg_, bridge_side);
    for (const MotorConfig& m : cfg_.motors) {
      cmd_.push_back(JointCommand{0.5 * (m.limits.q_min + m.limits.q_max), 0, 0, 20, 0.5});
    }
  }

  void cycle() {
    bus_->setCommand(cmd_.data(), cmd_.size(), t_);
    bus_->tick(t_);
    for (auto& e : emus_) e->processPending(GetParam() ? 20000 : 0);
    bus_->collectReplies(GetParam() ? 50000 : 0);
    t_ += 1000;
  }

  BridgeConfig cfg_;
  std::vector<std::unique_ptr<LoopbackCanBus>> loops_;
  std::vector<std::unique_ptr<CanTransport>> bridge_, motors_;
  std::vector<std::unique_ptr<MotorEmulator>> emus_;
  std::unique_ptr<MotorBus> bus_;
  std::vector<JointCommand> cmd_;
  std::int64_t t_ = 0;
};

TEST_P(MultiBus, EveryMotorOnItsBusAndOneSilentBusDampsAll) {
  bus_->start(t_);
  for (auto& e : emus_) e->processPending(GetParam() ? 20000 : 0);
  {
    rpc::test::AllocGuard g;  // bridge + emulators over 4 transports: no heap use per tick
    for (int k = 0; k < 20; ++k) cycle();
    EXPECT_EQ(g.count(), 0u);
  }
  EXPECT_EQ(bus_->faults(), kFaultNone);
  EXPECT_EQ(bus_->stats().missed_replies, 0u);
  for (std::size_t i = 0; i < bus_->size(); ++i) {
    const MotorConfig& m = cfg_.motors[i];
    const MotorStatus& s = bus_->status(i);
    EXPECT_TRUE(s.replied) << m.joint;
    EXPECT_NEAR(s.joint.q, 0.5 * (m.limits.q_min + m.limits.q_max), 0.01) << m.joint;
    EXPECT_NEAR(s.joint.tau, m.direction * m.gear_ratio * 0.45, 0.1) << m.joint;
    EXPECT_EQ(s.reply.has_status, m.bus == "can0" || m.bus == "can1") << m.joint;
  }
  for (auto& e : emus_) {
    for (std::size_t j = 0; j < e->size(); ++j) EXPECT_TRUE(e->enabled(j));
  }
  emus_[2]->setSilent(true);
  int ticks = 0;
  while (bus_->mode() != CommandMode::kDamping && ticks < 20) {
    cycle();
    ++ticks;
  }
  EXPECT_EQ(ticks, cfg_.safety.max_missed_replies + 1);
  cycle();  // the damping frames of the last tick are now decoded by every emulator
  for (std::size_t b = 0; b < emus_.size(); ++b) {
    for (std::size_t j = 0; j < emus_[b]->size(); ++j) {
      EXPECT_EQ(emus_[b]->lastInput(j).kp, 0.0) << "bus " << b << " motor " << j;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Transports, MultiBus, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Udp" : "Loopback"; });

}  // namespace
}  // namespace rpc::can
