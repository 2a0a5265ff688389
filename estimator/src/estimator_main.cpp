// estimator --config config/estimator/<robot>.yaml [--mode kf|simple|cheater]
//           [--state-channel STATE] [--lcm URL] [--name NAME]
// --mode overrides the file's mode; --state-channel lets a second estimator run beside
// the one that drives the controller (tests compare simple and kf in one run).
//
// Event-driven (no rate loop of its own): every SENSORS sample is turned into one
// STATE right away (utime/seq of the sample). In cheater mode a tick runs when
// SENSORS(k) and GROUND_TRUTH(k) are both in, whichever arrives second.
// PROCESS_STATUS at 10 Hz (compute time per tick, rejected samples, last error).
// With contact.source = schedule the LOCOMOTION_PLAN contact phases replace the
// force thresholds while the plan covers the sample's utime (biped: foot 0 left).
//
// Rejected samples (NaN/Inf, wrong sizes, stale seq/utime) produce no STATE at all:
// in lockstep the controller never answers that tick, the bridge times out
// (lockstep_timeout) and steps on with its safety logic (damping), which the
// controller sees as bridge_mode in the next SENSORS and as the estimator's
// rejected_inputs counter in STATE / messages_rejected in PROCESS_STATUS. An exact
// repeat of the last tick (the lockstep bridge re-sending SENSORS(k) while it
// waits) re-publishes the STATE already computed for k.
#include <cstdio>
#include <stdexcept>
#include <string>

#include "rpc/estimation/contact_schedule.hpp"
#include "rpc/estimation/estimator_config.hpp"
#include "rpc/estimation/state_estimator.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/locomotion_plan_t.hpp"
#include "rpc/runtime/lcm_node.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/loop_stats.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/runtime/shutdown.hpp"
#include "rpc/runtime/status_publisher.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/state_t.hpp"

namespace {

using namespace rpc::runtime;
using rpc::estimation::EstimatorConfig;
using rpc::estimation::EstimatorMode;
using rpc::estimation::StateEstimator;
using rpc::estimation::UpdateResult;

class EstimatorProcess {
 public:
  EstimatorProcess(const EstimatorConfig& cfg, const ProcessArgs& args)
      : est_(cfg),
        schedule_(est_.num_feet()),
        node_(args.lcm_url),
        stats_(2000),
        status_(node_, stats_, args.name),
        channel_(args.get("state-channel", "STATE")) {
    est_.init_state(state_);
    if (cfg.mode == EstimatorMode::kCheater) {
      node_.subscribe<rpc::sensors_t>("SENSORS", [this](const rpc::sensors_t& s, const RxInfo&) {
        sensors_ = s;
        have_sensors_ = true;
        try_cheater_tick();
      });
      node_.subscribe<rpc::ground_truth_t>("GROUND_TRUTH",
                                           [this](const rpc::ground_truth_t& g, const RxInfo&) {
                                             truth_ = g;
                                             have_truth_ = true;
                                             try_cheater_tick();
                                           });
    } else {
      node_.subscribe<rpc::sensors_t>("SENSORS",
                                      [this](const rpc::sensors_t& s, const RxInfo&) { tick(s); });
    }
    if (cfg.contact.source == rpc::estimation::ContactSource::kSchedule) {
      node_.subscribe<rpc::locomotion_plan_t>(
          "LOCOMOTION_PLAN", [this](const rpc::locomotion_plan_t& p, const RxInfo&) {
            if (p.accepted) schedule_.set_plan(p);
          });
    }
  }

  int run() {
    const auto& cfg = est_.config();
    log_info("%s estimator -> %s, %d joints, %d %s feet, contact on/off %.0f/%.0f N (%s)",
             to_string(cfg.mode), channel_.c_str(), est_.num_joints(), est_.num_feet(),
             cfg.foot_type == rpc::estimation::FootType::kPoint ? "point" : "surface",
             cfg.contact.force_on, cfg.contact.force_off,
             cfg.contact.source == rpc::estimation::ContactSource::kForce ? "force" : "schedule");
    stats_.set_state(rpc::process_status_t::STATE_RUNNING);
    while (!shutdown_requested()) {
      node_.handle_timeout(20);
      status_.maybe_publish();
    }
    stats_.set_state(rpc::process_status_t::STATE_STOPPING);
    status_.publish_now();
    log_info("stopped: %lld STATE published, %lld samples rejected",
             static_cast<long long>(published_), static_cast<long long>(est_.rejected()));
    return 0;
  }

 private:
  void tick(const rpc::sensors_t& s) {
    stats_.tick_begin();
    if (est_.config().contact.source == rpc::estimation::ContactSource::kSchedule) {
      schedule_.apply(s.utime, est_.contacts());
    }
    const UpdateResult r = est_.update(s, state_);
    stats_.tick_end();
    finish(r, s);
  }

  // Runs when the second message of the pair SENSORS(k)/GROUND_TRUTH(k) arrives. A
  // lockstep re-send of the pair gives kRepeat and re-publishes STATE(k).
  void try_cheater_tick() {
    if (!have_sensors_ || !have_truth_ || sensors_.seq != truth_.seq) return;
    stats_.tick_begin();
    const UpdateResult r = est_.update_cheater(sensors_, truth_, state_);
    stats_.tick_end();
    finish(r, sensors_);
  }

  void finish(UpdateResult r, const rpc::sensors_t& s) {
    if (r == UpdateResult::kRejected) {
      stats_.add_rejected(1);
      stats_.set_error(est_.last_error());
      stats_.set_state(rpc::process_status_t::STATE_DEGRADED);
      if (warned_ < 10) {
        log_warn("seq %lld: %s (no STATE published)", static_cast<long long>(s.seq),
                 est_.last_error());
        ++warned_;
      }
      return;
    }
    if (r == UpdateResult::kRepeat && published_ == 0) return;
    if (est_.rejected() > 0 && r == UpdateResult::kPublished &&
        est_.last_verdict() == rpc::estimation::InputVerdict::kOk) {
      stats_.set_state(
          rpc::process_status_t::STATE_RUNNING);  // degraded only while samples are bad
    }
    node_.publish(channel_, state_);
    stats_.set_robot_tick(state_.utime, state_.seq);
    if (r == UpdateResult::kPublished) ++published_;
  }

  StateEstimator est_;
  rpc::estimation::ContactSchedule schedule_;
  LcmNode node_;
  LoopStats stats_;
  StatusPublisher status_;
  std::string channel_;
  rpc::state_t state_;
  rpc::sensors_t sensors_;
  rpc::ground_truth_t truth_;
  bool have_sensors_ = false;
  bool have_truth_ = false;
  int64_t published_ = 0;
  int warned_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    const ProcessArgs args = parse_process_args(argc, argv, "estimator");
    set_log_name(args.name.c_str());
    if (args.help || args.config.empty()) {
      std::fprintf(
          stderr,
          "usage: estimator --config config/estimator/<robot>.yaml [--lcm URL] [--name NAME]\n");
      return args.help ? 0 : 2;
    }
    install_shutdown_handlers();
    EstimatorConfig cfg = rpc::estimation::load_estimator_config(args.config);
    if (args.has("mode")) {
      const std::string m = args.get("mode");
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
    EstimatorProcess p(cfg, args);
    return p.run();
  } catch (const std::exception& e) {
    log_error("%s", e.what());
    return 1;
  }
}
