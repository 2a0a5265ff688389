#include "scenario_node.hpp"

#include <cmath>

#include "rpc/config/config.hpp"
#include "rpc/runtime/clock.hpp"

namespace rpc::tools {

using rpc::config::Config;

namespace {

void fill3(const Config& c, const char* key, double* out) {
  const auto v = c.get_eigen(key, 3);
  for (int k = 0; k < 3; ++k) out[k] = v[k];
}

ScenarioNode::Event load_event(const Config& e, int index) {
  e.check_keys({"t", "push", "operator", "values", "gains", "teleop"});
  ScenarioNode::Event ev;
  ev.t = e.get<double>("t");
  if (!(ev.t >= 0.0)) e.fail("t", "must be >= 0");
  const int64_t effect = static_cast<int64_t>(std::llround(ev.t * 1e6));
  if (e.has("push")) {
    const Config p = e.child("push");
    p.check_keys({"body", "force", "torque", "duration"});
    ev.kind = "push";
    ev.push.body = p.get<std::string>("body");
    fill3(p, "force", ev.push.force);
    if (p.has("torque")) fill3(p, "torque", ev.push.torque);
    ev.push.duration = p.get<double>("duration");
    ev.push.effect_utime = effect;
  } else if (e.has("operator")) {
    ev.kind = "operator";
    ev.op.command = e.get<std::string>("operator");
    ev.op.command_id = 1000 + index;
    ev.op.source = "scenario";
    if (e.has("values")) ev.op.values = e.get_vector<double>("values");
    ev.op.num_values = static_cast<int16_t>(ev.op.values.size());
    ev.op.effect_utime = effect;
  } else if (e.has("gains")) {
    const Config g = e.child("gains");
    g.check_keys({"task", "field", "values", "ramp"});
    ev.kind = "gains";
    ev.gains.request_id = 1000 + index;
    ev.gains.task = g.get<std::string>("task");
    ev.gains.field = g.get<std::string>("field");
    ev.gains.values = g.get_vector<double>("values");
    ev.gains.num_values = static_cast<int16_t>(ev.gains.values.size());
    ev.gains.ramp_time = g.get_or<double>("ramp", 0.0);
    ev.gains.effect_utime = effect;
  } else if (e.has("teleop")) {
    const Config t = e.child("teleop");
    t.check_keys({"frame", "reference", "pos", "quat", "duration", "gripper"});
    ev.kind = "teleop";
    ev.teleop.frame = t.get<std::string>("frame");
    ev.teleop.reference = t.get_or<std::string>("reference", "torso");
    fill3(t, "pos", ev.teleop.target.pos);
    const auto q = t.get_eigen("quat", 4);
    for (int k = 0; k < 4; ++k) ev.teleop.target.quat[k] = q[k];
    ev.teleop.duration = t.get_or<double>("duration", 2.0);
    ev.teleop.gripper = t.get_or<double>("gripper", -1.0);
    ev.teleop.effect_utime = effect;
  } else {
    e.fail("", "event needs one of push, operator, gains, teleop");
  }
  return ev;
}

}  // namespace

ScenarioNode::ScenarioNode(rpc::node::NodeContext& ctx, const std::string& script) : Node(ctx, "scenario", 100) {
  const Config c = Config::load(script);
  c.check_keys({"duration", "wall_timeout", "lead", "min_base_height", "max_other_contacts", "events"});
  duration_ = c.get<double>("duration");
  wall_timeout_ = c.get_or<double>("wall_timeout", wall_timeout_);
  lead_ = c.get_or<double>("lead", lead_);
  min_height_ = c.get_or<double>("min_base_height", 0.0);
  max_other_ = c.get_or<int>("max_other_contacts", 0);
  if (c.has("events")) {
    int i = 0;
    for (const Config& e : c.list("events")) events_.push_back(load_event(e, i++));
  }
  rpc::bus::subscribe<rpc::ground_truth_t>(bus(), "GROUND_TRUTH", [this](const rpc::ground_truth_t& g) { on_truth(g); });
}

std::unique_ptr<rpc::node::Node> ScenarioNode::make(rpc::node::NodeContext& ctx) {
  if (!ctx.args.has("script")) throw std::invalid_argument("rpc_scenario: --script FILE.yaml is required");
  return std::make_unique<ScenarioNode>(ctx, ctx.args.get("script"));
}

void ScenarioNode::start() {
  status().set_state(rpc::runtime::ProcessState::kRunning);
  last_progress_us_ = rpc::runtime::mono_us();
}

void ScenarioNode::poll(int64_t now) {
  if (!exit_code() && now - last_progress_us_ > static_cast<int64_t>(wall_timeout_ * 1e6)) {
    log().error("no robot time progress for %.0f s (t = %.3f)", wall_timeout_, static_cast<double>(last_utime_) * 1e-6);
    finish(5);
  }
  Node::poll(now);
}

void ScenarioNode::on_truth(const rpc::ground_truth_t& g) {
  if (exit_code()) return;
  if (g.utime != last_utime_) {
    last_utime_ = g.utime;
    last_progress_us_ = rpc::runtime::mono_us();
  }
  const double t = static_cast<double>(g.utime) * 1e-6;
  status().stats().set_robot_tick(g.utime, g.seq);
  for (auto& ev : events_) {
    if (ev.sent || t < ev.t - lead_) continue;
    ev.sent = true;
    if (ev.kind == "push") rpc::bus::publish(bus(), "DISTURBANCE", ev.push);
    if (ev.kind == "operator") rpc::bus::publish(bus(), "OPERATOR", ev.op);
    if (ev.kind == "gains") rpc::bus::publish(bus(), "GAINS", ev.gains);
    if (ev.kind == "teleop") rpc::bus::publish(bus(), "TELEOP", ev.teleop);
    log().info("t = %.3f: %s for t = %.3f", t, ev.kind.c_str(), ev.t);
  }
  if (t >= next_report_) {
    log().info("t = %6.2f base z %.3f com (%.3f %.3f %.3f) other contacts %d", t, g.base_pos[2], g.com_pos[0],
               g.com_pos[1], g.com_pos[2], g.num_other_contacts);
    next_report_ = t + 5.0;
  }
  if ((min_height_ > 0.0 && g.base_pos[2] < min_height_) || g.num_other_contacts > max_other_) {
    log().error("FELL at t = %.3f: base z %.3f, %d non-foot contacts", t, g.base_pos[2], g.num_other_contacts);
    finish(4);
    return;
  }
  if (t >= duration_) {
    log().info("finished %.1f s without a fall", duration_);
    finish(0);
  }
}

}  // namespace rpc::tools
