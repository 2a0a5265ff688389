// SimBridgeApp: everything sim_bridge does except talking LCM — builds the
// backend chosen by config, places the robot in its initial posture on the
// ground, runs servo ticks through SimBridgeCore, applies disturbances and the
// optional virtual fixture, and fills the outgoing messages.
//
// Time: tick k (k = 1, 2, ...) publishes SENSORS with seq = k and
// utime = k * servo_dt in microseconds of robot time; the command that answers
// it carries the same seq/utime.
// Real-time safety: tick() and the fill_*() functions do not allocate once the
// message vectors have their size (they are resized only when wrong).
#pragma once

#include <memory>
#include <random>

#include "rpc/ground_truth_t.hpp"
#include "rpc/robot_description_t.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/sim_bridge/sim_bridge_core.hpp"
#include "rpc/sim_bridge/sim_config.hpp"
#include "rpc/wrench_disturbance_t.hpp"

namespace rpc::sim_bridge {

/// Creates the backend named by cfg.engine ("mujoco" or "ode").
std::unique_ptr<PhysicsBackend> make_backend(const SimConfig& cfg);

class SimBridgeApp {
 public:
  explicit SimBridgeApp(const SimConfig& cfg);

  PhysicsBackend& backend() { return *backend_; }
  SimBridgeCore& core() { return *core_; }
  const SimConfig& config() const { return cfg_; }

  /// Sequence number and robot time of the state the next SENSORS describes.
  int64_t seq() const { return seq_; }
  int64_t utime() const { return utime_; }

  /// Advances one servo tick (seq and utime increase by one tick).
  void tick();

  /// Starts an external wrench (body looked up by name; an unknown body is
  /// reported by the returned false and `error`).
  bool apply_disturbance(const rpc::wrench_disturbance_t& d, std::string* error);
  void release_fixture();
  bool fixture_active() const { return fixture_active_; }

  void fill_sensors(rpc::sensors_t& msg);
  void fill_truth(rpc::ground_truth_t& msg);
  void fill_description(rpc::robot_description_t& msg) const;

  /// Initial base state and joint positions computed from the config.
  const BaseState& initial_base() const { return base0_; }
  const Eigen::VectorXd& initial_q() const { return q0_; }

 private:
  void compute_initial_state();
  void apply_external_wrenches();

  SimConfig cfg_;
  std::unique_ptr<PhysicsBackend> backend_;
  std::unique_ptr<SimBridgeCore> core_;
  BaseState base0_;
  Eigen::VectorXd q0_;
  int64_t seq_ = 1;
  int64_t utime_ = 0;
  // disturbance
  int dist_body_ = -1;
  Eigen::Vector3d dist_force_ = Eigen::Vector3d::Zero(), dist_torque_ = Eigen::Vector3d::Zero();
  int64_t dist_end_utime_ = 0;
  // fixture
  bool fixture_active_ = false;
  int root_body_ = -1;
  // sensor noise
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  // scratch
  Eigen::VectorXd q_, qd_;
  std::vector<FootReading> feet_;
};

}  // namespace rpc::sim_bridge
