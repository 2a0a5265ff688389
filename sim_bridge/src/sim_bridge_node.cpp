#include "rpc/sim_bridge/sim_bridge_node.hpp"

#include "rpc/bridge/bridge_settings.hpp"
#include "rpc/bus/typed.hpp"
#include "rpc/codec/codec.hpp"

namespace rpc::sim_bridge {

SimBridgeNode::SimBridgeNode(rpc::node::NodeContext& ctx, const rpc::robot::RobotDescription& robot,
                             const rpc::bridge::BridgeSettings& settings, const rpc::sim::SimConfig& sim)
    : BridgeNode(ctx, "sim_bridge", robot, settings, std::make_unique<SimDevice>(sim)),
      disturbance_ch_(&bus().stats().channel("DISTURBANCE")) {
  truth_.resize(robot.num_feet());
  rpc::bus::subscribe<rpc::wrench_disturbance_t>(bus(), "DISTURBANCE",
                                                 [this](const rpc::wrench_disturbance_t& m) { on_disturbance(m); });
  rpc::bus::subscribe<rpc::operator_command_t>(bus(), "OPERATOR", [this](const rpc::operator_command_t& m) {
    if (m.command != "release-fixture") return;
    if (m.effect_utime <= 0) {
      on_operator(m);
    } else if (!operators_.push(m.effect_utime, m)) {
      reject_input(bus().stats().channel("OPERATOR"), "release-fixture refused: too many pending");
    }
  });
}

std::unique_ptr<rpc::node::Node> SimBridgeNode::make(rpc::node::NodeContext& ctx) {
  const rpc::config::Config c = rpc::config::Config::load(ctx.args.config);
  const rpc::robot::RobotDescription robot = rpc::robot::load_robot_of(c);
  rpc::bridge::BridgeSettings settings = rpc::bridge::load_bridge_settings(c, robot);
  if (ctx.args.has("mode")) {  // --mode lockstep|realtime overrides the file (demos run in real time)
    const std::string mode = ctx.args.get("mode");
    if (mode != "lockstep" && mode != "realtime") throw std::invalid_argument("--mode: expected lockstep or realtime");
    settings.lockstep = mode == "lockstep";
  }
  if (ctx.args.has("max-rtf")) {  // --max-rtf R: lockstep, paced at R x real time at most
    settings.max_rtf = std::stod(ctx.args.get("max-rtf"));
    if (!(settings.max_rtf >= 0.0)) throw std::invalid_argument("--max-rtf: expected >= 0");
  }
  return std::make_unique<SimBridgeNode>(ctx, robot, settings, rpc::sim::load_sim_config(c, robot));
}

void SimBridgeNode::after_publish(bool repeat) {
  if (!repeat) {
    sim().read_truth(truth_);
    truth_.utime = utime();
    truth_.seq = seq();
    rpc::codec::to_msg(truth_, truth_msg_);
  }
  rpc::bus::publish(bus(), "GROUND_TRUTH", truth_msg_);
}

void SimBridgeNode::before_step(int64_t utime) {
  operators_.pop_due(utime, [this](const rpc::operator_command_t& m) { on_operator(m); });
}

void SimBridgeNode::on_operator(const rpc::operator_command_t&) {
  if (!sim().fixture_active()) return;
  sim().release_fixture();
  log().info("virtual fixture released by the operator (t = %.3f s)", static_cast<double>(utime()) * 1e-6);
}

void SimBridgeNode::on_disturbance(const rpc::wrench_disturbance_t& m) {
  rpc::sim::Push p;
  p.body = m.body;
  p.force_W = Eigen::Vector3d(m.force[0], m.force[1], m.force[2]);
  p.torque_W = Eigen::Vector3d(m.torque[0], m.torque[1], m.torque[2]);
  p.duration = m.duration;
  // Effect time: the scripted robot time, or the next tick (the state being stepped from now).
  p.start_utime = m.effect_utime > 0 ? m.effect_utime : utime();
  std::string err;
  if (!sim().push(p, &err)) {
    reject_input(*disturbance_ch_, err.c_str());
    log().warn("DISTURBANCE refused: %s", err.c_str());
  }
}

}  // namespace rpc::sim_bridge
