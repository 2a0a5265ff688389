#include "rpc/bridge/bridge_node.hpp"

#include <cmath>
#include <ctime>

#include "rpc/bus/typed.hpp"
#include "rpc/codec/codec.hpp"
#include "rpc/runtime/clock.hpp"

namespace rpc::bridge {

using rpc::runtime::ProcessState;

namespace {
constexpr int64_t kDescriptionPeriodUs = 1000000;  // ROBOT_DESCRIPTION, wall time
constexpr int kMaxLateTicksPerPoll = 5;            // real time: re-anchor after this much lag
constexpr std::size_t kDigestTicks = 200000;       // per-tick hashes kept for --digest

uint64_t fnv1a(uint64_t h, const uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}
}  // namespace

BridgeNode::BridgeNode(rpc::node::NodeContext& ctx, const char* kind, const rpc::robot::RobotDescription& robot,
                       const BridgeSettings& settings, std::unique_ptr<BridgeDevice> device, bool wall_clock_time)
    : Node(ctx, kind),
      robot_(robot),
      settings_(settings),
      device_(std::move(device)),
      policy_(settings, limits_of(robot)),
      wall_clock_(wall_clock_time),
      command_ch_(&bus().stats().channel("JOINT_COMMAND")),
      period_us_(static_cast<int64_t>(std::llround(robot.servo_dt * 1e6))),
      digest_path_(ctx.args.get("digest")) {
  if (!digest_path_.empty()) tick_digests_.reserve(kDigestTicks);
  const int n = robot.num_joints();
  cmd_.resize(n);
  sensors_.resize(n, robot.num_feet());
  description_.robot = robot.name;
  description_.floating_base = robot.floating_base;
  description_.servo_dt = robot.servo_dt;
  description_.num_joints = static_cast<int16_t>(n);
  description_.joint_names = robot.joint_names;
  description_.num_feet = static_cast<int8_t>(robot.num_feet());
  description_.foot_frames = robot.foot_frames();
  if (ctx.args.has("auth-key")) {
    const rpc::auth::Key key = rpc::auth::load_key(ctx.args.get("auth-key"));
    command_auth_ = std::make_unique<rpc::auth::Verifier>(key);
    estop_auth_ = std::make_unique<rpc::auth::Verifier>(key);
  }
  rpc::bus::subscribe<rpc::joint_command_t>(bus(), "JOINT_COMMAND", [this](const rpc::joint_command_t& m,
                                                                            const rpc::bus::RawMessage& raw) {
    if (command_auth_) {
      const rpc::auth::Verdict v = command_auth_->verify(raw.channel, raw.data, raw.size);
      if (v != rpc::auth::Verdict::kOk) {
        char why[128];
        std::snprintf(why, sizeof(why), "JOINT_COMMAND seq %lld rejected (%s)", static_cast<long long>(m.seq),
                      rpc::auth::to_string(v));
        reject_input(*command_ch_, why);
        if (++unauthenticated_ <= 10) log().warn("%s", why);
        return;
      }
    }
    on_command(m);
    if (policy_.accepted() != accepted_seen_) {
      accepted_seen_ = policy_.accepted();
      commands_digest_ = fnv1a(commands_digest_, raw.data, static_cast<std::size_t>(raw.size));
    }
  }, rpc::bus::kOnePublisher);
  rpc::bus::subscribe<rpc::estop_t>(bus(), "ESTOP", [this](const rpc::estop_t& m, const rpc::bus::RawMessage& raw) {
    if (estop_auth_) {
      const rpc::auth::Verdict v = estop_auth_->verify(raw.channel, raw.data, raw.size);
      if (v != rpc::auth::Verdict::kOk && !m.engaged) {
        reject_input(bus().stats().channel("ESTOP"), "ESTOP release refused: not authenticated");
        log().warn("ESTOP release by '%s' refused (%s)", m.source.c_str(), rpc::auth::to_string(v));
        return;
      }
      if (v != rpc::auth::Verdict::kOk) log().warn("unauthenticated ESTOP from '%s' obeyed (anyone may stop)", m.source.c_str());
    }
    on_estop(m);
  });
}

BridgeNode::~BridgeNode() { device_->stop(); }

int64_t BridgeNode::robot_now_us() const {
  return wall_clock_ && started_ ? rpc::runtime::mono_us() - t0_mono_us_ : utime_;
}

void BridgeNode::start() {
  std::string error;
  if (!device_->start(&error)) {
    log().error("%s", error.c_str());
    status().set_state(ProcessState::kFault);
    status().stats().set_error(error.c_str());
    finish(1);
    return;
  }
  log().info("%s %s, %d joints, %s at %.0f Hz", robot_.name.c_str(), device_->kind(), robot_.num_joints(),
             settings_.lockstep ? "lockstep" : "real time", 1.0 / robot_.servo_dt);
  started_ = true;
  status().set_state(ProcessState::kRunning);
  t0_mono_us_ = rpc::runtime::mono_us();
  next_deadline_us_ = t0_mono_us_ + period_us_;
  waiting_since_us_ = t0_mono_us_;
  next_republish_us_ = t0_mono_us_ + static_cast<int64_t>(settings_.republish_period_s * 1e6);
  read_and_publish(false);
}

void BridgeNode::stop() {
  if (started_ && device_->actuators_outlive_process() && settings_.shutdown_damping_s > 0.0) shutdown_damping();
  device_->stop();
  log().info("stopped at seq %lld (t = %.3f s): %lld commands accepted, %lld rejected, %lld lockstep timeouts",
             static_cast<long long>(seq_), static_cast<double>(utime_) * 1e-6,
             static_cast<long long>(policy_.accepted()), static_cast<long long>(policy_.rejected_total()),
             static_cast<long long>(lockstep_timeouts_));
  if (!digest_path_.empty()) write_digest();
  Node::stop();
}

// Damping ticks paced by the wall clock (real time and lockstep alike: the motors are real),
// SENSORS still published so an observer sees the bridge go safe; then the caller stops the device.
void BridgeNode::shutdown_damping() {
  policy_.begin_shutdown();
  if (device_->fault()) {  // a faulted device already damps on its own (and may not answer)
    log().info("stopping: the device is faulted (%s); no damping phase", device_->describe_fault().c_str());
    return;
  }
  const auto n = static_cast<int64_t>(std::ceil(settings_.shutdown_damping_s / robot_.servo_dt));
  log().info("stopping: damping for %.2f s (%lld ticks), then the device stops", settings_.shutdown_damping_s,
             static_cast<long long>(n));
  int64_t deadline = rpc::runtime::mono_us();
  for (int64_t k = 0; k < n; ++k) {
    deadline += period_us_;
    const timespec ts{static_cast<time_t>(deadline / 1000000), static_cast<long>((deadline % 1000000) * 1000)};
    ::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    bus().handle(0);  // the device's inputs (IMU, foot force) keep coming; commands change nothing now
    tick();
    if (device_->fault()) break;  // (it went silent meanwhile: it damps on its own)
  }
  report_mode();
}

void BridgeNode::write_digest() const {
  FILE* f = std::fopen(digest_path_.c_str(), "w");
  if (f == nullptr) {
    log().error("cannot write %s", digest_path_.c_str());
    return;
  }
  std::fprintf(f, "ticks: %lld\nsensors: %016llx\ncommands: %016llx\naccepted: %lld\nlockstep_timeouts: %lld\n",
               static_cast<long long>(seq_), static_cast<unsigned long long>(sensors_digest_),
               static_cast<unsigned long long>(commands_digest_), static_cast<long long>(policy_.accepted()),
               static_cast<long long>(lockstep_timeouts_));
  for (std::size_t k = 0; k < tick_digests_.size(); ++k) {
    std::fprintf(f, "tick %zu: %016llx %016llx\n", k + 1, static_cast<unsigned long long>(tick_digests_[k].first),
                 static_cast<unsigned long long>(tick_digests_[k].second));
  }
  std::fclose(f);
}

void BridgeNode::on_command(const rpc::joint_command_t& m) {
  command_seq_ = std::max<int64_t>(command_seq_, m.seq);
  CommandVerdict v = CommandVerdict::kWrongSize;
  if (rpc::codec::from_msg(m, cmd_)) v = policy_.accept(cmd_);
  if (v == CommandVerdict::kAccepted) return;
  if (v == CommandVerdict::kWrongSize && m.num_joints == robot_.num_joints()) v = CommandVerdict::kNonFinite;
  char why[160];
  std::snprintf(why, sizeof(why), "JOINT_COMMAND seq %lld rejected (%s); the previous command stays",
                static_cast<long long>(m.seq), to_string(v));
  reject_input(*command_ch_, why);
  if (policy_.rejected_total() <= 10) log().warn("%s", why);
}

void BridgeNode::on_estop(const rpc::estop_t& m) {
  if (m.engaged != policy_.estop()) {
    log().warn("e-stop %s by '%s' (t = %.3f s)", m.engaged ? "ENGAGED: every joint damping" : "released",
               m.source.c_str(), static_cast<double>(robot_now_us()) * 1e-6);
  }
  policy_.set_estop(m.engaged);
  device_->set_estop(m.engaged);
}

void BridgeNode::read_and_publish(bool repeat) {
  if (!repeat) {
    device_->read(sensors_);
    sensors_.utime = utime_;
    sensors_.seq = seq_;
    BridgeMode mode = policy_.mode();
    if (device_->fault()) mode = BridgeMode::kFault;
    if (mode == BridgeMode::kNormal && device_->reports_fixture()) mode = BridgeMode::kFixture;
    sensors_.bridge_mode = mode;
    rpc::codec::to_msg(sensors_, sensors_msg_);
    status().stats().set_robot_tick(utime_, seq_);
  }
  rpc::bus::publish(bus(), "SENSORS", sensors_msg_);
  if (!repeat && !digest_path_.empty() && !policy_.shutting_down()) {  // (shutdown ticks are not the run's)
    // The bytes just published (publish() encoded them into the bus's scratch buffer).
    const int n = sensors_msg_.getEncodedSize();
    const uint64_t h = fnv1a(1469598103934665603ull, bus().encode_buffer().data(), static_cast<std::size_t>(n));
    sensors_digest_ = fnv1a(sensors_digest_, reinterpret_cast<const uint8_t*>(&h), sizeof(h));
  }
  after_publish(repeat);
}

void BridgeNode::tick() {
  if (!digest_path_.empty() && !policy_.shutting_down() && tick_digests_.size() < kDigestTicks) {
    tick_digests_.emplace_back(sensors_digest_, commands_digest_);  // what tick seq_ saw
  }
  const int64_t now = robot_now_us();
  const JointTargets& targets = policy_.decide(now, sensors_.q, device_->fault());
  before_step(utime_);
  auto& stats = status().stats();
  stats.tick_begin();
  device_->step(targets, now);
  stats.tick_end();
  report_mode();
  ++seq_;
  utime_ = wall_clock_ ? rpc::runtime::mono_us() - t0_mono_us_ : (seq_ - 1) * period_us_;
  read_and_publish(false);
}

void BridgeNode::poll(int64_t now) {
  if (started_ && !exit_code()) {
    if (!settings_.lockstep) {
      if (now >= next_deadline_us_) {
        tick();
        next_deadline_us_ += period_us_;
        const int64_t lag = rpc::runtime::mono_us() - next_deadline_us_;
        if (lag > 0) status().stats().add_deadline_misses(1);
        if (lag > kMaxLateTicksPerPoll * period_us_) next_deadline_us_ = rpc::runtime::mono_us() + period_us_;
      }
    } else if (command_seq_ >= seq_ && now < paced_us()) {
      // (paced lockstep: the command is here, the tick waits for its wall time)
    } else if (command_seq_ >= seq_) {
      if (waiting_reported_) {
        log().info("lockstep: commands arrive again (tick %lld)", static_cast<long long>(seq_));
        waiting_reported_ = false;
      }
      tick();
      waiting_since_us_ = now;
      next_republish_us_ = now + static_cast<int64_t>(settings_.republish_period_s * 1e6);
    } else if (now - waiting_since_us_ >= static_cast<int64_t>(settings_.lockstep_timeout_s * 1e6)) {
      ++lockstep_timeouts_;
      status().stats().add_dropped(1);
      if (!waiting_reported_) {
        log().warn("lockstep: no JOINT_COMMAND for tick %lld within %.2f s — is a controller running? stepping on "
                   "under the bridge policy (%s)",
                   static_cast<long long>(seq_), settings_.lockstep_timeout_s, policy_.describe());
        waiting_reported_ = true;
      }
      tick();
      waiting_since_us_ = now;
    } else if (now >= next_republish_us_) {
      read_and_publish(true);  // a controller that joined late gets this tick again
      next_republish_us_ = now + static_cast<int64_t>(settings_.republish_period_s * 1e6);
    }
    if (now >= next_description_us_) {
      description_.utime = utime_;
      description_.seq = seq_;
      rpc::bus::publish(bus(), "ROBOT_DESCRIPTION", description_);
      next_description_us_ = now + kDescriptionPeriodUs;
    }
  }
  Node::poll(now);
}

int64_t BridgeNode::paced_us() const {
  if (settings_.max_rtf <= 0.0) return 0;
  return t0_mono_us_ + static_cast<int64_t>(static_cast<double>(seq_ * period_us_) / settings_.max_rtf);
}

int64_t BridgeNode::wakeup_us() const {
  int64_t w = Node::wakeup_us();
  if (!started_) return w;
  w = std::min(w, next_description_us_);
  if (!settings_.lockstep) return std::min(w, next_deadline_us_);
  if (command_seq_ >= seq_) return std::min(w, paced_us());
  return std::min({w, next_republish_us_, waiting_since_us_ + static_cast<int64_t>(settings_.lockstep_timeout_s * 1e6)});
}

void BridgeNode::report_mode() {
  const BridgeMode mode = policy_.mode();
  const ModeReason reason = policy_.reason();
  const bool fault = device_->fault();
  if (mode == last_mode_ && reason == last_reason_ && fault == last_fault_) return;
  const std::string fault_text = fault ? device_->describe_fault() : std::string();
  if (mode == BridgeMode::kNormal) {
    status().set_state(ProcessState::kRunning);
  } else {
    status().stats().set_error(fault ? fault_text.c_str() : policy_.describe());
    status().set_state(mode == BridgeMode::kFault ? ProcessState::kFault : ProcessState::kDegraded);
  }
  if (last_reason_ != ModeReason::kNoCommand || mode != BridgeMode::kNormal) {
    log().info("mode: %s%s%s (t = %.3f s)", policy_.describe(), fault ? ": " : "", fault_text.c_str(),
               static_cast<double>(utime_) * 1e-6);
  }
  last_mode_ = mode;
  last_reason_ = reason;
  last_fault_ = fault;
}

}  // namespace rpc::bridge
