// BridgePolicy: THE command policy of both bridges (sim_bridge and hw_bridge), in one place.
// A bridge device (physics or motors) applies what decide() returns; nothing else decides what
// the joints get. Swapping the simulator for the hardware changes the device, not the policy
// (tests/bridge runs one policy table against both devices).
//
// Accepting a JOINT_COMMAND (accept()):
//   rejected and counted, the previous valid command staying in force, when
//     - its joint count is not the robot's                          (kWrongSize)
//     - any field holds a NaN or Inf (passive joints included)       (kNonFinite)
//     - any kp or kd is negative                                      (kNegativeGain)
//     - its utime is older than the last accepted command's           (kStale)
//   otherwise stored, clamped per joint to the robot's limits: q_des to [q_min, q_max] (finite
//   limits), qd_des to +-qd_max (when the robot gives one), tau_ff to +-effort (a passive joint:
//   0); the clamped commands are counted. A rejected command never latches anything: a single
//   stray datagram cannot take the robot down, and a controller that keeps sending garbage is
//   caught by the timeout below.
// Deciding a tick (decide(now, q_measured, device_fault)), the first that applies:
//   kFault    the device reports a latched fault (silent motor, limit, IMU)   -> damping
//   kEstop    the e-stop is engaged (latched until released)                  -> damping
//   kDamping  the bridge is stopping (begin_shutdown(): SIGTERM, the supervisor gone): damping
//             for shutdown_damping_s, then the device stops (hardware: exit motor mode)
//   kDamping  no valid command since start or since the e-stop was released   -> damping
//   kHold     the newest command is older than command_timeout (robot time, measured from the
//             utime it echoes) but not older than command_timeout + hold_time: the last command's
//             q_des, kp, kd and tau_ff, with qd_des = 0 (the robot keeps its posture while a
//             restarted controller comes back)
//   kDamping  older than that (commands lost)
//   kDamping  the command asks for damping (MODE_DAMPING)
//   kNormal   the command; entering kNormal from any other mode but kHold ramps the gains over
//             gain_ramp_time: kp = a kp_cmd, kd = (1 - a) kd_damp + a kd_cmd, tau_ff = a tau_ff,
//             qd_des = a qd_des, a = (now - t_enter) / gain_ramp_time clamped to [0, 1]
//   damping = q_des = measured q, qd_des = 0, kp = 0, kd = damping_kd (per joint), tau_ff = 0,
//   i.e. tau = -kd_damp qd.
// E-stop: set_estop(true) latches; set_estop(false) releases and forgets the stored command, so
// the joints stay in damping until a command newer than the release arrives (then ramped).
// Real-time safety: accept() and decide() do not allocate and do not throw (sizes fixed at
// construction).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "rpc/interface/bridge_mode.hpp"
#include "rpc/interface/joint_command.hpp"
#include "rpc/interface/joint_targets.hpp"

namespace rpc::bridge {

using rpc::interface::BridgeMode;

/// The `bridge:` section shared by every bridge config (rpc::bridge::load_bridge_settings).
struct BridgeSettings {
  bool lockstep = true;               ///< lockstep (tests, benchmarks) or real time
  double lockstep_timeout_s = 2.0;    ///< [s wall] wait for JOINT_COMMAND(k), then tick anyway
  double republish_period_s = 0.1;    ///< [s wall] lockstep: re-send SENSORS(k) while waiting
  /// Lockstep no faster than this multiple of real time (0: as fast as the loop goes). 1 keeps a
  /// deterministic run watchable at the pace of the robot (the viewer, a demo).
  double max_rtf = 0.0;
  double command_timeout_s = 0.05;    ///< [s robot] a command older than this is lost
  double hold_time_s = 0.0;           ///< [s robot] hold after the timeout, then damp (0: damp)
  double gain_ramp_time_s = 0.2;      ///< [s robot] damping -> command gain ramp
  double shutdown_damping_s = 0.3;    ///< [s] damping ticks on stop before the device stops
  Eigen::VectorXd damping_kd;         ///< [N m s/rad] per joint
};

/// Per-joint limits the policy clamps commands to (rpc::model order).
struct JointLimits {
  Eigen::VectorXd q_min, q_max, qd_max, effort_max;  ///< qd_max 0: none; effort 0: passive
};

/// What a device applies this tick (the joint impedance; the device clamps tau to its limits).
using rpc::interface::JointTargets;

enum class CommandVerdict : uint8_t { kAccepted, kWrongSize, kNonFinite, kNegativeGain, kStale, kCount };
const char* to_string(CommandVerdict v);

/// Why the joints are not in kNormal (or kNone).
enum class ModeReason : uint8_t { kNone, kNoCommand, kTimeout, kCommanded, kEstop, kFault, kHold, kShutdown };
const char* to_string(ModeReason r);

class BridgePolicy {
 public:
  /// Throws std::invalid_argument when the sizes disagree.
  BridgePolicy(const BridgeSettings& settings, const JointLimits& limits);

  CommandVerdict accept(const rpc::interface::JointCommand& cmd);
  void set_estop(bool engaged);
  bool estop() const { return estop_; }
  /// From now on every tick is damping (irreversible: the bridge is stopping).
  void begin_shutdown() { shutdown_ = true; }
  bool shutting_down() const { return shutdown_; }
  /// The targets for the tick at robot time `now_utime`.
  const JointTargets& decide(int64_t now_utime, const Eigen::VectorXd& q_measured, bool device_fault);

  BridgeMode mode() const { return mode_; }
  ModeReason reason() const { return reason_; }
  /// "normal", "hold: command timeout", "damping: e-stop engaged", ...
  const char* describe() const;
  int num_joints() const { return static_cast<int>(targets_.q_des.size()); }
  const BridgeSettings& settings() const { return s_; }

  int64_t accepted() const { return accepted_; }
  int64_t rejected(CommandVerdict v) const { return rejected_[static_cast<std::size_t>(v)]; }
  int64_t rejected_total() const;
  int64_t clamped() const { return clamped_; }
  /// Transitions out of kNormal (into damping, hold, e-stop or fault).
  int64_t safety_entries() const { return safety_entries_; }
  int64_t hold_entries() const { return hold_entries_; }
  int64_t last_command_seq() const { return cmd_.seq; }
  bool has_command() const { return have_; }

 private:
  void damping(const Eigen::VectorXd& q_measured);

  BridgeSettings s_;
  JointLimits lim_;
  rpc::interface::JointCommand cmd_;
  JointTargets targets_;
  bool have_ = false;
  bool estop_ = false;
  bool shutdown_ = false;
  BridgeMode mode_ = BridgeMode::kDamping;
  ModeReason reason_ = ModeReason::kNoCommand;
  int64_t normal_since_ = 0;
  int64_t accepted_ = 0;
  std::array<int64_t, static_cast<std::size_t>(CommandVerdict::kCount)> rejected_{};
  int64_t clamped_ = 0;
  int64_t safety_entries_ = 0;
  int64_t hold_entries_ = 0;
};

}  // namespace rpc::bridge
