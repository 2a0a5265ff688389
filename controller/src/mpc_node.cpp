#include "rpc/controller/mpc_node.hpp"

#include <stdexcept>

#include "rpc/bus/typed.hpp"
#include "rpc/config/config.hpp"
#include "rpc/controller/mpc_messages.hpp"
#include "rpc/controller/mpc_model.hpp"

namespace rpc::controller {

using rpc::config::ConfigError;

MpcNode::MpcNode(rpc::node::NodeContext& ctx, const ControllerConfig& cfg)
    : Node(ctx, "rpc_mpc", 1000),
      cfg_(cfg),
      robot_(make_mpc_robot(cfg)),
      stand_(make_stand_gait(cfg.mpc)),
      gait_(make_mpc_gait(cfg.mpc)),
      in_(static_cast<int>(cfg.mpc.feet.size())),
      requests_(&bus().stats().channel("MPC_REQUEST")),
      nc_(static_cast<int>(cfg.mpc.feet.size())) {
  const MpcModel mm = make_mpc_model(cfg_, cfg_.mpc, *robot_);
  try {
    loco_ = std::make_unique<rpc::mpc::LocomotionMpc>(mm.config, stand_);
    if (cfg_.mpc.predicted_inertia) {
      predictor_ = std::make_unique<rpc::mpc::InertiaPredictor>(robot_->model());
      loco_->use_inertia_predictor(predictor_.get());
      joint_plan_.setZero(predictor_->num_joints(), cfg_.mpc.horizon + 1);
    }
  } catch (const std::invalid_argument& e) {
    throw ConfigError(cfg_.file + ": mpc: " + e.what());
  }
  size_mpc_plan(plan_msg_, cfg_.mpc.horizon, cfg_.mpc.dt, nc_);
  rpc::bus::subscribe<rpc::mpc_request_t>(bus(), "MPC_REQUEST", [this](const rpc::mpc_request_t& m) { on_request(m); },
                                          rpc::bus::kOnePublisher);
}

std::unique_ptr<rpc::node::Node> MpcNode::make(rpc::node::NodeContext& ctx) {
  ControllerConfig cfg = load_controller_config(ctx.args.config);
  if (!cfg.mpc.enabled()) throw ConfigError(cfg.file + ": mpc: missing (rpc_mpc needs the mpc: section)");
  if (ctx.args.has("mpc-inertia")) {  // as the controller's --mpc-inertia
    const std::string i = ctx.args.get("mpc-inertia");
    if (i != "nominal" && i != "predicted") throw std::invalid_argument("--mpc-inertia: expected nominal or predicted");
    cfg.mpc.predicted_inertia = i == "predicted";
  }
  return std::make_unique<MpcNode>(ctx, cfg);
}

void MpcNode::start() {
  status().set_state(rpc::runtime::ProcessState::kRunning);
  log().info("%s: %d feet, N %d, dt %.3f s, gait %s, %s inertia; waiting for MPC_REQUEST", cfg_.robot.c_str(), nc_,
             cfg_.mpc.horizon, cfg_.mpc.dt, cfg_.mpc.gait.c_str(), predictor_ ? "predicted" : "nominal");
}

void MpcNode::on_request(const rpc::mpc_request_t& m) {
  bool has_joints = false;
  const int nj = predictor_ ? predictor_->num_joints() : 0;
  const char* why = request_from_msg(m, nc_, nj, cfg_.mpc.horizon, in_, joint_plan_, &has_joints);
  if (why != nullptr) {
    reject_input(*requests_, why);
    return;
  }
  auto& stats = status().stats();
  stats.tick_begin();
  if (m.gait != gait_in_use_) {
    loco_->set_gait(m.gait == 1 ? gait_ : stand_);
    gait_in_use_ = m.gait;
  }
  if (m.reset) loco_->reset(m.time);
  if (m.num_joints > 0 && !predictor_ && !warned_joints_) {
    warned_joints_ = true;
    log().warn("MPC_REQUEST carries predicted joints but this rpc_mpc uses the nominal inertia (--mpc-inertia "
               "predicted, as the controller's): the joints are ignored");
  }
  in_.joint_plan = has_joints ? &joint_plan_ : nullptr;
  loco_->update(in_);
  fill_mpc_plan(*loco_, Eigen::Vector3d(in_.command.vx, in_.command.vy, in_.command.yaw_rate), plan_msg_);
  stats.tick_end();
  stats.set_robot_tick(m.utime, m.seq);
  plan_msg_.utime = m.utime;
  plan_msg_.seq = m.seq;
  plan_msg_.request_id = m.request_id;
  rpc::bus::publish(bus(), "MPC_PLAN", plan_msg_);
  ++plans_;
}

}  // namespace rpc::controller
