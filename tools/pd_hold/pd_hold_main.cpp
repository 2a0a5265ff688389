// rpc_pd_hold: the smallest controller process. Answers every SENSORS (or
// STATE) tick with a JOINT_COMMAND holding the joint positions of the first
// tick it saw, with gains --kp/--kd, echoing the tick's seq and utime (which
// is what lockstep needs). Used by the sim_bridge lockstep tests and the
// real-time-factor benchmark.
//   rpc_pd_hold [--input SENSORS|STATE] [--kp 300] [--kd 5] [--exit-after-ticks N]
// With --exit-after-ticks it exits 0 after N ticks if it saw no seq gap,
// 3 otherwise (it prints the count of missing ticks either way).
#include <cstdio>
#include <cstdlib>

#include "rpc/joint_command_t.hpp"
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

struct Holder {
  rpc::joint_command_t cmd;
  bool init = false;
  double kp = 300.0, kd = 5.0;
  int64_t last_seq = -1, gaps = 0, ticks = 0;

  template <class Msg>
  void on_tick(const Msg& m) {
    if (!init) {
      cmd.num_joints = m.num_joints;
      cmd.q_des = m.q;
      cmd.qd_des.assign(m.q.size(), 0.0);
      cmd.kp.assign(m.q.size(), kp);
      cmd.kd.assign(m.q.size(), kd);
      cmd.tau_ff.assign(m.q.size(), 0.0);
      cmd.mode = rpc::joint_command_t::MODE_RUN;
      init = true;
    } else if (m.seq > last_seq + 1) {
      gaps += m.seq - last_seq - 1;
    }
    last_seq = m.seq;
    cmd.seq = m.seq;
    cmd.utime = m.utime;
    ++ticks;
  }
};
}  // namespace

int main(int argc, char** argv) {
  try {
    const ProcessArgs args = parse_process_args(argc, argv, "pd_hold");
    set_log_name(args.name.c_str());
    install_shutdown_handlers();
    LcmNode node(args.lcm_url);
    LoopStats stats(1000);
    StatusPublisher status(node, stats, args.name);
    Holder h;
    h.kp = std::atof(args.get("kp", "300").c_str());
    h.kd = std::atof(args.get("kd", "5").c_str());
    const std::string input = args.get("input", "SENSORS");
    const int64_t exit_after = std::atoll(args.get("exit-after-ticks", "0").c_str());
    auto reply = [&] {
      node.publish("JOINT_COMMAND", h.cmd);
      stats.set_robot_tick(h.cmd.utime, h.cmd.seq);
    };
    if (input == "STATE") {
      node.subscribe<rpc::state_t>("STATE", [&](const rpc::state_t& m, const RxInfo&) {
        stats.tick_begin();
        h.on_tick(m);
        stats.tick_end();
        reply();
      });
    } else {
      node.subscribe<rpc::sensors_t>("SENSORS", [&](const rpc::sensors_t& m, const RxInfo&) {
        stats.tick_begin();
        h.on_tick(m);
        stats.tick_end();
        reply();
      });
    }
    stats.set_state(rpc::process_status_t::STATE_RUNNING);
    while (!shutdown_requested()) {
      node.handle_timeout(20);
      stats.add_dropped(0);
      status.maybe_publish();
      if (exit_after > 0 && h.ticks >= exit_after) break;
    }
    log_info("answered %lld ticks, %lld missing", static_cast<long long>(h.ticks), static_cast<long long>(h.gaps));
    if (exit_after > 0) return h.gaps == 0 && h.ticks >= exit_after ? 0 : 3;
    return 0;
  } catch (const std::exception& e) {
    log_error("%s", e.what());
    return 1;
  }
}
