// EmulatedRobot: the physics behind the emulated CAN motors. A simulated robot (rpc::sim::SimRobot
// from the sim_bridge config: same robot file, physics, initial posture) whose actuated joints are
// driven by the impedance commands the motors receive on the bus (no bridge policy: motors do
// what they are told).
//
// Time: lockstep on the bus. One physics servo tick (servo_dt, sim config substeps) per command
// ROUND: a round is complete when every motor received one frame since the last tick; a second
// frame for a motor that already has one also closes the round (a lost frame never stalls the
// physics). No frames, no time: with no bridge the robot is frozen, like sim_bridge in lockstep.
//
// Per frame (MotorPlant): the command is stored and the reply state is the CURRENT joint state
// (before this round's command acts: a real driver answers with its latest measurement), mapped
// into motor space with the inverse of the bridge's JointMotorMap:
//   q_m = s g q_j + o, qd_m = s g qd_j, reply current = (s tau_j / g) / torque_per_reply_unit.
// Per tick: motor commands -> joint impedance via JointMotorMap::toJoint (q_j = s (q_m - o) / g,
// kp_j = g^2 kp_m, ...); SimRobot evaluates tau = tau_ff + kp (q_des - q) + kd (qd_des - qd)
// at EVERY physics substep, clamped to the URDF effort. A disabled motor (not in motor mode) is
// limp: zero gains and torque. Passive joints get zero torque (coupled by the simulator).
// So there is one servo tick of actuation delay between a reply and the command answering it.
// Real-time safety: on_frame() and step() do not allocate after construction.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "rpc/can/joint_motor_map.hpp"
#include "rpc/can/motor_emulator.hpp"
#include "rpc/hw_bridge/emulator_config.hpp"
#include "rpc/hw_bridge/joint_layout.hpp"
#include "rpc/interface/joint_targets.hpp"
#include "rpc/sim/sim_robot.hpp"

namespace rpc::hw_bridge {

class EmulatedRobot {
 public:
  /// Throws rpc::config::ConfigError when the layout does not match the simulated joints.
  EmulatedRobot(const EmulatorConfig& cfg, JointLayout layout);

  /// MotorPlant body for motor m (index in cfg.bridge.can.motors).
  rpc::can::MotorPlantOutput on_frame(std::size_t m, const rpc::can::MotorPlantInput& in);
  /// Runs the physics tick if every motor has a frame for this round. Returns true if it did.
  bool step_if_round_complete();
  /// Called after every physics tick, wherever it ran (a round closed by a frame of the next
  /// round steps inside on_frame): per-round observers (ground truth, fingerprints) see each one.
  void set_after_step(std::function<void()> f) { after_step_ = std::move(f); }

  rpc::sim::SimRobot& sim() { return sim_; }
  /// Tick of the current physics state (k = 1, 2, ...) and its robot time (k - 1) servo_dt.
  int64_t seq() const { return seq_; }
  int64_t utime() const { return utime_; }
  std::size_t num_motors() const { return maps_.size(); }
  int64_t rounds() const { return rounds_; }
  /// Input of the last completed round for motor m (motor side).
  const rpc::can::MotorPlantInput& round_input(std::size_t m) const { return last_round_[m]; }

 private:
  void step();

  rpc::sim::SimRobot sim_;
  int64_t seq_ = 1;
  int64_t utime_ = 0;
  int64_t period_us_ = 1000;
  JointLayout layout_;
  std::vector<rpc::can::JointMotorMap> maps_;
  std::vector<double> torque_per_unit_;
  std::vector<rpc::can::MotorPlantInput> in_, last_round_;
  std::vector<char> got_;
  std::size_t got_count_ = 0;
  rpc::interface::JointTargets targets_;
  std::uint8_t temperature_;
  int64_t rounds_ = 0;
  std::function<void()> after_step_;
};

}  // namespace rpc::hw_bridge
