#include "process_monitor.hpp"

#include <algorithm>

#include "rpc/bus/typed.hpp"

namespace rpc::supervisor {

ProcessMonitor::ProcessMonitor(rpc::bus::Bus& bus) {
  rpc::bus::subscribe<rpc::process_status_t>(bus, "PROCESS_STATUS", [this](const rpc::process_status_t& m,
                                                                            const rpc::bus::RawMessage& raw) {
    on_status(m, raw.recv_mono_us, raw.source);
  });
}

void ProcessMonitor::expect(const std::string& name, int pid) {
  expecting_ = true;
  ProcessView& v = views_[name];
  if (v.count > 0) v.run = RunRecord{};  // a restarted instance: its own run
  v.expected_pid = pid;
  v.bound = false;
  v.count = 0;
}

bool ProcessMonitor::on_status(const rpc::process_status_t& m, int64_t now, uint64_t source) {
  auto it = views_.find(m.name);
  if (expecting_) {
    if (it == views_.end() || m.pid != it->second.expected_pid || (it->second.bound && source != it->second.source)) {
      ++stray_;
      return false;
    }
  } else if (it == views_.end()) {
    it = views_.emplace(m.name, ProcessView{}).first;
  }
  ProcessView& v = it->second;
  if (!expecting_ && v.count > 0 && m.pid != v.last.pid) v.run = RunRecord{};  // a restarted instance
  if (!v.bound) {
    v.bound = true;
    v.source = source;
  }
  v.last_heard_us = now;
  ++v.count;
  v.last = m;
  RunRecord& r = v.run;
  if (m.state != rpc::process_status_t::STATE_RUNNING || m.ticks <= 0) return true;
  if (r.ticks0 < 0) {
    r.ticks0 = m.ticks;
    r.utime0 = m.utime;
    r.wall0 = m.wall_utime;
    r.misses0 = m.deadline_misses;
  }
  r.ticks1 = m.ticks;
  r.utime1 = m.utime;
  r.wall1 = m.wall_utime;
  r.misses1 = m.deadline_misses;
  r.p50_us.push_back(m.compute_p50_us);
  r.p99_us.push_back(m.compute_p99_us);
  r.max_us = std::max(r.max_us, m.compute_max_us);
  return true;
}

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}
}  // namespace

double RunRecord::real_time_factor() const {
  return wall1 > wall0 && utime1 > utime0 ? robot_s() / wall_s() : 0.0;
}
double RunRecord::tick_rate_hz() const {
  return wall1 > wall0 ? static_cast<double>(ticks1 - ticks0) / wall_s() : 0.0;
}
double RunRecord::median_p50_us() const { return median(p50_us); }
double RunRecord::median_p99_us() const { return median(p99_us); }

void ProcessMonitor::print_summary(std::FILE* out) const {
  std::fprintf(out, "supervisor: run summary (PROCESS_STATUS, first to last running status)\n");
  std::fprintf(out, "supervisor:   %-16s %9s %8s %8s %7s %9s %7s %11s %11s\n", "process", "ticks", "robot s", "wall s",
               "RTF", "ticks/s", "misses", "tick p50 us", "tick p99 us");
  for (const auto& [name, v] : views_) {
    const RunRecord& r = v.run;
    if (r.ticks0 < 0) continue;
    std::fprintf(out, "supervisor:   %-16s %9lld %8.2f %8.2f %7.2f %9.1f %7lld %11.1f %11.1f\n", name.c_str(),
                 static_cast<long long>(r.ticks1 - r.ticks0), r.robot_s(), r.wall_s(), r.real_time_factor(),
                 r.tick_rate_hz(), static_cast<long long>(r.deadline_misses()), r.median_p50_us(), r.median_p99_us());
  }
}

void ProcessMonitor::write_summary_yaml(std::FILE* out, const std::string& launch, const std::string& mode) const {
  std::fprintf(out, "launch: %s\nmode: %s\nprocesses:\n", launch.c_str(), mode.c_str());
  for (const auto& [name, v] : views_) {
    const RunRecord& r = v.run;
    if (r.ticks0 < 0) continue;
    std::fprintf(out,
                 "  - {name: %s, ticks: %lld, robot_s: %.4f, wall_s: %.4f, rtf: %.4f, compute_p50_us: %.2f, "
                 "compute_p99_us: %.2f, compute_max_us: %.2f, tick_rate_hz: %.2f, deadline_misses: %lld}\n",
                 name.c_str(), static_cast<long long>(r.ticks1 - r.ticks0), r.robot_s(), r.wall_s(),
                 r.real_time_factor(), r.median_p50_us(), r.median_p99_us(), r.max_us, r.tick_rate_hz(),
                 static_cast<long long>(r.deadline_misses()));
  }
}

bool ProcessMonitor::ready(const std::string& name) const {
  auto it = views_.find(name);
  return it != views_.end() && it->second.count > 0;
}

bool ProcessMonitor::heard_from(const std::string& name, int pid) const {
  auto it = views_.find(name);
  return it != views_.end() && it->second.count > 0 && it->second.last.pid == pid;
}

const ProcessView* ProcessMonitor::find(const std::string& name) const {
  auto it = views_.find(name);
  return it == views_.end() ? nullptr : &it->second;
}

}  // namespace rpc::supervisor
