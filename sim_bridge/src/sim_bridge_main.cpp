// sim_bridge --config config/sim/<robot>_<engine>.yaml [--mode lockstep|realtime] [--lcm URL] [--name NAME]
//
// Publishes SENSORS, GROUND_TRUTH every servo tick, ROBOT_DESCRIPTION at 1 Hz,
// PROCESS_STATUS at 10 Hz; consumes JOINT_COMMAND, ESTOP, DISTURBANCE and
// OPERATOR ("release-fixture"). Lockstep: SENSORS(k) is published, then the
// bridge steps only when JOINT_COMMAND(k) arrived (or after lockstep_timeout of
// wall time, with a clear message, using whatever the safety logic allows).
// Real time: ticks on absolute deadlines and applies the newest command.
#include <cstdio>

#include "rpc/estop_t.hpp"
#include "rpc/operator_command_t.hpp"
#include "rpc/runtime/lcm_node.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/loop_stats.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/runtime/rate_loop.hpp"
#include "rpc/runtime/shutdown.hpp"
#include "rpc/runtime/status_publisher.hpp"
#include "rpc/sim_bridge/sim_bridge_app.hpp"

namespace {

using namespace rpc::runtime;
using rpc::sim_bridge::SimBridgeApp;

class SimBridgeProcess {
 public:
  SimBridgeProcess(const rpc::sim_bridge::SimConfig& cfg, const ProcessArgs& args)
      : app_(cfg), node_(args.lcm_url), stats_(2000), status_(node_, stats_, args.name), name_(args.name) {
    node_.subscribe<rpc::joint_command_t>("JOINT_COMMAND", [this](const rpc::joint_command_t& c, const RxInfo&) {
      on_command(c);
    });
    node_.subscribe<rpc::estop_t>("ESTOP", [this](const rpc::estop_t& e, const RxInfo&) {
      if (e.engaged != app_.core().estop()) {
        log_warn("e-stop %s by '%s'", e.engaged ? "ENGAGED: all joints damping" : "released", e.source.c_str());
      }
      app_.core().set_estop(e.engaged);
    });
    node_.subscribe<rpc::wrench_disturbance_t>("DISTURBANCE", [this](const rpc::wrench_disturbance_t& d, const RxInfo&) {
      std::string err;
      if (!app_.apply_disturbance(d, &err)) {
        stats_.add_rejected(1);
        stats_.set_error(err.c_str());
        log_warn("%s", err.c_str());
      }
    });
    node_.subscribe<rpc::operator_command_t>("OPERATOR", [this](const rpc::operator_command_t& o, const RxInfo&) {
      if (o.command == "release-fixture" && app_.fixture_active()) {
        app_.release_fixture();
        log_info("virtual fixture released by operator");
      }
    });
    app_.fill_description(description_);
  }

  int run() {
    const auto& cfg = app_.config();
    log_info("%s %s, %d joints, %s at %.0f Hz (%d physics substeps)", cfg.robot.c_str(), app_.backend().engine_name(),
             app_.backend().num_joints(), cfg.lockstep ? "lockstep" : "real time", 1.0 / cfg.servo_dt, cfg.substeps);
    if (!cfg.lockstep) try_enable_realtime(name_.c_str());
    stats_.set_state(rpc::process_status_t::STATE_RUNNING);
    RateLoop loop(cfg.servo_dt);
    loop.start();
    int64_t next_description_us = 0;
    while (!shutdown_requested()) {
      publish_tick();
      if (mono_us() >= next_description_us) {
        node_.publish("ROBOT_DESCRIPTION", description_);
        next_description_us = mono_us() + 1000000;
      }
      if (cfg.lockstep) {
        wait_for_command();
      } else {
        node_.handle_pending(0);
      }
      stats_.tick_begin();
      app_.tick();
      stats_.tick_end();
      report_mode();
      status_.maybe_publish();
      if (!cfg.lockstep && !loop.wait()) stats_.add_deadline_misses(1);
    }
    stats_.set_state(rpc::process_status_t::STATE_STOPPING);
    status_.publish_now();
    log_info("stopped at seq %lld (t = %.3f s)", static_cast<long long>(app_.seq()), app_.utime() * 1e-6);
    return 0;
  }

 private:
  void on_command(const rpc::joint_command_t& c) {
    if (!app_.core().accept_command(c)) {
      stats_.add_rejected(1);
      char buf[128];
      std::snprintf(buf, sizeof(buf), "JOINT_COMMAND seq %lld rejected (NaN/Inf or %d joints): damping",
                    static_cast<long long>(c.seq), c.num_joints);
      stats_.set_error(buf);
      log_warn("%s", buf);
    }
    last_cmd_seq_ = std::max(last_cmd_seq_, c.seq);
  }

  void publish_tick() {
    app_.fill_sensors(sensors_);
    app_.fill_truth(truth_);
    stats_.set_robot_tick(app_.utime(), app_.seq());
    node_.publish("SENSORS", sensors_);
    node_.publish("GROUND_TRUTH", truth_);
  }

  // Lockstep: wait (wall time) for the command answering this tick.
  void wait_for_command() {
    const int64_t k = app_.seq();
    const int64_t deadline = mono_us() + static_cast<int64_t>(app_.config().lockstep_timeout_s * 1e6);
    int64_t republish_us = mono_us() + 100000;
    while (last_cmd_seq_ < k && !shutdown_requested()) {
      const int64_t now = mono_us();
      if (now >= republish_us) {  // a controller that joined late gets this tick again
        node_.publish("SENSORS", sensors_);
        node_.publish("GROUND_TRUTH", truth_);
        republish_us = now + 100000;
      }
      status_.maybe_publish();
      const int64_t left_ms = (deadline - now) / 1000;
      if (left_ms <= 0) {
        ++lockstep_timeouts_;
        stats_.add_dropped(1);
        if (!waiting_reported_) {
          log_warn("lockstep: no JOINT_COMMAND for tick %lld within %.2f s — is a controller running? "
                   "stepping on with the bridge's safety logic (%s)",
                   static_cast<long long>(k), app_.config().lockstep_timeout_s, to_string(app_.core().mode()));
          waiting_reported_ = true;
        }
        return;
      }
      node_.handle_timeout(static_cast<int>(std::min<int64_t>(left_ms, 50)));
    }
    if (waiting_reported_ && last_cmd_seq_ >= k) {
      log_info("lockstep: commands arrive again (tick %lld)", static_cast<long long>(k));
      waiting_reported_ = false;
    }
    node_.handle_pending(0);  // ESTOP / DISTURBANCE that came with it
  }

  void report_mode() {
    const auto mode = app_.core().mode();
    if (mode == last_mode_) return;
    if (mode != rpc::sim_bridge::BridgeMode::kNormal) {
      stats_.set_error(to_string(mode));
      stats_.set_state(rpc::process_status_t::STATE_DEGRADED);
    } else {
      stats_.set_state(rpc::process_status_t::STATE_RUNNING);
    }
    if (last_mode_ != rpc::sim_bridge::BridgeMode::kNoCommand || mode != rpc::sim_bridge::BridgeMode::kNormal) {
      log_info("mode: %s (t = %.3f s)", to_string(mode), app_.utime() * 1e-6);
    }
    last_mode_ = mode;
  }

  SimBridgeApp app_;
  LcmNode node_;
  LoopStats stats_;
  StatusPublisher status_;
  std::string name_;
  rpc::sensors_t sensors_;
  rpc::ground_truth_t truth_;
  rpc::robot_description_t description_;
  int64_t last_cmd_seq_ = 0;
  int64_t lockstep_timeouts_ = 0;
  bool waiting_reported_ = false;
  rpc::sim_bridge::BridgeMode last_mode_ = rpc::sim_bridge::BridgeMode::kNoCommand;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    const ProcessArgs args = parse_process_args(argc, argv, "sim_bridge");
    set_log_name(args.name.c_str());
    if (args.help || args.config.empty()) {
      std::fprintf(stderr, "usage: sim_bridge --config config/sim/<robot>_<engine>.yaml [--lcm URL] [--name NAME]\n");
      return args.help ? 0 : 2;
    }
    install_shutdown_handlers();
    auto cfg = rpc::sim_bridge::load_sim_config(args.config);
    if (args.has("mode")) {  // --mode lockstep|realtime overrides the file (demos run in real time)
      const std::string mode = args.get("mode");
      if (mode != "lockstep" && mode != "realtime") throw std::invalid_argument("--mode: expected lockstep or realtime");
      cfg.lockstep = mode == "lockstep";
    }
    SimBridgeProcess p(cfg, args);
    return p.run();
  } catch (const std::exception& e) {
    log_error("%s", e.what());
    return 1;
  }
}
