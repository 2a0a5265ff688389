// BridgeNode: the one bridge core of sim_bridge and hw_bridge: the servo loop, the command policy
// (BridgePolicy), SENSORS, ROBOT_DESCRIPTION, ESTOP and PROCESS_STATUS. The two bridges only
// supply a BridgeDevice (and their own extra channels, in a subclass).
//
// Ticks and time. SENSORS seq k (k = 1, 2, ...) describes the state at robot time
//   utime = (k - 1) servo_dt        (simulation, and hardware in lockstep)
//   utime = monotonic time since start            (hardware in real time)
// and the JOINT_COMMAND that answers it echoes seq and utime.
//   lockstep:  publish SENSORS(k); when JOINT_COMMAND(k) arrives, decide + step, k + 1. While it
//              waits it re-sends SENSORS(k) every republish period (a late controller joins, an
//              estimator re-publishes STATE(k)); after lockstep_timeout of wall time it steps anyway
//              under the policy (which will time the stale command out) and says so once.
//   real time: a tick every servo_dt on absolute deadlines (CLOCK_MONOTONIC): decide + step with
//              the newest valid command, publish SENSORS; deadline misses are counted.
// ESTOP: engaged latches the policy's e-stop (and the device's); released needs a new command.
// --auth-key FILE (hardware launches, rpc::auth): JOINT_COMMAND must carry a valid MAC, a counter
// larger than the last one and within the clock window, else it is rejected and counted (it
// never reaches the device); an unauthenticated ESTOP may engage (anyone may stop the robot) but
// never release.
// ROBOT_DESCRIPTION (joint names and order, feet, servo_dt) is published at 1 Hz of wall time.
// PROCESS_STATUS state: running in kNormal, degraded in damping / hold, fault on a device fault;
// every mode change is logged once with its reason and robot time.
// --digest FILE: the bridge fingerprints what crossed it — every SENSORS it published (one per
// tick, repeats excluded) and every JOINT_COMMAND it accepted, FNV-1a over the encoded bytes in
// order — and writes to FILE at stop, per tick k: "tick k: <SENSORS 1..k> <JOINT_COMMANDs accepted
// before tick k stepped>" (both cumulative), plus totals. Two runs with the same line for tick k saw
// byte-identical sequences up to k; no observer (lcm-logger) that might drop a datagram is
// involved.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rpc/auth/auth.hpp"
#include "rpc/bridge/bridge_device.hpp"
#include "rpc/bridge/bridge_settings.hpp"
#include "rpc/bridge/bridge_policy.hpp"
#include "rpc/estop_t.hpp"
#include "rpc/interface/joint_command.hpp"
#include "rpc/interface/sensor_data.hpp"
#include "rpc/joint_command_t.hpp"
#include "rpc/node/node.hpp"
#include "rpc/robot/robot_description.hpp"
#include "rpc/robot_description_t.hpp"
#include "rpc/sensors_t.hpp"

namespace rpc::bridge {

class BridgeNode : public rpc::node::Node {
 public:
  /// `wall_clock_time`: robot time is the monotonic clock (hardware in real time).
  BridgeNode(rpc::node::NodeContext& ctx, const char* kind, const rpc::robot::RobotDescription& robot,
             const BridgeSettings& settings, std::unique_ptr<BridgeDevice> device, bool wall_clock_time = false);
  ~BridgeNode() override;

  void start() override;
  void poll(int64_t now_mono_us) override;
  int64_t wakeup_us() const override;
  void stop() override;

  const BridgePolicy& policy() const { return policy_; }
  BridgeDevice& device() { return *device_; }
  int64_t seq() const { return seq_; }
  int64_t utime() const { return utime_; }
  int64_t lockstep_timeouts() const { return lockstep_timeouts_; }
  /// Paced lockstep (settings.max_rtf > 0): the wall time before which tick seq_ + 1 waits.
  int64_t paced_us() const;
  uint64_t sensors_digest() const { return sensors_digest_; }
  uint64_t commands_digest() const { return commands_digest_; }
  const rpc::interface::SensorData& sensors() const { return sensors_; }
  bool started() const { return started_; }

 protected:
  /// After SENSORS(k) went out (simulation: GROUND_TRUTH(k)); `repeat` on a lockstep re-send.
  virtual void after_publish(bool repeat) { (void)repeat; }
  /// Just before the device steps from tick k (simulation: disturbances due at `utime`).
  virtual void before_step(int64_t utime) { (void)utime; }
  const rpc::robot::RobotDescription& robot() const { return robot_; }
  /// Robot time now [us]: the tick's in lockstep / simulation, the monotonic clock since start on
  /// hardware in real time (between ticks too).
  int64_t robot_now_us() const;

 private:
  void on_command(const rpc::joint_command_t& m);
  void on_estop(const rpc::estop_t& m);
  void tick();
  void read_and_publish(bool repeat);
  void report_mode();
  void shutdown_damping();
  void write_digest() const;

  rpc::robot::RobotDescription robot_;
  BridgeSettings settings_;
  std::unique_ptr<BridgeDevice> device_;
  std::unique_ptr<rpc::auth::Verifier> command_auth_, estop_auth_;
  int64_t unauthenticated_ = 0;
  BridgePolicy policy_;
  bool wall_clock_;
  rpc::bus::ChannelStats* command_ch_;
  rpc::interface::JointCommand cmd_;
  rpc::interface::SensorData sensors_;
  rpc::sensors_t sensors_msg_{};
  rpc::robot_description_t description_{};
  int64_t period_us_;
  int64_t seq_ = 1;
  int64_t utime_ = 0;
  int64_t command_seq_ = 0;
  int64_t t0_mono_us_ = 0;
  int64_t next_deadline_us_ = 0;
  int64_t waiting_since_us_ = 0;
  int64_t next_republish_us_ = 0;
  int64_t next_description_us_ = 0;
  int64_t lockstep_timeouts_ = 0;
  bool waiting_reported_ = false;
  bool started_ = false;
  BridgeMode last_mode_ = BridgeMode::kDamping;
  ModeReason last_reason_ = ModeReason::kNoCommand;
  bool last_fault_ = false;
  std::string digest_path_;
  int64_t accepted_seen_ = 0;
  uint64_t sensors_digest_ = 1469598103934665603ull;
  uint64_t commands_digest_ = 1469598103934665603ull;
  /// Per tick: cumulative SENSORS and JOINT_COMMAND digests (preallocated when --digest is given).
  std::vector<std::pair<uint64_t, uint64_t>> tick_digests_;
};

}  // namespace rpc::bridge
