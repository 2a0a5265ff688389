// rpc_supervisor: starts the processes of a launch file, watches them and stops
// them all cleanly. Run through the ./rpc script at the repo root.
//
//   rpc_supervisor up LAUNCH [--log FILE] [--lcm URL] [--duration S]
//                  [--launch-dir DIR] [--bin-dir DIR] [--stop-timeout S]
//                  [--in-process [--mirror]] [--summary FILE]
// --in-process: the launch's nodes in this one process over the in-memory bus (sim launches);
// --mirror (implied by --log): every message also published on LCM (lcm-logger, lcm-spy, the
// console see everything, and the console's commands come in).
// --log FILE: every channel into an LCM log: rpc_logger (lossless, logger_main.cpp) on the launch's URL, or, in process, the
// memory bus written by the supervisor itself (lossless: a lockstep run outpaces a socket reader).
// At the end it prints the run summary (per process: ticks, robot vs wall time, real-time factor,
// tick compute p50 / p99 from PROCESS_STATUS); --summary FILE also writes it as YAML.
//   rpc_supervisor list [--launch-dir DIR]
//   rpc_supervisor check-lcm [--lcm URL]
//
// Exit codes: 0 clean stop (Ctrl-C, --duration, scenario succeeded), 1 a process
// failed, 2 bad usage / unknown launch / missing binary / bad launch file,
// 3 LCM cannot start or multicast does not loop back.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include "in_process.hpp"
#include "launch_file.hpp"
#include "process_group.hpp"
#include "process_monitor.hpp"
#include "rpc/auth/auth.hpp"
#include "rpc/bus/lcm_bus.hpp"
#include "rpc/bus/memory_bus.hpp"
#include "rpc/bus/typed.hpp"
#include "rpc/config/config.hpp"
#include "rpc/process_status_t.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/shutdown.hpp"

namespace {

using rpc::supervisor::LaunchFile;
using rpc::supervisor::ProcessGroup;
using rpc::supervisor::ProcessMonitor;
using rpc::supervisor::in_process_capable;
using rpc::supervisor::run_in_process;

struct Options {
  std::string command;
  std::string launch;
  std::string log_file;
  std::string summary_file;
  std::string lcm_url;
  std::string launch_dir = std::string(RPC_SOURCE_DIR) + "/config/launch";
  std::string bin_dir = std::string(RPC_BINARY_DIR) + "/bin";
  double duration_s = 0.0;
  double stop_timeout_s = 5.0;
  bool in_process = false;
  bool mirror = false;
};

void usage() {
  std::fprintf(stderr,
               "usage: rpc up LAUNCH [--log FILE] [--lcm URL] [--duration S] [--launch-dir DIR] [--in-process [--mirror]] [--summary FILE]\n"
               "       rpc list\n"
               "       rpc check-lcm [--lcm URL]\n");
}

bool parse(int argc, char** argv, Options& o) {
  if (argc < 2) return false;
  o.command = argv[1];
  int i = 2;
  if (o.command == "up") {
    if (argc < 3 || argv[2][0] == '-') return false;
    o.launch = argv[2];
    i = 3;
  }
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--in-process") {
      o.in_process = true;
      continue;
    }
    if (a == "--mirror") {
      o.mirror = true;
      continue;
    }
    if (i + 1 >= argc) return false;
    const std::string v = argv[++i];
    if (a == "--log") o.log_file = v;
    else if (a == "--summary") o.summary_file = v;
    else if (a == "--lcm") o.lcm_url = v;
    else if (a == "--duration") o.duration_s = std::atof(v.c_str());
    else if (a == "--launch-dir") o.launch_dir = v;
    else if (a == "--bin-dir") o.bin_dir = v;
    else if (a == "--stop-timeout") o.stop_timeout_s = std::atof(v.c_str());
    else return false;
  }
  return o.command == "up" || o.command == "list" || o.command == "check-lcm";
}

// Publishes a probe on a private channel and waits for it to come back: on
// udpm this proves that multicast loops back on this machine.
bool check_lcm(const std::string& url) {
  try {
    rpc::bus::LcmBus bus(url);
    const std::string ch = "RPC_SUPERVISOR_PROBE_" + std::to_string(::getpid());
    bool heard = false;
    rpc::bus::subscribe<rpc::process_status_t>(bus, ch, [&](const rpc::process_status_t&) { heard = true; });
    rpc::process_status_t probe{};
    probe.name = "supervisor-probe";
    for (int attempt = 0; attempt < 5 && !heard; ++attempt) {
      rpc::bus::publish(bus, ch, probe);
      bus.handle(200000);
    }
    if (heard) return true;
    std::fprintf(stderr, "supervisor: LCM started on %s but its own messages do not come back:\n",
                 bus.url().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "supervisor: %s\n", e.what());
  }
  std::fprintf(stderr,
               "supervisor: multicast is not routed on loopback. Fix (as root):\n"
               "    ip link set lo up\n"
               "    ip route add 224.0.0.0/4 dev lo\n");
  return false;
}

void report(const Options& o, const LaunchFile& launch, const ProcessMonitor& monitor) {
  monitor.print_summary(stdout);
  if (o.summary_file.empty()) return;
  std::FILE* f = std::fopen(o.summary_file.c_str(), "w");
  if (f == nullptr) {
    std::fprintf(stderr, "supervisor: cannot write --summary %s\n", o.summary_file.c_str());
    return;
  }
  monitor.write_summary_yaml(f, launch.name, o.in_process ? "in-process" : "multi-process");
  std::fclose(f);
}

int run_up(const Options& o) {
  LaunchFile launch;
  try {
    launch = rpc::supervisor::load_launch(o.launch_dir, o.launch);
    rpc::supervisor::resolve_binaries(launch, o.bin_dir, RPC_SOURCE_DIR);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "supervisor: %s\n", e.what());
    return 2;
  }
  if (!launch.auth_key.empty()) {
    try {
      (void)rpc::auth::load_key(launch.auth_key);  // refuse a missing or group-readable key now
    } catch (const std::exception& e) {
      std::fprintf(stderr, "supervisor: launch '%s' authenticates its commands: %s\n", launch.name.c_str(), e.what());
      return 2;
    }
    for (auto& p : launch.processes) p.args.insert(p.args.end(), {"--auth-key", launch.auth_key});
    ::setenv("RPC_AUTH_KEY", launch.auth_key.c_str(), 1);
  }
  const std::string url = rpc::bus::resolve_lcm_url(!o.lcm_url.empty() ? o.lcm_url : launch.lcm_url);
  const bool use_lcm = !o.in_process || o.mirror || !o.log_file.empty();
  if (o.in_process) {
    std::string why;
    if (!in_process_capable(launch, &why)) {
      std::fprintf(stderr, "supervisor: --in-process: %s\n", why.c_str());
      return 2;
    }
  }
  rpc::supervisor::keep_off_spinning_cpus(launch);
  if (use_lcm && !check_lcm(url)) return 3;
  ::setenv("LCM_DEFAULT_URL", url.c_str(), 1);

  // Multi-process: the supervisor hears its processes on LCM. In process, the nodes' statuses are
  // on the host's bus, and the supervisor keeps no socket of its own in the group (every member
  // socket costs each mirrored publication a delivery).
  std::unique_ptr<rpc::bus::Bus> node;
  if (o.in_process) {
    node = std::make_unique<rpc::bus::MemoryBus>();
  } else {
    node = std::make_unique<rpc::bus::LcmBus>(url);
  }
  ProcessMonitor monitor(*node);
  ProcessGroup group(*node, monitor, o.stop_timeout_s);
  std::printf("supervisor: launch '%s'%s%s on %s%s%s\n", launch.name.c_str(),
              launch.description.empty() ? "" : ": ", launch.description.c_str(), url.c_str(),
              launch.auth_key.empty() ? "" : ", commands authenticated with ", launch.auth_key.c_str());
  if (!o.log_file.empty() && !o.in_process) {
    rpc::supervisor::ProcessSpec logger;
    logger.name = "logger";
    // The observer must not be the one that falls behind: a lockstep run goes as fast as the
    // host allows. rpc_logger (logger_main.cpp) reads from a 64 MiB socket buffer and drains it
    // when stopped (it is stopped last); at nice -10, every thread of it (without the privilege
    // nice says so and runs it at the normal priority).
    logger.resolved = "/usr/bin/nice";
    logger.args = {"-n", "-10", std::string(RPC_BINARY_DIR) + "/bin/rpc_logger", "--lcm", url, o.log_file};
    logger.wait_ready = false;
    if (!group.start(logger)) return group.stop_all(1);
    std::printf("supervisor: logging every channel to %s\n", o.log_file.c_str());
  }
  if (o.in_process) {
    const int code = run_in_process(launch, use_lcm ? url : std::string(), o.duration_s,
                                    [&](const ProcessMonitor& m) { report(o, launch, m); }, o.log_file);
    return group.stop_all(code);
  }
  for (const auto& spec : launch.processes) {
    if (rpc::runtime::shutdown_requested()) return group.stop_all(0);
    if (!group.start(spec)) return group.stop_all(1);
  }
  std::printf("supervisor: all %zu processes running; Ctrl-C stops them\n", launch.processes.size());
  std::fflush(stdout);
  const int code = group.stop_all(group.watch(o.duration_s));
  report(o, launch, monitor);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  rpc::runtime::set_log_name("supervisor");
  Options o;
  if (!parse(argc, argv, o)) {
    usage();
    return 2;
  }
  rpc::runtime::install_shutdown_handlers();
  if (o.command == "list") {
    for (const auto& n : rpc::supervisor::list_launches(o.launch_dir)) std::printf("%s\n", n.c_str());
    return 0;
  }
  if (o.command == "check-lcm") {
    const bool ok = check_lcm(rpc::bus::resolve_lcm_url(o.lcm_url));
    if (ok) std::printf("supervisor: LCM ok on %s\n", rpc::bus::resolve_lcm_url(o.lcm_url).c_str());
    return ok ? 0 : 3;
  }
  return run_up(o);
}
