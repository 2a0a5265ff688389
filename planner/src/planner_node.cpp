#include "rpc/planner/planner_node.hpp"

#include "rpc/bus/typed.hpp"
#include "rpc/codec/codec.hpp"

namespace rpc::planner {

PlannerNode::PlannerNode(rpc::node::NodeContext& ctx, const PlannerConfig& cfg)
    : Node(ctx, "planner", 1000), builder_(cfg), requests_(&bus().stats().channel("PLAN_REQUEST")) {
  rpc::bus::subscribe<rpc::plan_request_t>(bus(), "PLAN_REQUEST", [this](const rpc::plan_request_t& m) { on_request(m); },
                                          rpc::bus::kOnePublisher);
}

std::unique_ptr<rpc::node::Node> PlannerNode::make(rpc::node::NodeContext& ctx) {
  return std::make_unique<PlannerNode>(ctx, load_planner_config(ctx.args.config));
}

void PlannerNode::start() {
  status().set_state(rpc::runtime::ProcessState::kRunning);
  log().info("waiting for PLAN_REQUEST");
}

void PlannerNode::on_request(const rpc::plan_request_t& m) {
  auto& stats = status().stats();
  stats.tick_begin();
  bool ok = false;
  if (!rpc::codec::from_msg(m, request_)) {
    plan_ = rpc::planning::LocomotionPlan();
    plan_.request_id = m.request_id;
    plan_.seq = m.seq;
    plan_.t_start = rpc::codec::seconds(m.t_plan_start_utime);
    plan_.accepted = false;
    plan_.reason = "unknown command '" + m.command + "'";
  } else {
    ok = builder_.build(request_, plan_);
  }
  stats.tick_end();
  stats.set_robot_tick(m.utime, m.seq);
  rpc::codec::to_msg(plan_, plan_msg_);
  plan_msg_.utime = m.utime;
  rpc::bus::publish(bus(), "LOCOMOTION_PLAN", plan_msg_);
  ++plans_;
  if (ok) {
    log().info("request %d '%s': %d footsteps, %.2f s, %d+%d segments", m.request_id, m.command.c_str(),
               static_cast<int>(plan_.footsteps.size()), plan_.duration, static_cast<int>(plan_.dcm.size()),
               static_cast<int>(plan_.com.size()));
  } else {
    const std::string e = "request " + std::to_string(m.request_id) + " rejected: " + plan_.reason;
    reject_input(*requests_, e.c_str());
    log().warn("%s", e.c_str());
  }
  status().urgent();
}

}  // namespace rpc::planner
