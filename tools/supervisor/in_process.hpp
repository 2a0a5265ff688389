// In-process launches: the nodes of a launch file in one process over the in-memory bus
// (`rpc up LAUNCH --in-process [--mirror]`). Each process entry's exec names a node factory;
// its args are parsed as the process would parse them (--config, --mode, ...). Hardware launches
// (hw_bridge, motor_emulator) talk to devices with their own timing and stay multi-process.
// The one thread takes the highest `realtime:` priority of the launch and that process's CPUs.
#pragma once

#include <functional>
#include <string>

#include "launch_file.hpp"
#include "process_monitor.hpp"

namespace rpc::supervisor {

/// True when every process of `launch` has a node factory; else false with `why` naming the first
/// that has none.
bool in_process_capable(const LaunchFile& launch, std::string* why);

/// Runs the launch in this process. `mirror_url` empty: no LCM; otherwise every message is also
/// published there (lcm-logger, lcm-spy, the console see it) and outside messages come in.
/// Returns the supervisor's exit code (0: scenario succeeded / stop requested / duration; 1: a
/// node failed or the scenario failed). `report` sees the nodes' statuses of the run at the end.
/// `log_file` non-empty: every message of the memory bus goes to that LCM log (rpc::bus::LogWriter:
/// lossless, where lcm-logger on the mirror loses what a faster-than-real-time run outpaces).
/// A node that cannot be made (a config error) is reported naming it, exit code 1.
int run_in_process(const LaunchFile& launch, const std::string& mirror_url, double duration_s,
                   const std::function<void(const ProcessMonitor&)>& report, const std::string& log_file = "");

}  // namespace rpc::supervisor
