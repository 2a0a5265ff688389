// hw_bridge --config config/hw/<robot>.yaml [--mode lockstep|realtime] [--udp-port-base N]
//           [--lcm URL] [--name NAME]
//
// The hardware bridge process: MotorBus (lib/can) over the configured CAN transports, the same
// LCM interface as sim_bridge. Publishes SENSORS every servo tick, ROBOT_DESCRIPTION at 1 Hz,
// PROCESS_STATUS at 10 Hz (faults and counters: messages_rejected = rejected JOINT_COMMANDs,
// messages_dropped = missed motor replies, last_error = the fault text); consumes JOINT_COMMAND,
// ESTOP and the IMU channel (imu_t).
//  - real time: ticks on absolute deadlines (RateLoop, servo_dt), robot time = monotonic clock
//    since start, applies the newest command;
//  - lockstep (deterministic tests): publishes SENSORS(k), ticks only once JOINT_COMMAND(k)
//    arrived (or after lockstep_timeout of wall time), robot time = (k - 1) servo_dt.
// A command's age is measured from the utime it echoes (the tick it answers), as in sim_bridge.
// Start-up: enter motor mode on every motor; a motor that does not answer within
// startup_timeout fails the start (exit 1, naming it). SIGINT/SIGTERM/SIGHUP: leave the loop,
// exit motor mode on every motor, exit 0. Crash signals: ExitMotorModeOnSignal sends exit motor
// mode from the handler, then the process dies by the signal.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "rpc/can/exit_motor_mode_on_signal.hpp"
#include "rpc/estop_t.hpp"
#include "rpc/hw_bridge/hw_bridge_core.hpp"
#include "rpc/hw_bridge/transports.hpp"
#include "rpc/model/model.hpp"
#include "rpc/robot_description_t.hpp"
#include "rpc/runtime/lcm_node.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/loop_stats.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/runtime/rate_loop.hpp"
#include "rpc/runtime/shutdown.hpp"
#include "rpc/runtime/status_publisher.hpp"

namespace {

using namespace rpc::runtime;
using rpc::hw_bridge::CommandResult;
using rpc::hw_bridge::HwBridgeConfig;
using rpc::hw_bridge::HwBridgeCore;

const char* mode_name(int8_t mode) {
  switch (mode) {
    case rpc::sensors_t::MODE_NORMAL:
      return "NORMAL";
    case rpc::sensors_t::MODE_DAMPING:
      return "DAMPING";
    case rpc::sensors_t::MODE_ESTOP:
      return "ESTOP";
    case rpc::sensors_t::MODE_FAULT:
      return "FAULT";
    default:
      return "?";
  }
}

bool stopping() {
  return rpc::can::ExitMotorModeOnSignal::shutdownRequested() || shutdown_requested();
}

rpc::hw_bridge::JointLayout layout_of(const HwBridgeConfig& cfg) {
  const auto model = rpc::model::Model::from_urdf(
      cfg.urdf, cfg.floating_base ? rpc::model::BaseType::kFloating : rpc::model::BaseType::kFixed);
  return rpc::hw_bridge::build_joint_layout(model, cfg.can, cfg.coupled, cfg.file);
}

class HwBridgeProcess {
 public:
  HwBridgeProcess(const HwBridgeConfig& cfg, const ProcessArgs& args)
      : cfg_(cfg),
        transports_(rpc::hw_bridge::make_transports(cfg, rpc::hw_bridge::Side::kBridge)),
        core_(cfg, layout_of(cfg), rpc::hw_bridge::raw_pointers(transports_)),
        node_(args.lcm_url),
        stats_(2000),
        status_(node_, stats_, args.name),
        name_(args.name) {
    node_.subscribe<rpc::joint_command_t>(
        "JOINT_COMMAND", [this](const rpc::joint_command_t& c, const RxInfo&) { on_command(c); });
    node_.subscribe<rpc::estop_t>("ESTOP", [this](const rpc::estop_t& e, const RxInfo&) {
      if (e.engaged != core_.estop()) {
        log_warn("e-stop %s by '%s'", e.engaged ? "ENGAGED: every motor damping" : "released",
                 e.source.c_str());
      }
      core_.set_estop(e.engaged);
    });
    if (cfg.imu.source == rpc::hw_bridge::ImuSource::kLcm) {
      node_.subscribe<rpc::imu_t>(cfg.imu.channel, [this](const rpc::imu_t& m, const RxInfo&) {
        core_.on_imu(m, robot_now_us());
      });
    }
    if (cfg.foot_force.lcm) {
      node_.subscribe<rpc::sensors_t>(cfg.foot_force.channel,
                                      [this](const rpc::sensors_t& m, const RxInfo&) {
                                        if (!core_.on_foot_wrench(m, robot_now_us()))
                                          stats_.add_rejected(1);
                                      });
    }
    fill_description();
  }

  int run() {
    rpc::can::ExitMotorModeOnSignal guard(core_.bus());
    status_.publish_now();
    if (!start()) return 1;
    log_info("%s: %zu motors on %zu bus(es), %d joints, %s at %.0f Hz", cfg_.robot.c_str(),
             core_.bus().size(), transports_.size(), core_.layout().num_joints(),
             cfg_.lockstep ? "lockstep" : "real time", 1.0 / dt());
    if (!cfg_.lockstep) try_enable_realtime(status_name());
    stats_.set_state(rpc::process_status_t::STATE_RUNNING);
    RateLoop loop(dt());
    loop.start();
    t0_mono_us_ = mono_us();
    publish_tick();
    while (!stopping()) {
      if (cfg_.lockstep) {
        wait_for_command();
      } else {
        if (!loop.wait()) stats_.add_deadline_misses(1);
        node_.handle_pending(0);
      }
      if (stopping()) break;
      ++seq_;
      utime_ = cfg_.lockstep ? std::llround(static_cast<double>(seq_ - 1) * dt() * 1e6)
                             : mono_us() - t0_mono_us_;
      stats_.tick_begin();
      core_.tick(utime_, reply_wait_us());
      stats_.tick_end();
      publish_tick();
      report_changes();
      publish_status_if_due();
    }
    return shutdown();
  }

 private:
  double dt() const { return cfg_.can.safety.servo_dt; }
  // Robot time now: the monotonic clock in real time (between ticks too), the tick's in lockstep.
  int64_t robot_now_us() const {
    return cfg_.lockstep || t0_mono_us_ == 0 ? utime_ : mono_us() - t0_mono_us_;
  }
  int reply_wait_us() const {
    return static_cast<int>(1e6 * (cfg_.lockstep ? cfg_.lockstep_reply_wait_s : cfg_.reply_wait_s));
  }
  const char* status_name() const { return name_.c_str(); }

  bool start() {
    if (!core_.start(0, static_cast<int64_t>(cfg_.startup_timeout_s * 1e6))) {
      log_error("motors did not answer enter-motor-mode within %.1f s: %s", cfg_.startup_timeout_s,
                core_.missing_motors().c_str());
      core_.stop();
      return false;
    }
    if (cfg_.imu.source ==
        rpc::hw_bridge::ImuSource::kLcm) {  // first IMU sample before any motor moves
      const int64_t end = mono_us() + static_cast<int64_t>(cfg_.startup_timeout_s * 1e6);
      while (!core_.imu_received() && mono_us() < end && !stopping()) node_.handle_timeout(20);
      if (!core_.imu_received())
        log_warn("no imu_t on %s within %.1f s", cfg_.imu.channel.c_str(), cfg_.startup_timeout_s);
    }
    return true;
  }

  void on_command(const rpc::joint_command_t& c) {
    last_cmd_seq_ = std::max(last_cmd_seq_, c.seq);
    const CommandResult r = core_.accept_command(c, std::min<int64_t>(c.utime, utime_));
    if (r == CommandResult::kAccepted) return;
    stats_.add_rejected(1);
    char buf[160];
    std::snprintf(buf, sizeof(buf), "JOINT_COMMAND seq %lld rejected (%s); previous command kept",
                  static_cast<long long>(c.seq),
                  r == CommandResult::kRejectedNonFinite ? "NaN/Inf"
                  : r == CommandResult::kRejectedSize    ? "joint count"
                                                         : "negative gain");
    stats_.set_error(buf);
    log_warn("%s", buf);
    status_due_ = true;
  }

  // Rejections and faults reach PROCESS_STATUS at once (at most every 50 ms), not only at 10 Hz.
  void publish_status_if_due() {
    if (status_due_ && mono_us() - last_forced_status_us_ > 50000) {
      status_.publish_now();
      last_forced_status_us_ = mono_us();
      status_due_ = false;
    }
    status_.maybe_publish();
  }

  void wait_for_command() {
    const int64_t deadline = mono_us() + static_cast<int64_t>(cfg_.lockstep_timeout_s * 1e6);
    int64_t republish_us = mono_us() + 100000;
    while (last_cmd_seq_ < seq_ && !stopping()) {
      publish_status_if_due();
      if (mono_us() >= republish_us) {  // a controller that joined late gets this tick again
        node_.publish("SENSORS", sensors_);
        republish_us = mono_us() + 100000;
      }
      const int64_t left_ms = (deadline - mono_us()) / 1000;
      if (left_ms <= 0) {
        if (!waiting_reported_) {
          log_warn(
              "lockstep: no JOINT_COMMAND for tick %lld within %.2f s; ticking on with the bus "
              "safety logic",
              static_cast<long long>(seq_), cfg_.lockstep_timeout_s);
          waiting_reported_ = true;
        }
        return;
      }
      node_.handle_timeout(static_cast<int>(std::min<int64_t>(left_ms, 20)));
    }
    waiting_reported_ = false;
    node_.handle_pending(0);
  }

  void publish_tick() {
    core_.fill_sensors(sensors_, utime_, seq_);
    stats_.set_robot_tick(utime_, seq_);
    node_.publish("SENSORS", sensors_);
    if (mono_us() >= next_description_us_) {
      description_.utime = utime_;
      description_.seq = seq_;
      node_.publish("ROBOT_DESCRIPTION", description_);
      next_description_us_ = mono_us() + 1000000;
    }
  }

  void report_changes() {
    const auto& bs = core_.bus().stats();
    stats_.add_dropped(static_cast<int64_t>(bs.missed_replies - missed_reported_));
    missed_reported_ = bs.missed_replies;
    const int8_t mode = core_.bridge_mode();
    const std::uint32_t faults = core_.bus().faults() | (core_.imu_stale() ? 0x100u : 0u) |
                                 (core_.foot_force_stale() ? 0x200u : 0u);
    if (mode == last_mode_ && faults == last_faults_) return;
    const std::string text = core_.describe_faults();
    log_info("bridge mode %s at tick %lld (t = %.3f s)%s%s", mode_name(mode),
             static_cast<long long>(seq_), utime_ * 1e-6, text.empty() ? "" : ": ", text.c_str());
    if (!text.empty()) stats_.set_error(text.c_str());
    stats_.set_state(mode == rpc::sensors_t::MODE_FAULT ? rpc::process_status_t::STATE_FAULT
                     : mode == rpc::sensors_t::MODE_NORMAL && !core_.imu_stale() &&
                             !core_.foot_force_stale()
                         ? rpc::process_status_t::STATE_RUNNING
                         : rpc::process_status_t::STATE_DEGRADED);
    last_mode_ = mode;
    last_faults_ = faults;
    status_.publish_now();
    last_forced_status_us_ = mono_us();
  }

  int shutdown() {
    stats_.set_state(rpc::process_status_t::STATE_STOPPING);
    core_.stop();
    const auto& bs = core_.bus().stats();
    log_info(
        "stopped at tick %lld (t = %.3f s): exit-motor-mode sent to %zu motors; %llu frames sent, "
        "%llu replies, "
        "%llu missed, %lld commands rejected",
        static_cast<long long>(seq_), utime_ * 1e-6, core_.bus().size(),
        static_cast<unsigned long long>(bs.frames_sent),
        static_cast<unsigned long long>(bs.replies),
        static_cast<unsigned long long>(bs.missed_replies),
        static_cast<long long>(stats_.rejected()));
    status_.publish_now();
    return 0;
  }

  void fill_description() {
    description_.robot = cfg_.robot;
    description_.floating_base = cfg_.floating_base;
    description_.servo_dt = dt();
    description_.num_joints = static_cast<int16_t>(core_.layout().num_joints());
    description_.joint_names = core_.layout().joint_names;
    description_.num_feet = static_cast<int8_t>(cfg_.foot_frames.size());
    description_.foot_frames = cfg_.foot_frames;
  }

  HwBridgeConfig cfg_;
  std::vector<std::unique_ptr<rpc::can::CanTransport>> transports_;
  HwBridgeCore core_;
  LcmNode node_;
  LoopStats stats_;
  StatusPublisher status_;
  std::string name_;
  rpc::sensors_t sensors_;
  rpc::robot_description_t description_;
  int64_t seq_ = 1;
  int64_t utime_ = 0;
  int64_t t0_mono_us_ = 0;
  int64_t last_cmd_seq_ = 0;
  int64_t next_description_us_ = 0;
  std::uint64_t missed_reported_ = 0;
  bool waiting_reported_ = false;
  bool status_due_ = false;
  int64_t last_forced_status_us_ = 0;
  int8_t last_mode_ = -1;
  std::uint32_t last_faults_ = 0;
};

HwBridgeConfig load(const ProcessArgs& args) {
  HwBridgeConfig cfg = rpc::hw_bridge::load_hw_config(args.config);
  if (args.has("mode")) {
    const std::string mode = args.get("mode");
    if (mode != "lockstep" && mode != "realtime")
      throw std::invalid_argument("--mode: expected lockstep or realtime");
    cfg.lockstep = mode == "lockstep";
  }
  if (args.has("udp-port-base")) cfg.transport.udp_port_base = std::stoi(args.get("udp-port-base"));
  return cfg;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const ProcessArgs args = parse_process_args(argc, argv, "hw_bridge");
    set_log_name(args.name.c_str());
    if (args.help || args.config.empty()) {
      std::fprintf(stderr,
                   "usage: hw_bridge --config config/hw/<robot>.yaml [--mode lockstep|realtime] "
                   "[--udp-port-base N] [--lcm URL] [--name NAME]\n");
      return args.help ? 0 : 2;
    }
    install_shutdown_handlers();
    HwBridgeProcess p(load(args), args);
    return p.run();
  } catch (const std::exception& e) {
    log_error("%s", e.what());
    return 1;
  }
}
