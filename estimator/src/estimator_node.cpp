#include "rpc/estimator/estimator_node.hpp"

#include "rpc/bus/typed.hpp"
#include "rpc/codec/codec.hpp"
#include "rpc/runtime/clock.hpp"

namespace rpc::estimator {

using rpc::estimation::ContactSource;
using rpc::estimation::EstimatorConfig;
using rpc::estimation::EstimatorMode;
using rpc::estimation::UpdateResult;
using rpc::runtime::ProcessState;

EstimatorNode::EstimatorNode(rpc::node::NodeContext& ctx, const EstimatorConfig& cfg, std::string state_channel)
    : Node(ctx, "estimator"),
      est_(cfg),
      schedule_(est_.num_feet()),
      channel_(std::move(state_channel)),
      sensors_ch_(&bus().stats().channel("SENSORS")),
      truth_ch_(&bus().stats().channel("GROUND_TRUTH")) {
  est_.init_sensors(sensors_);
  est_.init_ground_truth(truth_);
  est_.init_state(state_);
  rpc::codec::to_msg(state_, state_msg_);  // sizes the message once
  plan_.reserve(64, 256);
  rpc::bus::subscribe<rpc::sensors_t>(bus(), "SENSORS", [this](const rpc::sensors_t& m) { on_sensors(m); },
                                      rpc::bus::kOnePublisher);
  if (cfg.mode == EstimatorMode::kCheater) {
    rpc::bus::subscribe<rpc::ground_truth_t>(bus(), "GROUND_TRUTH", [this](const rpc::ground_truth_t& m) { on_truth(m); },
                                           rpc::bus::kOnePublisher);
  }
  if (!ctx.in_process) {
    // The instance we replace (a supervisor restart) left its last state here, written less
    // than 2 s ago; the first update continues from it (StateEstimator::resume_at).
    checkpoint_ = std::make_unique<rpc::node::Checkpoint<Resume>>(rpc::node::checkpoint_name(name(), bus().url()));
    int64_t written = 0;
    have_previous_ = checkpoint_->read(previous_, &written) && rpc::runtime::wall_us() - written < 2000000;
  }
  if (cfg.contact.source == ContactSource::kSchedule) {
    rpc::bus::subscribe<rpc::locomotion_plan_t>(bus(), "LOCOMOTION_PLAN",
                                                [this](const rpc::locomotion_plan_t& m) { on_plan(m); });
  }
}

std::unique_ptr<rpc::node::Node> EstimatorNode::make(rpc::node::NodeContext& ctx) {
  EstimatorConfig cfg = rpc::estimation::load_estimator_config(ctx.args.config);
  if (ctx.args.has("mode")) {
    const std::string m = ctx.args.get("mode");
    if (m == "kf") {
      cfg.mode = EstimatorMode::kKf;
    } else if (m == "simple") {
      cfg.mode = EstimatorMode::kSimple;
    } else if (m == "cheater") {
      cfg.mode = EstimatorMode::kCheater;
    } else {
      throw std::invalid_argument("--mode: expected kf, simple or cheater, got '" + m + "'");
    }
  }
  return std::make_unique<EstimatorNode>(ctx, cfg, ctx.args.get("state-channel", "STATE"));
}

void EstimatorNode::start() {
  const auto& cfg = est_.config();
  log().info("%s estimator -> %s, %d joints, %d %s feet, contact on/off %.0f/%.0f N (%s)", to_string(cfg.mode),
             channel_.c_str(), est_.num_joints(), est_.num_feet(),
             cfg.foot_type == rpc::estimation::FootType::kPoint ? "point" : "surface", cfg.contact.force_on,
             cfg.contact.force_off, cfg.contact.source == ContactSource::kForce ? "force" : "schedule");
  status().set_state(ProcessState::kRunning);
}

void EstimatorNode::stop() {
  log().info("stopped: %lld STATE published, %lld samples rejected", static_cast<long long>(published_),
             static_cast<long long>(est_.rejected()));
  Node::stop();
}

void EstimatorNode::on_sensors(const rpc::sensors_t& m) {
  if (!rpc::codec::from_msg(m, sensors_)) {
    est_.count_rejected("SENSORS rejected: joint/foot count or array size mismatch");
    finish_tick(UpdateResult::kRejected);
    return;
  }
  have_sensors_ = true;
  if (est_.config().mode == EstimatorMode::kCheater) {
    try_cheater_tick();
    return;
  }
  // A previous instance's state at most 0.5 s of robot time before this sample.
  if (published_ == 0 && have_previous_ && sensors_.utime >= previous_.utime &&
      sensors_.utime - previous_.utime < 500000) {
    const Eigen::Vector3d p(previous_.pos[0], previous_.pos[1], previous_.pos[2]);
    const Eigen::Vector3d v(previous_.vel[0], previous_.vel[1], previous_.vel[2]);
    if (p.allFinite() && v.allFinite() && est_.resume_at(p, v)) {
      log().info("resuming from the previous instance's last state (t = %.3f s): base (%.3f %.3f) m, velocity (%.3f %.3f) m/s",
                 static_cast<double>(previous_.utime) * 1e-6, p.x(), p.y(), v.x(), v.y());
    }
  }
  status().stats().tick_begin();
  if (est_.config().contact.source == ContactSource::kSchedule) schedule_.apply(sensors_.utime, est_.contacts());
  const UpdateResult r = est_.update(sensors_, state_);
  status().stats().tick_end();
  finish_tick(r);
}

void EstimatorNode::on_truth(const rpc::ground_truth_t& m) {
  if (!rpc::codec::from_msg(m, truth_)) {
    reject_input(*truth_ch_, "GROUND_TRUTH rejected: foot count mismatch");
    return;
  }
  have_truth_ = true;
  try_cheater_tick();
}

// Runs when the second message of the pair SENSORS(k)/GROUND_TRUTH(k) arrives. A lockstep
// re-send of the pair gives kRepeat and re-publishes STATE(k).
void EstimatorNode::try_cheater_tick() {
  if (!have_sensors_ || !have_truth_ || sensors_.seq != truth_.seq) return;
  status().stats().tick_begin();
  const UpdateResult r = est_.update_cheater(sensors_, truth_, state_);
  status().stats().tick_end();
  finish_tick(r);
}

void EstimatorNode::on_plan(const rpc::locomotion_plan_t& m) {
  if (!rpc::codec::from_msg(m, plan_)) {
    reject_input(bus().stats().channel("LOCOMOTION_PLAN"), "LOCOMOTION_PLAN rejected: inconsistent counts");
    return;
  }
  if (plan_.accepted) schedule_.set_plan(plan_);
}

void EstimatorNode::finish_tick(UpdateResult r) {
  auto& stats = status().stats();
  if (r == UpdateResult::kRejected) {
    reject_input(*sensors_ch_, est_.last_error());
    status().set_state(ProcessState::kDegraded);
    if (warned_ < 10) {
      log().warn("seq %lld: %s (no STATE published)", static_cast<long long>(sensors_.seq), est_.last_error());
      ++warned_;
    }
    return;
  }
  if (r == UpdateResult::kRepeat && published_ == 0) return;
  if (r == UpdateResult::kPublished && est_.last_verdict() == rpc::estimation::InputVerdict::kOk &&
      stats.state() == ProcessState::kDegraded) {
    status().set_state(ProcessState::kRunning);  // degraded only while samples are bad
  }
  if (r == UpdateResult::kPublished) rpc::codec::to_msg(state_, state_msg_);
  rpc::bus::publish(bus(), channel_, state_msg_);
  stats.set_robot_tick(state_.utime, state_.seq);
  if (r == UpdateResult::kPublished) {
    ++published_;
    if (checkpoint_) {
      Resume c{state_.utime, {}, {}};
      for (int i = 0; i < 3; ++i) {
        c.pos[i] = state_.base_pos_W[i];
        c.vel[i] = state_.base_lin_vel_W[i];
      }
      checkpoint_->write(c);
    }
  }
}

}  // namespace rpc::estimator
