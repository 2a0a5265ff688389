// EstimatorNode: SENSORS -> STATE, one STATE per sample, event-driven (no clock of its own).
//
//   --config config/estimator/<robot>.yaml [--mode kf|simple|cheater] [--state-channel STATE]
// --mode overrides the file's mode; --state-channel lets a second estimator run beside the one
// that drives the controller (tests compare simple and kf in one run).
//
// In cheater mode a tick runs when SENSORS(k) and GROUND_TRUTH(k) are both in, whichever
// arrives second. With contact.source = schedule, LOCOMOTION_PLAN contact phases replace the
// force thresholds while the plan covers the sample's utime (biped: foot 0 left).
// Rejected samples (a message whose joint / foot counts are not the robot's, NaN/Inf, stale
// seq/utime) produce no STATE: in lockstep the controller never answers that tick, the bridge
// times out and applies its safety policy, which the controller sees as bridge_mode in the next
// SENSORS; the rejection is counted (STATE.rejected_inputs, PROCESS_STATUS). An exact repeat of
// the last tick (the lockstep bridge re-sending SENSORS(k) while it waits) re-publishes the STATE
// already computed for k.
// Real-time: the tick (decode into sized buffers, estimate, encode) does not allocate.
#pragma once

#include <memory>
#include <string>

#include "rpc/estimation/contact_schedule.hpp"
#include "rpc/estimation/estimator_config.hpp"
#include "rpc/estimation/state_estimator.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/locomotion_plan_t.hpp"
#include "rpc/node/checkpoint.hpp"
#include "rpc/node/node.hpp"
#include "rpc/planning/locomotion_plan.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/state_t.hpp"

namespace rpc::estimator {

class EstimatorNode final : public rpc::node::Node {
 public:
  EstimatorNode(rpc::node::NodeContext& ctx, const rpc::estimation::EstimatorConfig& cfg,
                std::string state_channel = "STATE");
  /// From the command line (see above). Throws ConfigError naming file and key.
  static std::unique_ptr<rpc::node::Node> make(rpc::node::NodeContext& ctx);

  void start() override;
  void stop() override;

  const rpc::estimation::StateEstimator& estimator() const { return est_; }
  int64_t published() const { return published_; }

 private:
  void on_sensors(const rpc::sensors_t& m);
  void on_truth(const rpc::ground_truth_t& m);
  void on_plan(const rpc::locomotion_plan_t& m);
  void try_cheater_tick();
  void finish_tick(rpc::estimation::UpdateResult r);

  rpc::estimation::StateEstimator est_;
  rpc::estimation::ContactSchedule schedule_;
  std::string channel_;
  rpc::bus::ChannelStats* sensors_ch_;
  rpc::bus::ChannelStats* truth_ch_;
  rpc::interface::SensorData sensors_;
  rpc::interface::GroundTruth truth_;
  rpc::interface::RobotState state_;
  rpc::state_t state_msg_{};
  rpc::planning::LocomotionPlan plan_;
  bool have_sensors_ = false;
  bool have_truth_ = false;
  int64_t published_ = 0;
  int warned_ = 0;
  // What a restarted instance continues from: the base position and velocity of the last
  // published state, in shared memory (own process only; in process there is no restart).
  struct Resume {
    int64_t utime;
    double pos[3];
    double vel[3];
  };
  std::unique_ptr<rpc::node::Checkpoint<Resume>> checkpoint_;
  bool have_previous_ = false;
  Resume previous_{};
};

}  // namespace rpc::estimator
