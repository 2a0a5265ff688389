#include "process_monitor.hpp"

#include "rpc/bus/typed.hpp"

namespace rpc::supervisor {

ProcessMonitor::ProcessMonitor(rpc::bus::Bus& bus) {
  rpc::bus::subscribe<rpc::process_status_t>(bus, "PROCESS_STATUS", [this](const rpc::process_status_t& m,
                                                                            const rpc::bus::RawMessage& raw) {
    on_status(m, raw.recv_mono_us);
  });
}

void ProcessMonitor::on_status(const rpc::process_status_t& m, int64_t now) {
  ProcessView& v = views_[m.name];
  v.last_heard_us = now;
  ++v.count;
  v.last = m;
}

bool ProcessMonitor::ready(const std::string& name) const { return views_.count(name) > 0; }

const ProcessView* ProcessMonitor::find(const std::string& name) const {
  auto it = views_.find(name);
  return it == views_.end() ? nullptr : &it->second;
}

}  // namespace rpc::supervisor
