// planner --config config/planner/<robot>.yaml [--lcm URL] [--name NAME]
//
// Answers every PLAN_REQUEST with one LOCOMOTION_PLAN (same request_id):
// footsteps from the request's stance soles, contact schedule, DCM and CoM
// Hermite pieces and the final pelvis pose (PlanBuilder). A request it cannot
// satisfy is answered with accepted = false and the reason, which also becomes
// PROCESS_STATUS.last_error. Plans are computed in the LCM handler, as soon as
// the request arrives (event-driven: no wall-clock timing decides anything);
// the controller holds the tick at the plan's start until the plan is there,
// so lockstep runs are reproducible. PROCESS_STATUS at 10 Hz; its compute
// times are the planning times.
#include <cstdio>

#include "rpc/locomotion_plan_t.hpp"
#include "rpc/plan_request_t.hpp"
#include "rpc/planner/plan_builder.hpp"
#include "rpc/runtime/lcm_node.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/loop_stats.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/runtime/shutdown.hpp"
#include "rpc/runtime/status_publisher.hpp"

namespace {

using namespace rpc::runtime;

class PlannerProcess {
 public:
  PlannerProcess(const rpc::planner::PlannerConfig& cfg, const ProcessArgs& args)
      : builder_(cfg), node_(args.lcm_url), stats_(1000), status_(node_, stats_, args.name) {
    node_.subscribe<rpc::plan_request_t>(
        "PLAN_REQUEST", [this](const rpc::plan_request_t& r, const RxInfo&) { on_request(r); });
  }

  int run() {
    stats_.set_state(rpc::process_status_t::STATE_RUNNING);
    log_info("waiting for PLAN_REQUEST");
    while (!shutdown_requested()) {
      node_.handle_timeout(20);
      status_.maybe_publish();
    }
    stats_.set_state(rpc::process_status_t::STATE_STOPPING);
    status_.publish_now();
    return 0;
  }

 private:
  void on_request(const rpc::plan_request_t& r) {
    stats_.tick_begin();
    const bool ok = builder_.build(r, plan_);
    stats_.tick_end();
    stats_.set_robot_tick(r.utime, r.seq);
    node_.publish("LOCOMOTION_PLAN", plan_);
    if (ok) {
      log_info("request %d '%s': %d footsteps, %.2f s, %d+%d segments", r.request_id,
               r.command.c_str(), static_cast<int>(plan_.num_footsteps), plan_.duration,
               static_cast<int>(plan_.num_dcm_segments), static_cast<int>(plan_.num_com_segments));
    } else {
      stats_.add_rejected(1);
      const std::string e =
          "request " + std::to_string(r.request_id) + " rejected: " + plan_.reason;
      stats_.set_error(e.c_str());
      log_warn("%s", e.c_str());
    }
    status_.publish_now();
  }

  rpc::planner::PlanBuilder builder_;
  LcmNode node_;
  LoopStats stats_;
  StatusPublisher status_;
  rpc::locomotion_plan_t plan_;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    const ProcessArgs args = parse_process_args(argc, argv, "planner");
    set_log_name(args.name.c_str());
    if (args.help || args.config.empty()) {
      std::fprintf(
          stderr,
          "usage: planner --config config/planner/<robot>.yaml [--lcm URL] [--name NAME]\n");
      return args.help ? 0 : 2;
    }
    install_shutdown_handlers();
    PlannerProcess p(rpc::planner::load_planner_config(args.config), args);
    return p.run();
  } catch (const std::exception& e) {
    log_error("%s", e.what());
    return 1;
  }
}
