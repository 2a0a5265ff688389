// rpc_scenario --script FILE.yaml: a scripted operator for end-to-end runs.
// Follows robot time on GROUND_TRUTH (or STATE) and, at the scripted times,
// publishes pushes (DISTURBANCE), operator commands (OPERATOR), gain changes
// (GAINS) and hand targets (TELEOP). It watches for a fall (base below a
// height, or a non-foot ground contact) and exits when the script's duration
// of robot time has passed:
//   exit 0: finished without a fall;  4: the robot fell (named in the output);
//   5: no robot time advanced within the wall timeout.
//
//   duration: 30                      # [s robot]
//   wall_timeout: 120                 # [s wall] without progress -> exit 5
//   min_base_height: 0.45             # [m]; 0 disables
//   max_other_contacts: 0             # non-foot ground contacts allowed
//   events:
//     - {t: 5.0, push: {body: pelvis, force: [0, 50, 0], torque: [0, 0, 0], duration: 0.2}}
//     - {t: 8.0, operator: sway}
//     - {t: 12.0, gains: {task: com, field: kp, values: [200, 200, 200], ramp: 0.2}}
//     - {t: 3.0, teleop: {frame: r_hand_contact, reference: torso, pos: [0.3, -0.2, 0.0],
//                         quat: [1, 0, 0, 0], duration: 2.0}}
#include <cstdio>
#include <string>
#include <vector>

#include "rpc/ground_truth_t.hpp"
#include "rpc/operator_command_t.hpp"
#include "rpc/config/config.hpp"
#include "rpc/runtime/lcm_node.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/loop_stats.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/runtime/shutdown.hpp"
#include "rpc/runtime/status_publisher.hpp"
#include "rpc/task_gains_t.hpp"
#include "rpc/teleop_target_t.hpp"
#include "rpc/wrench_disturbance_t.hpp"

namespace {
using namespace rpc::runtime;
using rpc::config::Config;
using rpc::config::ConfigError;

struct Event {
  double t = 0.0;
  std::string kind;  // push | operator | gains | teleop
  rpc::wrench_disturbance_t push;
  rpc::operator_command_t op;
  rpc::task_gains_t gains;
  rpc::teleop_target_t teleop;
  bool done = false;
};

void fill3(const Config& c, const char* key, double* out) {
  const auto v = c.get_eigen(key, 3);
  for (int k = 0; k < 3; ++k) out[k] = v[k];
}

Event load_event(const Config& e, int index) {
  Event ev;
  ev.t = e.get<double>("t");
  if (e.has("push")) {
    const Config p = e.child("push");
    ev.kind = "push";
    ev.push.body = p.get<std::string>("body");
    fill3(p, "force", ev.push.force);
    if (p.has("torque")) fill3(p, "torque", ev.push.torque);
    ev.push.duration = p.get<double>("duration");
  } else if (e.has("operator")) {
    ev.kind = "operator";
    ev.op.command = e.get<std::string>("operator");
    ev.op.command_id = 1000 + index;
    ev.op.source = "scenario";
    ev.op.num_values = 0;
  } else if (e.has("gains")) {
    const Config g = e.child("gains");
    ev.kind = "gains";
    ev.gains.request_id = 1000 + index;
    ev.gains.task = g.get<std::string>("task");
    ev.gains.field = g.get<std::string>("field");
    ev.gains.values = g.get_vector<double>("values");
    ev.gains.num_values = static_cast<int16_t>(ev.gains.values.size());
    ev.gains.ramp_time = g.get_or<double>("ramp", 0.0);
  } else if (e.has("teleop")) {
    const Config t = e.child("teleop");
    ev.kind = "teleop";
    ev.teleop.frame = t.get<std::string>("frame");
    ev.teleop.reference = t.get_or<std::string>("reference", "torso");
    fill3(t, "pos", ev.teleop.target.pos);
    const auto q = t.get_eigen("quat", 4);
    for (int k = 0; k < 4; ++k) ev.teleop.target.quat[k] = q[k];
    ev.teleop.duration = t.get_or<double>("duration", 2.0);
    ev.teleop.gripper = t.get_or<double>("gripper", -1.0);
  } else {
    throw ConfigError(e.where("", "event needs one of push, operator, gains, teleop"));
  }
  return ev;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const ProcessArgs args = parse_process_args(argc, argv, "scenario");
    set_log_name(args.name.c_str());
    install_shutdown_handlers();
    const Config script = Config::load(args.get("script"));
    script.check_keys({"duration", "wall_timeout", "min_base_height", "max_other_contacts", "events"});
    const double duration = script.get<double>("duration");
    const double wall_timeout = script.get_or<double>("wall_timeout", 120.0);
    const double min_height = script.get_or<double>("min_base_height", 0.0);
    const int max_other = script.get_or<int>("max_other_contacts", 0);
    std::vector<Event> events;
    if (script.has("events")) {
      int i = 0;
      for (const Config& e : script.list("events")) events.push_back(load_event(e, i++));
    }
    LcmNode node(args.lcm_url);
    LoopStats stats(100);
    StatusPublisher status(node, stats, args.name);
    auto& gt = node.subscribe_latest<rpc::ground_truth_t>("GROUND_TRUTH");
    stats.set_state(rpc::process_status_t::STATE_RUNNING);
    int64_t last_progress = mono_us();
    int64_t last_utime = -1;
    double next_report = 0.0;
    while (!shutdown_requested()) {
      node.handle_timeout(20);
      status.maybe_publish();
      if (!gt.has()) continue;
      const auto& g = gt.get();
      if (g.utime != last_utime) {
        last_utime = g.utime;
        last_progress = mono_us();
      } else if (mono_us() - last_progress > static_cast<int64_t>(wall_timeout * 1e6)) {
        log_error("no robot time progress for %.0f s (t = %.3f)", wall_timeout, g.utime * 1e-6);
        return 5;
      }
      const double t = static_cast<double>(g.utime) * 1e-6;
      stats.set_robot_tick(g.utime, g.seq);
      for (auto& ev : events) {
        if (ev.done || t < ev.t) continue;
        ev.done = true;
        if (ev.kind == "push") node.publish("DISTURBANCE", ev.push);
        if (ev.kind == "operator") node.publish("OPERATOR", ev.op);
        if (ev.kind == "gains") node.publish("GAINS", ev.gains);
        if (ev.kind == "teleop") node.publish("TELEOP", ev.teleop);
        log_info("t = %.3f: %s", t, ev.kind.c_str());
      }
      if (t >= next_report) {
        log_info("t = %6.2f base z %.3f com (%.3f %.3f %.3f) other contacts %d", t, g.base_pos[2], g.com_pos[0],
                 g.com_pos[1], g.com_pos[2], g.num_other_contacts);
        next_report = t + 5.0;
      }
      if ((min_height > 0.0 && g.base_pos[2] < min_height) || g.num_other_contacts > max_other) {
        log_error("FELL at t = %.3f: base z %.3f, %d non-foot contacts", t, g.base_pos[2], g.num_other_contacts);
        return 4;
      }
      if (t >= duration) {
        log_info("finished %.1f s without a fall", duration);
        return 0;
      }
    }
    return 0;
  } catch (const std::exception& e) {
    log_error("%s", e.what());
    return 1;
  }
}
