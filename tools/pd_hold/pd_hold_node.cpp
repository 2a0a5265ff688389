#include "pd_hold_node.hpp"

#include <cstdlib>

#include "rpc/auth/typed.hpp"
#include "rpc/bus/typed.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/state_t.hpp"

namespace rpc::tools {

PdHoldNode::PdHoldNode(rpc::node::NodeContext& ctx)
    : Node(ctx, "pd_hold", 1000),
      kp_(std::atof(ctx.args.get("kp", "300").c_str())),
      kd_(std::atof(ctx.args.get("kd", "5").c_str())),
      exit_after_(std::atoll(ctx.args.get("exit-after-ticks", "0").c_str())) {
  if (ctx.args.has("auth-key")) signer_ = std::make_unique<rpc::auth::Signer>(rpc::auth::load_key(ctx.args.get("auth-key")));
  if (ctx.args.get("input", "SENSORS") == "STATE") {
    rpc::bus::subscribe<rpc::state_t>(bus(), "STATE", [this](const rpc::state_t& m) { on_tick(m); }, rpc::bus::kOnePublisher);
  } else {
    rpc::bus::subscribe<rpc::sensors_t>(bus(), "SENSORS", [this](const rpc::sensors_t& m) { on_tick(m); }, rpc::bus::kOnePublisher);
  }
}

template <class Msg>
void PdHoldNode::on_tick(const Msg& m) {
  if (exit_code()) return;
  auto& stats = status().stats();
  stats.tick_begin();
  const auto n = static_cast<std::size_t>(m.num_joints);
  if (!init_) {
    cmd_.num_joints = m.num_joints;
    cmd_.q_des.assign(m.q.begin(), m.q.begin() + static_cast<std::ptrdiff_t>(n));
    cmd_.qd_des.assign(n, 0.0);
    cmd_.kp.assign(n, kp_);
    cmd_.kd.assign(n, kd_);
    cmd_.tau_ff.assign(n, 0.0);
    cmd_.mode = rpc::joint_command_t::MODE_RUN;
    init_ = true;
  } else if (m.seq > last_seq_ + 1) {
    gaps_ += m.seq - last_seq_ - 1;
  }
  if (m.seq > last_seq_) ++ticks_;
  last_seq_ = std::max<int64_t>(last_seq_, m.seq);
  cmd_.seq = m.seq;
  cmd_.utime = m.utime;
  stats.tick_end();
  rpc::auth::publish(bus(), "JOINT_COMMAND", cmd_, signer_.get());
  stats.set_robot_tick(cmd_.utime, cmd_.seq);
  if (exit_after_ > 0 && ticks_ >= exit_after_) finish(gaps_ == 0 ? 0 : 3);
}

void PdHoldNode::stop() {
  log().info("answered %lld ticks, %lld missing", static_cast<long long>(ticks_), static_cast<long long>(gaps_));
  Node::stop();
}

}  // namespace rpc::tools
