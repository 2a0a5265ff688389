// SimBridgeNode: sim_bridge. The one bridge core (rpc::bridge::BridgeNode: servo loop, policy,
// SENSORS, ESTOP, ROBOT_DESCRIPTION) over a simulated robot (rpc::sim::SimRobot, MuJoCo or ODE),
// plus what only a simulator has:
//   - GROUND_TRUTH(k) right after SENSORS(k) (base pose and twist, CoM, contacts, non-foot
//     contacts);
//   - DISTURBANCE: a push on a named body from robot time effect_utime (0: the next tick) for
//     `duration` of robot time, so a scripted push lands on the same tick in every run;
//   - OPERATOR "release-fixture" (at its effect time): releases the virtual base fixture.
//   sim_bridge --config config/sim/<robot>_<engine>.yaml [--mode lockstep|realtime]
#pragma once

#include <memory>

#include "rpc/bridge/bridge_node.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/interface/ground_truth.hpp"
#include "rpc/node/event_queue.hpp"
#include "rpc/operator_command_t.hpp"
#include "rpc/sim/sim_robot.hpp"
#include "rpc/wrench_disturbance_t.hpp"

namespace rpc::sim_bridge {

/// SimRobot as a bridge device.
class SimDevice final : public rpc::bridge::BridgeDevice {
 public:
  explicit SimDevice(const rpc::sim::SimConfig& cfg) : robot_(cfg) {}
  const char* kind() const override { return robot_.backend().engine_name(); }
  void read(rpc::interface::SensorData& out) override { robot_.read(out); }
  void step(const rpc::interface::JointTargets& t, int64_t now_utime) override { robot_.step(t, now_utime); }
  bool reports_fixture() const override { return robot_.fixture_active(); }
  rpc::sim::SimRobot& robot() { return robot_; }

 private:
  rpc::sim::SimRobot robot_;
};

class SimBridgeNode final : public rpc::bridge::BridgeNode {
 public:
  SimBridgeNode(rpc::node::NodeContext& ctx, const rpc::robot::RobotDescription& robot,
                const rpc::bridge::BridgeSettings& settings, const rpc::sim::SimConfig& sim);
  /// From the command line; --mode overrides bridge.mode.
  static std::unique_ptr<rpc::node::Node> make(rpc::node::NodeContext& ctx);

  rpc::sim::SimRobot& sim() { return static_cast<SimDevice&>(device()).robot(); }

 private:
  void after_publish(bool repeat) override;
  void before_step(int64_t utime) override;
  void on_disturbance(const rpc::wrench_disturbance_t& m);
  void on_operator(const rpc::operator_command_t& m);

  rpc::interface::GroundTruth truth_;
  rpc::ground_truth_t truth_msg_{};
  rpc::node::EventQueue<rpc::operator_command_t> operators_{8};
  rpc::bus::ChannelStats* disturbance_ch_;
};

}  // namespace rpc::sim_bridge
