#include "in_process.hpp"

#include <cstdio>
#include <functional>
#include <memory>
#include <optional>

#include "../pd_hold/pd_hold_node.hpp"
#include "../scenario/scenario_node.hpp"
#include "rpc/controller/controller_node.hpp"
#include "rpc/controller/mpc_node.hpp"
#include "rpc/estimator/estimator_node.hpp"
#include "rpc/bus/log_writer.hpp"
#include "rpc/node/in_process_host.hpp"
#include "rpc/node/run_process.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/planner/planner_node.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/sim_bridge/sim_bridge_node.hpp"

namespace rpc::supervisor {
namespace {

using Factory = std::function<std::unique_ptr<rpc::node::Node>(rpc::node::NodeContext&)>;

// The node behind a launch file's exec (nullptr: none).
Factory factory_of(const std::string& exec) {
  const auto slash = exec.find_last_of('/');
  const std::string name = slash == std::string::npos ? exec : exec.substr(slash + 1);
  if (name == "sim_bridge") return &rpc::sim_bridge::SimBridgeNode::make;
  if (name == "estimator") return &rpc::estimator::EstimatorNode::make;
  if (name == "planner") return &rpc::planner::PlannerNode::make;
  if (name == "controller") return &rpc::controller::ControllerNode::make;
  if (name == "rpc_mpc") return &rpc::controller::MpcNode::make;
  if (name == "rpc_scenario") return &rpc::tools::ScenarioNode::make;
  if (name == "rpc_pd_hold") return &rpc::tools::PdHoldNode::make;
  return nullptr;
}

// One thread runs every node: it takes the highest real-time priority of the launch's processes
// and the CPUs of that process (the servo path's placement); none when the launch sets none. It
// spins between ticks when a process of the launch spins (`wait: spin`: the one thread is the
// whole servo path), on the CPUs of the highest-priority process, which must have some.
struct ServoPlacement {
  const ProcessSpec* top = nullptr;      ///< the highest real-time priority (its CPUs)
  const ProcessSpec* spinner = nullptr;  ///< the first process with wait: spin
};

ServoPlacement servo_placement(const LaunchFile& launch) {
  ServoPlacement s;
  for (const auto& p : launch.processes) {
    if (p.rt_priority > 0 && (s.top == nullptr || p.rt_priority > s.top->rt_priority)) s.top = &p;
    if (p.rt_wait == rpc::runtime::WaitMode::kSpin && s.spinner == nullptr) s.spinner = &p;
  }
  return s;
}

rpc::runtime::WaitMode apply_launch_realtime(const LaunchFile& launch) {
  const ServoPlacement s = servo_placement(launch);
  const ProcessSpec* top = s.top != nullptr ? s.top : s.spinner;
  const ProcessSpec* spinner = s.spinner;
  if (top == nullptr) return rpc::runtime::WaitMode::kSleep;
  rpc::runtime::ProcessArgs args;
  if (top->rt_priority > 0) args.extra["rt-priority"] = std::to_string(top->rt_priority);
  if (!top->cpus.empty()) args.extra["cpus"] = top->cpus;
  if (spinner != nullptr) args.extra["rt-wait"] = "spin";
  return rpc::node::apply_realtime(args, rpc::runtime::Logger("supervisor"));
}

}  // namespace

bool in_process_capable(const LaunchFile& launch, std::string* why) {
  for (const auto& p : launch.processes) {
    if (!factory_of(p.exec)) {
      if (why != nullptr) {
        *why = "process '" + p.name + "' (" + p.exec + ") has no in-process node (sim_bridge, estimator, planner, "
               "controller, rpc_scenario, rpc_pd_hold have one; hardware bridges keep their own process)";
      }
      return false;
    }
  }
  const ServoPlacement placement = servo_placement(launch);  // what apply_launch_realtime takes
  const ProcessSpec* top = placement.top;
  const ProcessSpec* spinner = placement.spinner;
  if (spinner != nullptr && top != nullptr && top->cpus != spinner->cpus) {
    if (why != nullptr) {
      *why = launch.path + ": process '" + spinner->name + "': realtime.wait: spin: in process the one thread spins on "
             "the cpus of the highest-priority process '" + top->name + "' (" + (top->cpus.empty() ? "none" : top->cpus) +
             "), not on " + spinner->cpus + ": give both the same cpus";
    }
    return false;
  }
  return true;
}

int run_in_process(const LaunchFile& launch, const std::string& mirror_url, double duration_s,
                   const std::function<void(const ProcessMonitor&)>& report, const std::string& log_file) {
  rpc::node::InProcessHost host(mirror_url);
  ProcessMonitor monitor(host.bus());
  std::optional<rpc::bus::LogWriter> log;
  if (!log_file.empty()) {
    try {
      log.emplace(log_file);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "supervisor: %s\n", e.what());
      return 1;
    }
    // Every message in publication order, the mirror's injected ones included.
    rpc::bus::LogWriter* w = &*log;
    host.bus().subscribe_raw("", [w](const rpc::bus::RawMessage& m) {
      w->append(m.channel, m.data, m.size, rpc::runtime::wall_us());
    });
    std::printf("supervisor: logging every channel to %s (in process, lossless)\n", log_file.c_str());
  }
  std::vector<bool> scenario;
  for (const auto& p : launch.processes) {
    std::vector<std::string> argv_s{p.exec};
    argv_s.insert(argv_s.end(), p.args.begin(), p.args.end());
    argv_s.insert(argv_s.end(), {"--name", p.name});
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    const rpc::runtime::ProcessArgs args =
        rpc::runtime::parse_process_args(static_cast<int>(argv.size()), argv.data(), p.name);
    rpc::node::NodeContext ctx = host.context(args);
    try {
      host.add(factory_of(p.exec)(ctx));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "supervisor: '%s' cannot start: %s\n", p.name.c_str(), e.what());
      return 1;
    }
    scenario.push_back(p.scenario);
    std::printf("supervisor: %-16s in process\n", p.name.c_str());
  }
  std::printf("supervisor: all %zu nodes in one process%s%s; Ctrl-C stops them\n", launch.processes.size(),
              mirror_url.empty() ? "" : ", mirrored on ", mirror_url.c_str());
  std::fflush(stdout);
  host.set_wait_mode(apply_launch_realtime(launch));
  const int code = host.run(duration_s);
  if (log) {
    log->close();
    const auto st = log->stats();
    std::printf("supervisor: log %s: %lld events, %.1f MB%s\n", log_file.c_str(), static_cast<long long>(st.events),
                static_cast<double>(st.bytes) * 1e-6,
                st.waits == 0 ? "" : (", the run waited for the disk " + std::to_string(st.waits) + " times (" +
                                      std::to_string(st.waited_us / 1000) + " ms)").c_str());
  }
  report(monitor);
  for (std::size_t i = 0; i < host.nodes().size(); ++i) {
    const auto& n = host.nodes()[i];
    if (!n->exit_code()) continue;
    if (scenario[i]) {
      std::printf("supervisor: scenario '%s' exited with code %d\n", n->name().c_str(), *n->exit_code());
      return *n->exit_code() == 0 ? 0 : 1;
    }
    std::fprintf(stderr, "supervisor: '%s' finished unexpectedly (code %d)\n", n->name().c_str(), *n->exit_code());
    return 1;
  }
  return code == 0 ? 0 : 1;
}

}  // namespace rpc::supervisor
