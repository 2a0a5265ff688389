#include "rpc/hw_bridge/motor_emulator_node.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "rpc/bus/typed.hpp"
#include "rpc/codec/codec.hpp"
#include "rpc/hw_bridge/transports.hpp"
#include "rpc/operator_command_t.hpp"
#include "rpc/runtime/clock.hpp"

namespace rpc::hw_bridge {

using rpc::can::SpecialFrame;
using rpc::runtime::ProcessState;

namespace {

JointLayout layout_of(const EmulatorConfig& cfg) {
  const auto& b = cfg.bridge;
  return build_joint_layout(*b.description.model, b.can, b.coupled, b.file);
}

struct SpecialCounts {
  std::uint64_t enter_motors = 0, exit_motors = 0, exit_frames = 0;
};

SpecialCounts special_counts(const std::vector<std::unique_ptr<rpc::can::MotorEmulator>>& emulators) {
  SpecialCounts c;
  for (const auto& e : emulators) {
    for (std::size_t i = 0; i < e->size(); ++i) {
      c.enter_motors += e->specialCount(i, SpecialFrame::kEnterMotorMode) > 0 ? 1 : 0;
      c.exit_motors += e->specialCount(i, SpecialFrame::kExitMotorMode) > 0 ? 1 : 0;
      c.exit_frames += e->specialCount(i, SpecialFrame::kExitMotorMode);
    }
  }
  return c;
}

}  // namespace

MotorEmulatorNode::MotorEmulatorNode(rpc::node::NodeContext& ctx, const EmulatorConfig& cfg)
    : Node(ctx, "motor_emulator"),
      cfg_(cfg),
      robot_(cfg, layout_of(cfg)),
      transports_(make_transports(cfg.bridge, Side::kMotors)),
      report_path_(ctx.args.get("report")),
      fingerprint_round_(std::stoll(ctx.args.get("fingerprint-round", "0"))) {
  build_emulators();
  robot_.set_after_step([this] { after_round(); });
  const auto& robot = cfg.bridge.description;
  true_.resize(robot.num_joints(), robot.num_feet());
  truth_.resize(robot.num_feet());
  rpc::bus::subscribe<rpc::operator_command_t>(bus(), "OPERATOR", [this](const rpc::operator_command_t& o) {
    if (o.command == "motor-emulator-silent") set_silent(true);
    if (o.command == "motor-emulator-resume") set_silent(false);
  });
}

std::unique_ptr<rpc::node::Node> MotorEmulatorNode::make(rpc::node::NodeContext& ctx) {
  EmulatorConfig cfg = load_emulator_config(ctx.args.config);
  if (ctx.args.has("udp-port-base")) cfg.bridge.transport.udp_port_base = std::stoi(ctx.args.get("udp-port-base"));
  if (ctx.args.has("silent-after")) cfg.silent_after_s = std::stod(ctx.args.get("silent-after"));
  return std::make_unique<MotorEmulatorNode>(ctx, cfg);
}

void MotorEmulatorNode::build_emulators() {
  const auto& can = cfg_.bridge.can;
  for (std::size_t b = 0; b < can.buses.size(); ++b) {
    std::vector<rpc::can::EmulatedMotor> motors;
    std::vector<std::size_t> global;
    for (std::size_t m = 0; m < can.motors.size(); ++m) {
      if (can.motors[m].bus != can.buses[b].name) continue;
      motors.push_back({can.motors[m].can_id, can.motors[m].ranges, can.buses[b].reply_length, can.buses[b].reply_can_id});
      global.push_back(m);
    }
    auto plant = [this, global](std::size_t i, const rpc::can::MotorPlantInput& in) {
      return robot_.on_frame(global[i], in);
    };
    emulators_.push_back(std::make_unique<rpc::can::MotorEmulator>(std::move(motors), *transports_[b], plant));
  }
}

std::vector<int> MotorEmulatorNode::wait_fds() const {
  std::vector<int> fds;
  for (const auto& t : transports_) fds.push_back(t->pollFd());
  return fds;
}

void MotorEmulatorNode::start() {
  log().info("%s: %zu motors on %zu bus(es); physics ticks on command rounds", cfg_.bridge.robot.c_str(),
             robot_.num_motors(), emulators_.size());
  status().set_state(ProcessState::kRunning);
  status().publish();
}

int64_t MotorEmulatorNode::wakeup_us() const {
  const int64_t idle = cfg_.imu_channel.empty() ? rpc::node::kNever
                                                : last_imu_us_ + static_cast<int64_t>(cfg_.imu_idle_period_s * 1e6);
  return std::min(Node::wakeup_us(), idle);
}

void MotorEmulatorNode::poll(int64_t now) {
  for (auto& e : emulators_) e->processPending(0);
  status().stats().tick_begin();  // compute time = one physics servo tick
  if (robot_.step_if_round_complete()) status().stats().tick_end();  // (after_round ran in the step)
  if (!cfg_.imu_channel.empty() && now - last_imu_us_ > static_cast<int64_t>(cfg_.imu_idle_period_s * 1e6)) {
    publish_imu();
  }
  watch_special_frames();
  Node::poll(now);
}

void MotorEmulatorNode::stop() {
  // Frames already in the sockets (the bridge's exit-motor-mode before it exited) count.
  for (auto& e : emulators_) e->processPending(0);
  watch_special_frames();
  write_report();
  Node::stop();
}

void MotorEmulatorNode::set_silent(bool silent) {
  if (silent == silent_) return;
  silent_ = silent;
  for (auto& e : emulators_) e->setSilent(silent);
  char buf[160];
  if (silent) {
    silent_from_round_ = robot_.rounds() + 1;
    all_damping_round_ = -1;
    std::snprintf(buf, sizeof(buf), "silent from tick %lld (t = %.3f s): no replies",
                  static_cast<long long>(silent_from_round_), static_cast<double>(robot_.utime()) * 1e-6);
  } else {
    std::snprintf(buf, sizeof(buf), "replying again from tick %lld", static_cast<long long>(robot_.rounds() + 1));
  }
  log().info("%s", buf);
  status().stats().set_error(buf);
}

// FNV-1a over the bits of the true joint q and qd: equal fingerprints = bit-identical states.
void MotorEmulatorNode::take_fingerprint() {
  robot_.sim().read(true_);
  std::uint64_t h = 1469598103934665603ull;
  for (const auto* v : {&true_.q, &true_.qd}) {
    for (Eigen::Index i = 0; i < v->size(); ++i) {
      const double x = (*v)[i];
      std::uint64_t bits = 0;
      std::memcpy(&bits, &x, sizeof(bits));
      for (int b = 0; b < 8; ++b) h = (h ^ ((bits >> (8 * b)) & 0xffu)) * 1099511628211ull;
    }
  }
  fingerprint_ = static_cast<long long>(h & 0x7fffffffffffffffull);
}

void MotorEmulatorNode::after_round() {
  last_round_ = robot_.rounds();
  if (fingerprint_round_ > 0 && last_round_ == fingerprint_round_) take_fingerprint();
  status().stats().set_robot_tick(robot_.utime(), robot_.seq());
  robot_.sim().read(true_);
  true_.utime = robot_.utime();
  true_.seq = robot_.seq();
  if (cfg_.ground_truth) {
    robot_.sim().read_truth(truth_);
    truth_.utime = robot_.utime();
    truth_.seq = robot_.seq();
    rpc::codec::to_msg(truth_, truth_msg_);
    rpc::codec::to_msg(true_, true_msg_);
    rpc::bus::publish(bus(), "GROUND_TRUTH", truth_msg_);
    rpc::bus::publish(bus(), "EMULATOR_SENSORS", true_msg_);
  }
  if (!cfg_.imu_channel.empty()) publish_imu();
  if (!cfg_.foot_wrench_channel.empty()) {
    foot_.utime = true_.utime;
    foot_.seq = true_.seq;
    foot_.num_joints = 0;
    foot_.num_feet = static_cast<int8_t>(true_.num_feet());
    foot_.foot_wrench.resize(static_cast<std::size_t>(true_.num_feet()));
    for (int f = 0; f < true_.num_feet(); ++f) {
      auto& w = foot_.foot_wrench[static_cast<std::size_t>(f)];
      w.resize(6);
      for (int k = 0; k < 6; ++k) w[static_cast<std::size_t>(k)] = true_.foot_wrench_S(k, f);
    }
    rpc::bus::publish(bus(), cfg_.foot_wrench_channel, foot_);
  }
  if (cfg_.silent_after_s > 0 && !silent_ && silent_from_round_ < 0 &&
      static_cast<double>(robot_.utime()) * 1e-6 >= cfg_.silent_after_s) {
    set_silent(true);
  }
  previous_streak_ = damping_streak_;
  damping_streak_ = round_all_damping() ? damping_streak_ + 1 : 0;
  if (silent_ && all_damping_round_ < 0 && last_round_ >= silent_from_round_) check_damping();
}

bool MotorEmulatorNode::round_all_damping() const {
  for (std::size_t m = 0; m < robot_.num_motors(); ++m) {
    const auto& in = robot_.round_input(m);
    if (!in.enabled || in.kp != 0.0 || !(in.kd > 0.0)) return false;
  }
  return true;
}

void MotorEmulatorNode::check_damping() {
  if (!round_all_damping()) return;
  all_damping_round_ = last_round_;
  char buf[160];
  std::snprintf(buf, sizeof(buf), "every motor commanded damping at tick %lld: %lld ticks after silence",
                static_cast<long long>(all_damping_round_), static_cast<long long>(all_damping_round_ - silent_from_round_));
  log().info("%s", buf);
  status().stats().set_error(buf);
}

void MotorEmulatorNode::publish_imu() {
  robot_.sim().read(true_);
  imu_.utime = robot_.utime();
  imu_.seq = robot_.seq();
  imu_.quat[0] = true_.imu_quat_WI.w();
  imu_.quat[1] = true_.imu_quat_WI.x();
  imu_.quat[2] = true_.imu_quat_WI.y();
  imu_.quat[3] = true_.imu_quat_WI.z();
  for (int k = 0; k < 3; ++k) {
    imu_.gyro[k] = true_.imu_gyro_I[k];
    imu_.accel[k] = true_.imu_accel_I[k];
  }
  rpc::bus::publish(bus(), cfg_.imu_channel, imu_);
  last_imu_us_ = rpc::runtime::mono_us();
}

void MotorEmulatorNode::watch_special_frames() {
  const SpecialCounts c = special_counts(emulators_);
  if (c.exit_frames == exit_frames_seen_) return;
  // The bridge's damping rounds just before: the exit frames themselves close a (disabled) round.
  if (exit_frames_seen_ == 0) damping_before_exit_ = std::max(damping_streak_, previous_streak_);
  exit_frames_seen_ = c.exit_frames;
  char buf[160];
  std::snprintf(buf, sizeof(buf), "exit-motor-mode received by %llu/%zu motors (%llu frames) at tick %lld",
                static_cast<unsigned long long>(c.exit_motors), robot_.num_motors(),
                static_cast<unsigned long long>(c.exit_frames), static_cast<long long>(robot_.rounds()));
  log().info("%s", buf);
  status().stats().set_error(buf);
  status().urgent();
}

void MotorEmulatorNode::write_report() const {
  const SpecialCounts c = special_counts(emulators_);
  rpc::can::MotorEmulatorStats s;
  for (const auto& e : emulators_) {
    s.commands += e->stats().commands;
    s.replies_sent += e->stats().replies_sent;
    s.replies_suppressed += e->stats().replies_suppressed;
  }
  const long long latency = all_damping_round_ < 0 ? -1 : all_damping_round_ - silent_from_round_;
  log().info("%lld ticks; exit-motor-mode received by %llu/%zu motors (%llu frames); damping %lld ticks after silence",
             static_cast<long long>(robot_.rounds()), static_cast<unsigned long long>(c.exit_motors),
             robot_.num_motors(), static_cast<unsigned long long>(c.exit_frames), latency);
  if (report_path_.empty()) return;
  FILE* f = std::fopen(report_path_.c_str(), "w");
  if (f == nullptr) {
    log().error("cannot write %s", report_path_.c_str());
    return;
  }
  std::fprintf(f, "rounds: %lld\nsilent_from_round: %lld\nall_damping_round: %lld\ndamping_latency_ticks: %lld\n",
               static_cast<long long>(robot_.rounds()), static_cast<long long>(silent_from_round_),
               static_cast<long long>(all_damping_round_), latency);
  std::fprintf(f, "motors: %zu\nenter_motor_mode_motors: %llu\nexit_motor_mode_motors: %llu\nexit_motor_mode_frames: %llu\n",
               robot_.num_motors(), static_cast<unsigned long long>(c.enter_motors),
               static_cast<unsigned long long>(c.exit_motors), static_cast<unsigned long long>(c.exit_frames));
  std::fprintf(f, "fingerprint: %lld\n", fingerprint_);
  std::fprintf(f, "damping_rounds_before_exit: %lld\n", static_cast<long long>(damping_before_exit_));
  std::fprintf(f, "commands: %llu\nreplies_sent: %llu\nreplies_suppressed: %llu\n",
               static_cast<unsigned long long>(s.commands), static_cast<unsigned long long>(s.replies_sent),
               static_cast<unsigned long long>(s.replies_suppressed));
  std::fclose(f);
}

}  // namespace rpc::hw_bridge
