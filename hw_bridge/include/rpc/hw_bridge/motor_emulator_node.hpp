// MotorEmulatorNode: motor_emulator. Plays every motor of a robot on its CAN transport(s) with
// the MIT protocol (rpc::can::MotorEmulator, one per bus), backed by simulated physics
// (EmulatedRobot: one physics tick per command round on the bus, see emulated_robot.hpp).
//   motor_emulator --config config/hw/<robot>_emulator.yaml [--udp-port-base N] [--silent-after S]
//                  [--report FILE] [--fingerprint-round N]
// Publishes, per physics tick, IMU (imu_t from the simulated IMU), GROUND_TRUTH and
// EMULATOR_SENSORS (a sensors_t of the TRUE joint state, what sim_bridge would publish as
// SENSORS: for tests), the foot force channel if configured (a sensors_t with only num_feet /
// foot_wrench, like a foot F/T sensor driver); IMU also every imu_idle_period while no command
// arrives. Silence (every reply suppressed, commands still consumed and the physics still
// ticking): after --silent-after S of robot time, or OPERATOR "motor-emulator-silent" /
// "motor-emulator-resume". After silence it watches the wire: the first round whose commands are
// all damping (kp = 0) gives the bridge's reaction time in ticks. Exit-motor-mode frames are
// counted per motor. --fingerprint-round N: hash of the true joint state after physics tick N.
// --report FILE: at exit, writes "key: value" lines: rounds, fingerprint, damping_rounds_before_exit
// (how many damping rounds the bridge sent before exit-motor-mode), silent_from_round,
// all_damping_round, damping_latency_ticks, motors, enter_motor_mode_motors,
// exit_motor_mode_motors, exit_motor_mode_frames, commands, replies_sent, replies_suppressed.
#pragma once

#include <poll.h>

#include <memory>
#include <string>
#include <vector>

#include "rpc/can/motor_emulator.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/hw_bridge/emulated_robot.hpp"
#include "rpc/imu_t.hpp"
#include "rpc/interface/ground_truth.hpp"
#include "rpc/interface/sensor_data.hpp"
#include "rpc/node/node.hpp"
#include "rpc/sensors_t.hpp"

namespace rpc::hw_bridge {

class MotorEmulatorNode final : public rpc::node::Node {
 public:
  MotorEmulatorNode(rpc::node::NodeContext& ctx, const EmulatorConfig& cfg);
  static std::unique_ptr<rpc::node::Node> make(rpc::node::NodeContext& ctx);

  void start() override;
  void poll(int64_t now_mono_us) override;
  int64_t wakeup_us() const override;
  void stop() override;
  std::vector<int> wait_fds() const override;

 private:
  void build_emulators();
  void set_silent(bool silent);
  void take_fingerprint();
  bool round_all_damping() const;
  void after_round();
  void check_damping();
  void publish_imu();
  void watch_special_frames();
  void write_report() const;

  EmulatorConfig cfg_;
  EmulatedRobot robot_;
  std::vector<std::unique_ptr<rpc::can::CanTransport>> transports_;
  std::vector<std::unique_ptr<rpc::can::MotorEmulator>> emulators_;
  std::string report_path_;
  int64_t fingerprint_round_ = 0;
  long long fingerprint_ = -1;
  int64_t damping_streak_ = 0;       ///< consecutive rounds with every motor commanded damping
  int64_t previous_streak_ = 0;      ///< the streak before the newest round
  int64_t damping_before_exit_ = -1;  ///< that streak when exit-motor-mode first arrived
  rpc::interface::SensorData true_;
  rpc::interface::GroundTruth truth_;
  rpc::sensors_t true_msg_{};
  rpc::ground_truth_t truth_msg_{};
  rpc::imu_t imu_{};
  rpc::sensors_t foot_{};  // foot force "sensor" message: num_joints 0, only foot_wrench
  int64_t last_round_ = 0;
  int64_t last_imu_us_ = 0;
  int64_t silent_from_round_ = -1;
  int64_t all_damping_round_ = -1;
  std::uint64_t exit_frames_seen_ = 0;
  bool silent_ = false;
};

}  // namespace rpc::hw_bridge
