// ScenarioNode: a scripted operator for end-to-end runs (role: scenario in a launch file).
// Follows robot time on GROUND_TRUTH and publishes the script's pushes (DISTURBANCE), operator
// commands (OPERATOR), gain changes (GAINS) and hand targets (TELEOP). Every event names the robot
// time at which it takes effect (effect_utime = its t): it is sent `lead` seconds of robot time
// earlier and the receiving node holds it until that tick, so a push lands on the same tick in
// every run, over LCM or in one process. It watches for a fall (base below a height, or a non-foot
// ground contact) and finishes when the script's duration of robot time has passed:
//   exit 0: finished without a fall;  4: the robot fell (named in the output);
//   5: no robot time advanced within the wall timeout.
//
//   duration: 30                      # [s robot]
//   wall_timeout: 120                 # [s wall] without progress -> exit 5
//   lead: 1.0                         # [s robot] how early events are sent
//   min_base_height: 0.45             # [m]; 0 disables
//   max_other_contacts: 0             # non-foot ground contacts allowed
//   events:
//     - {t: 5.0, push: {body: pelvis, force: [0, 50, 0], torque: [0, 0, 0], duration: 0.2}}
//     - {t: 8.0, operator: sway}                      # values: [..] optional
//     - {t: 12.0, gains: {task: com, field: kp, values: [200, 200, 200], ramp: 0.2}}
//     - {t: 3.0, teleop: {frame: r_hand_contact, reference: torso, pos: [0.3, -0.2, 0.0],
//                         quat: [1, 0, 0, 0], duration: 2.0}}
//   rpc_scenario --script FILE.yaml
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rpc/bus/typed.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/node/node.hpp"
#include "rpc/operator_command_t.hpp"
#include "rpc/task_gains_t.hpp"
#include "rpc/teleop_target_t.hpp"
#include "rpc/wrench_disturbance_t.hpp"

namespace rpc::tools {

class ScenarioNode final : public rpc::node::Node {
 public:
  ScenarioNode(rpc::node::NodeContext& ctx, const std::string& script);
  static std::unique_ptr<rpc::node::Node> make(rpc::node::NodeContext& ctx);

  void start() override;
  void poll(int64_t now_mono_us) override;

  struct Event {
    double t = 0.0;
    std::string kind;  // push | operator | gains | teleop
    rpc::wrench_disturbance_t push{};
    rpc::operator_command_t op{};
    rpc::task_gains_t gains{};
    rpc::teleop_target_t teleop{};
    bool sent = false;
  };
  const std::vector<Event>& events() const { return events_; }

 private:
  void on_truth(const rpc::ground_truth_t& g);

  double duration_ = 0.0, wall_timeout_ = 120.0, lead_ = 1.0, min_height_ = 0.0;
  int max_other_ = 0;
  std::vector<Event> events_;
  int64_t last_utime_ = -1;
  int64_t last_progress_us_ = 0;
  double next_report_ = 0.0;
};

}  // namespace rpc::tools
