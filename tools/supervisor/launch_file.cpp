#include "launch_file.hpp"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <sched.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <stdexcept>

#include "rpc/config/config.hpp"

namespace rpc::supervisor {
namespace {
std::string expand_home(const std::string& p) {
  if (p.rfind("~/", 0) != 0) return p;
  const char* home = std::getenv("HOME");
  return std::string(home != nullptr ? home : "") + p.substr(1);
}

bool is_executable(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}
}  // namespace

std::set<int> parse_cpu_list(const std::string& list) {
  std::set<int> out;
  std::size_t i = 0;
  while (i <= list.size()) {
    const std::size_t comma = std::min(list.find(',', i), list.size());
    const std::string item = list.substr(i, comma - i);
    if (item.empty() || item.size() > 4 || item.find_first_not_of("0123456789") != std::string::npos) return {};
    out.insert(std::stoi(item));
    i = comma + 1;
  }
  return out;
}

std::vector<std::string> list_launches(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (dirent* e = ::readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.compare(n.size() - 5, 5, ".yaml") == 0) out.push_back(n.substr(0, n.size() - 5));
    }
    ::closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

LaunchFile load_launch(const std::string& dir, const std::string& name) {
  const auto names = list_launches(dir);
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string msg = "unknown launch '" + name + "'; available launches in " + dir + ":";
    for (const auto& n : names) msg += "\n  " + n;
    throw std::runtime_error(msg);
  }
  using rpc::config::Config;
  LaunchFile lf;
  lf.name = name;
  lf.path = dir + "/" + name + ".yaml";
  const Config cfg = Config::load(lf.path);
  cfg.check_keys({"description", "lcm_url", "auth", "processes"});
  lf.description = cfg.get_or<std::string>("description", "");
  lf.lcm_url = cfg.get_or<std::string>("lcm_url", "");
  const bool hardware = name.find("_hw") != std::string::npos;
  if (cfg.has("auth") && cfg.node()["auth"].IsScalar()) {
    const std::string a = cfg.get<std::string>("auth");
    if (a != "none") cfg.fail("auth", "expected none or {key: FILE}, got '" + a + "'");
  } else if (cfg.has("auth")) {
    const Config a = cfg.child("auth");
    a.check_keys({"key"});
    lf.auth_key = expand_home(a.get<std::string>("key"));
  } else if (hardware) {
    const char* env = std::getenv("RPC_AUTH_KEY");
    lf.auth_key = env != nullptr && env[0] != '\0' ? std::string(env) : expand_home("~/.config/rpc/auth.key");
  }
  for (const Config& p : cfg.list("processes")) {
    p.check_keys({"name", "exec", "args", "wait_ready", "ready_timeout", "role", "realtime", "restart", "liveness"});
    ProcessSpec s;
    s.name = p.get<std::string>("name");
    s.exec = p.get<std::string>("exec");
    if (p.has("args")) s.args = p.get_vector<std::string>("args");
    s.wait_ready = p.get_or<bool>("wait_ready", true);
    s.ready_timeout_s = p.get_or<double>("ready_timeout", 10.0);
    const std::string role = p.get_or<std::string>("role", "service");
    if (role != "service" && role != "scenario") {
      throw rpc::config::ConfigError(p.where("role", "expected service or scenario, got '" + role + "'"));
    }
    s.scenario = role == "scenario";
    if (p.has("realtime")) {
      const Config rt = p.child("realtime");
      rt.check_keys({"priority", "cpus", "wait"});
      s.rt_priority = rt.get_or<int>("priority", 0);
      if (s.rt_priority < 0 || s.rt_priority > 99) rt.fail("priority", "must be in 1..99 (SCHED_FIFO)");
      s.cpus = rt.get_or<std::string>("cpus", "");
      if (!s.cpus.empty() && parse_cpu_list(s.cpus).empty()) rt.fail("cpus", "expected CPU numbers separated by commas, got '" + s.cpus + "'");
      const std::string wait = rt.get_or<std::string>("wait", "sleep");
      if (!rpc::runtime::parse_wait_mode(wait, &s.rt_wait)) rt.fail("wait", "expected sleep or spin, got '" + wait + "'");
      if (s.rt_wait == rpc::runtime::WaitMode::kSpin && s.cpus.empty()) {
        rt.fail("wait", "spin needs cpus: spinning takes a whole CPU, only a pinned one (e.g. cpus: \"1\")");
      }
    }
    if (p.has("restart")) {
      const Config r = p.child("restart");
      r.check_keys({"policy", "max", "backoff"});
      const std::string policy = r.get<std::string>("policy");
      if (policy == "never") s.restart = ProcessSpec::Restart::kNever;
      else if (policy == "on-failure") s.restart = ProcessSpec::Restart::kOnFailure;
      else if (policy == "always") s.restart = ProcessSpec::Restart::kAlways;
      else r.fail("policy", "expected never, on-failure or always, got '" + policy + "'");
      s.max_restarts = r.get_or<int>("max", s.max_restarts);
      if (s.max_restarts < 0) r.fail("max", "must be >= 0");
      s.restart_backoff_s = r.get_or<double>("backoff", s.restart_backoff_s);
      if (!(s.restart_backoff_s >= 0.0 && s.restart_backoff_s <= 60.0)) r.fail("backoff", "must be in [0, 60] s");
    }
    if (p.has("liveness")) {
      const Config l = p.child("liveness");
      l.check_keys({"timeout", "on_hang"});
      s.liveness_timeout_s = l.get_or<double>("timeout", s.liveness_timeout_s);
      if (!(s.liveness_timeout_s >= 0.05 && s.liveness_timeout_s <= 600.0)) l.fail("timeout", "must be in [0.05, 600] s");
      const std::string a = l.get_or<std::string>("on_hang", "report");
      if (a == "report") s.on_hang = ProcessSpec::OnHang::kReport;
      else if (a == "restart") s.on_hang = ProcessSpec::OnHang::kRestart;
      else if (a == "stop") s.on_hang = ProcessSpec::OnHang::kStop;
      else l.fail("on_hang", "expected report, restart or stop, got '" + a + "'");
    }
    if (s.scenario && s.restart != ProcessSpec::Restart::kNever) {
      throw rpc::config::ConfigError(p.where("restart", "a scenario process is never restarted (its exit ends the run)"));
    }
    for (const auto& other : lf.processes) {
      if (other.name == s.name) throw rpc::config::ConfigError(p.where("name", "duplicate name '" + s.name + "'"));
    }
    lf.processes.push_back(std::move(s));
  }
  if (lf.processes.empty()) throw rpc::config::ConfigError(lf.path + ": processes: empty");
  // A process that spins keeps its CPU: whatever else is pinned there must preempt it.
  const std::vector<Config> entries = cfg.list("processes");
  for (std::size_t i = 0; i < lf.processes.size(); ++i) {
    const ProcessSpec& spinner = lf.processes[i];
    if (spinner.rt_wait != rpc::runtime::WaitMode::kSpin) continue;
    const std::set<int> mine = parse_cpu_list(spinner.cpus);
    for (const ProcessSpec& other : lf.processes) {
      if (&other == &spinner || other.cpus.empty()) continue;
      bool shared = false;
      for (int c : parse_cpu_list(other.cpus)) shared = shared || mine.count(c) > 0;
      if (!shared || (other.rt_wait != rpc::runtime::WaitMode::kSpin && other.rt_priority > spinner.rt_priority)) continue;
      entries[i].child("realtime").fail(
          "wait", "spin on cpus " + spinner.cpus + " would starve '" + other.name + "' (cpus " + other.cpus + ", " +
                      (other.rt_wait == rpc::runtime::WaitMode::kSpin ? std::string("spinning too")
                                                                     : "priority " + std::to_string(other.rt_priority)) +
                      "): a process sharing a spinning CPU needs a higher priority and must sleep");
    }
  }
  return lf;
}

void resolve_binaries(LaunchFile& launch, const std::string& bin_dir, const std::string& repo_root) {
  for (auto& p : launch.processes) {
    std::vector<std::string> candidates;
    if (!p.exec.empty() && p.exec[0] == '/') {
      candidates.push_back(p.exec);
    } else {
      candidates.push_back(bin_dir + "/" + p.exec);
      candidates.push_back(repo_root + "/" + p.exec);
    }
    p.resolved.clear();
    for (const auto& c : candidates) {
      if (is_executable(c)) {
        p.resolved = c;
        break;
      }
    }
    if (p.resolved.empty()) {
      throw std::runtime_error("process '" + p.name + "': binary '" + p.exec + "' not found (looked in " +
                               candidates.front() + (candidates.size() > 1 ? " and " + candidates[1] : "") +
                               "); build first: ./rpc setup");
    }
  }
}

// A launch that spins (`realtime: {wait: spin}`) owns those CPUs: the supervisor keeps to the
// others, and with it everything it starts without cpus of its own (the logger) and, in process,
// the threads that are not the servo thread (the mirror's sender, the log writer).
void keep_off_spinning_cpus(const LaunchFile& launch) {
  const char* off = std::getenv("RPC_NO_REALTIME");
  if (off != nullptr && std::strcmp(off, "1") == 0) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof(set), &set) != 0) return;
  std::string spun;
  for (const auto& p : launch.processes) {
    if (p.rt_wait != rpc::runtime::WaitMode::kSpin) continue;
    for (int c : parse_cpu_list(p.cpus)) CPU_CLR(c, &set);
    spun += (spun.empty() ? "" : ", ") + p.name + " on cpus " + p.cpus;
  }
  if (spun.empty()) return;
  if (CPU_COUNT(&set) == 0) {
    std::printf("supervisor: %s spin on every CPU this process may use; the other processes share them\n", spun.c_str());
    return;
  }
  if (::sched_setaffinity(0, sizeof(set), &set) != 0) return;
  std::string rest;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &set)) rest += (rest.empty() ? "" : ",") + std::to_string(c);
  }
  std::printf("supervisor: %s spin%s; the supervisor and the processes without cpus keep to cpus %s\n", spun.c_str(),
              spun.find(", ") == std::string::npos ? "s" : "", rest.c_str());
}

}  // namespace rpc::supervisor
