// SimBridgeCore: the safety and actuation logic of sim_bridge, without LCM.
//
// Holds the newest valid JOINT_COMMAND and, at every physics step (substep),
// evaluates the joint impedance law on the current joint state
//     tau = tau_ff + kp (q_des - q) + kd (qd_des - qd)
// clamped to each joint's URDF effort limit (passive joints: 0), then steps
// the backend. It falls back to joint damping  tau = -kd_damp qd  (clamped) when
//   - no valid command has been accepted yet,
//   - the command is older than `command_timeout` of robot time (its utime is
//     the tick it answers),
//   - a command was rejected (NaN/Inf, wrong size) — until a valid one arrives,
//   - the command itself asks for damping (mode MODE_DAMPING),
//   - the e-stop is engaged (latched until set_estop(false)).
// Every rejection and every entry into damping is counted.
// Real-time safety: accept_command() and tick() do not allocate (vectors are
// sized in the constructor); no exceptions after construction.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "rpc/joint_command_t.hpp"
#include "rpc/sim/physics_backend.hpp"

namespace rpc::sim_bridge {

using rpc::sim::PhysicsBackend;

struct BridgeSettings {
  Eigen::VectorXd effort_limit;     ///< per joint [N m]; 0 = passive joint
  double damping_kd = 2.0;          ///< [N m s/rad]
  double command_timeout_s = 0.05;  ///< robot time
  int substeps = 1;                 ///< physics steps per servo tick
};

enum class BridgeMode { kNoCommand, kNormal, kTimeout, kRejected, kCommandedDamping, kEstop };
const char* to_string(BridgeMode mode);

class SimBridgeCore {
 public:
  SimBridgeCore(PhysicsBackend& backend, BridgeSettings settings);

  /// Validates and stores a command. Returns false (and counts it) when it is
  /// rejected: wrong joint count, or a NaN/Inf in any field.
  bool accept_command(const rpc::joint_command_t& cmd);
  void set_estop(bool engaged);
  bool estop() const { return estop_; }

  /// One servo tick at robot time `now_utime`: `substeps` physics steps.
  void tick(int64_t now_utime);

  BridgeMode mode() const { return mode_; }
  bool damping() const { return mode_ != BridgeMode::kNormal; }
  int64_t commands_accepted() const { return accepted_; }
  int64_t commands_rejected() const { return rejected_; }
  int64_t damping_entries() const { return damping_entries_; }
  int64_t last_command_seq() const { return last_seq_; }
  const Eigen::VectorXd& applied_tau() const { return tau_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }

 private:
  BridgeMode decide_mode(int64_t now_utime) const;
  void compute_tau(BridgeMode mode);

  PhysicsBackend& backend_;
  BridgeSettings s_;
  Eigen::VectorXd q_des_, qd_des_, kp_, kd_, tau_ff_;
  Eigen::VectorXd q_, qd_, tau_;
  int64_t cmd_utime_ = 0;
  int64_t last_seq_ = -1;
  bool have_command_ = false;
  bool rejected_latched_ = false;
  bool commanded_damping_ = false;
  bool estop_ = false;
  BridgeMode mode_ = BridgeMode::kNoCommand;
  int64_t accepted_ = 0;
  int64_t rejected_ = 0;
  int64_t damping_entries_ = 0;
};

}  // namespace rpc::sim_bridge
