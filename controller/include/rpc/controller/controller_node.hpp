// ControllerNode: STATE -> ControlArchitecture tick -> JOINT_COMMAND, event-driven.
//
//   --config config/controller/<robot>.yaml [--input state|ground_truth] [--wbc ihwbc|wbic]
//   [--mpc-inertia nominal|predicted]   (overrides wbc: and mpc.inertia of the file)
//   [--mpc-process true|false]          (overrides mpc.process.enabled: the MPC in rpc_mpc)
//   [--mpc-plan-timeout S]              (overrides mpc.process.plan_timeout)
//
// Every STATE (or, with --input ground_truth, every SENSORS + GROUND_TRUTH pair of the same seq,
// assembled into a preallocated RobotState) runs one tick and publishes JOINT_COMMAND with the
// tick's seq and utime. CONTROLLER_STATUS every 20 ms of robot time and at once to acknowledge.
// Events: OPERATOR -> InterruptHandler, GAINS -> TaskGainHandler, TELEOP -> hand targets. An
// event with effect_utime = 0 applies at reception; one with effect_utime > 0 is held
// (EventQueue) and applied at the start of the first tick whose utime reaches it, so a script
// lands on the same tick in every run. A late event (its time already passed) applies at the
// next tick and is counted (status last_error).
// Walking: an accepted walk command makes the WalkingCoordinator fill a plan request, published
// as PLAN_REQUEST (t_plan_start = tick time + margin); the LOCOMOTION_PLAN with that request_id
// is delivered to it. Lockstep handshake: the first tick with utime >= t_plan_start is held (no
// JOINT_COMMAND, so the bridge waits) until the plan arrived or walking.plan_timeout of wall time
// passed (then the walk is refused and the tick runs in Balance). Every earlier tick runs
// normally, so a run is reproducible whatever the planner's latency.
// Measured foot contacts (STATE foot_contact[0] = left, [1] = right) feed early-touchdown
// detection; with `mpc:` every foot's contact feeds the MpcCoordinator's touchdown detection,
// and MPC_PLAN (forces, schedule, predicted CoM / rpy, foot targets, build and solve times) is
// published after every MPC update (at the MPC rate, inside the tick). A STATE that is stale, out of order, of the wrong size or not finite is refused and
// counted (no command: in lockstep the bridge times out and applies its policy).
// mpc.process (the MPC in rpc_mpc): an MPC tick publishes MPC_REQUEST (the coordinator's request
// from the previous tick's state, MpcCoordinator::request_due) and is held like the walking
// plan's tick until the MPC_PLAN of that request_id arrives (the held tick then runs at once, in
// the plan's handler) or mpc.process.plan_timeout of wall time passes (then it runs with the
// previous forces: a miss, counted; max_misses in a row: mpc-stop). A plan for another request
// or with counts that are not the config's is refused (counted). The controller publishes no
// MPC_PLAN of its own then.
// Real-time: the tick (decode, pairing, the architecture update, encode, publish) does not
// allocate once warm (tests/controller: the node driven over a MemoryBus under an AllocGuard).
#pragma once

#include <memory>
#include <string>

#include "rpc/auth/auth.hpp"
#include "rpc/controller/control_architecture.hpp"
#include "rpc/controller/interrupt_handler.hpp"
#include "rpc/controller_status_t.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/interface/ground_truth.hpp"
#include "rpc/interface/joint_command.hpp"
#include "rpc/interface/robot_state.hpp"
#include "rpc/interface/sensor_data.hpp"
#include "rpc/joint_command_t.hpp"
#include "rpc/locomotion_plan_t.hpp"
#include "rpc/mpc_plan_t.hpp"
#include "rpc/mpc_request_t.hpp"
#include "rpc/node/event_queue.hpp"
#include "rpc/node/node.hpp"
#include "rpc/operator_command_t.hpp"
#include "rpc/plan_request_t.hpp"
#include "rpc/planning/locomotion_plan.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/state_t.hpp"
#include "rpc/task_gains_t.hpp"
#include "rpc/teleop_target_t.hpp"

namespace rpc::controller {

class ControllerNode final : public rpc::node::Node {
 public:
  enum class Input { kState, kGroundTruth };

  ControllerNode(rpc::node::NodeContext& ctx, const ControllerConfig& cfg, Input input = Input::kState);
  /// From the command line (see above). Throws ConfigError naming file and key.
  static std::unique_ptr<rpc::node::Node> make(rpc::node::NodeContext& ctx);

  void start() override;
  void poll(int64_t now_mono_us) override;
  int64_t wakeup_us() const override;
  void stop() override;

  ControlArchitecture& arch() { return arch_; }
  int64_t ticks() const { return ticks_; }
  bool parked() const { return parked_; }

  /// Robot time between two CONTROLLER_STATUS publications [us].
  static constexpr int64_t kStatusPeriodUs = 20000;

 private:
  void on_state(const rpc::state_t& m);
  void on_sensors(const rpc::sensors_t& m);
  void on_truth(const rpc::ground_truth_t& m);
  void try_ground_truth_tick();
  void tick(const rpc::interface::RobotState& s);
  void apply_due_events(int64_t utime);
  void apply_operator(const rpc::operator_command_t& m);
  void apply_gains(const rpc::task_gains_t& m);
  void apply_teleop(const rpc::teleop_target_t& m);
  /// Applies a TELEOP target; nullptr when taken, else the reason it was refused.
  const char* take_teleop(const rpc::teleop_target_t& m);
  void on_plan(const rpc::locomotion_plan_t& m);
  void on_mpc_plan(const rpc::mpc_plan_t& m);
  void publish_mpc_request(const rpc::interface::RobotState& s);
  void run_parked_tick(int64_t now_mono_us);
  void publish_plan_request();
  void publish_command(const rpc::interface::RobotState& s);
  void publish_controller_status(int64_t utime, int64_t seq);
  void publish_mpc_plan(const rpc::interface::RobotState& s);
  template <class Msg>
  void queue_or_apply(rpc::node::EventQueue<Msg>& q, const Msg& m, void (ControllerNode::*apply)(const Msg&));
  /// With --auth-key: false (counted, named) unless `raw` is authenticated for its channel.
  bool authenticated(rpc::auth::Verifier* v, const rpc::bus::RawMessage& raw);
  void send_command();

  ControlArchitecture arch_;
  InterruptHandler interrupts_;
  Input input_;
  int nj_ = 0;
  double omega_ = 0.0;
  rpc::bus::ChannelStats* state_ch_;
  rpc::bus::ChannelStats* events_ch_;
  // --auth-key: JOINT_COMMAND signed, OPERATOR / GAINS / TELEOP verified (rpc::auth)
  std::unique_ptr<rpc::auth::Signer> signer_;
  std::unique_ptr<rpc::auth::Verifier> operator_auth_, gains_auth_, teleop_auth_;
  // inputs (sized once)
  rpc::interface::RobotState state_, parked_state_;
  rpc::interface::SensorData sensors_;
  rpc::interface::GroundTruth truth_;
  bool have_sensors_ = false, have_truth_ = false;
  Eigen::VectorXd q_, v_;
  // outputs
  rpc::interface::JointCommand cmd_;
  rpc::joint_command_t cmd_msg_{};
  rpc::controller_status_t status_msg_{};
  rpc::plan_request_t request_msg_{};
  rpc::mpc_plan_t mpc_plan_msg_{};  ///< sized once (MPC configs only)
  rpc::mpc_request_t mpc_request_msg_{};  ///< sized once (mpc.process only)
  rpc::planning::PlanRequest request_;
  rpc::planning::LocomotionPlan incoming_;
  // timed events
  rpc::node::EventQueue<rpc::operator_command_t> operators_;
  rpc::node::EventQueue<rpc::task_gains_t> gains_;
  rpc::node::EventQueue<rpc::teleop_target_t> teleops_;
  int64_t late_events_ = 0;
  // bookkeeping
  int64_t last_seq_ = 0;
  int64_t last_utime_ = -1;
  int64_t next_status_utime_ = 0;
  double now_ = 0.0;
  int64_t ticks_ = 0;
  bool parked_ = false;
  bool parked_mpc_ = false;  ///< parked_ for an MPC_PLAN (else for a LOCOMOTION_PLAN)
  int64_t parked_deadline_us_ = 0;
  std::string plan_reason_;
};

}  // namespace rpc::controller
