#include "rpc/operator_console/console_view.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "rpc/sensors_t.hpp"

namespace rpc::operator_console {
namespace {

std::string printf_str(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string printf_str(const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof(buf), fmt, ap);
  va_end(ap);
  return buf;
}

const char* state_name(int8_t s) {
  switch (s) {
    case rpc::process_status_t::STATE_STARTING:
      return "STARTING";
    case rpc::process_status_t::STATE_RUNNING:
      return "RUNNING";
    case rpc::process_status_t::STATE_DEGRADED:
      return "DEGRADED";
    case rpc::process_status_t::STATE_FAULT:
      return "FAULT";
    case rpc::process_status_t::STATE_STOPPING:
      return "STOPPING";
  }
  return "?";
}

double error_cm(const double des[3], const double act[3]) {
  const double dx = des[0] - act[0], dy = des[1] - act[1], dz = des[2] - act[2];
  return 100.0 * std::sqrt(dx * dx + dy * dy + dz * dz);
}

std::string error_line(const char* what, const double des[3], const double act[3]) {
  return printf_str("%s err %6.2f cm  (des-act %+.3f %+.3f %+.3f m)", what, error_cm(des, act),
                    des[0] - act[0], des[1] - act[1], des[2] - act[2]);
}

std::string contact_text(const rpc::controller_status_t& c) {
  std::string out = "contact:";
  for (int i = 0; i < c.num_feet && i < static_cast<int>(c.contact.size()); ++i) {
    const std::string foot = c.num_feet == 2 ? (i == 0 ? "L" : "R") : std::to_string(i);
    out += " " + foot + (c.contact[i] ? "=ON" : "=off");
  }
  if (c.num_feet == 0) out += " (no feet)";
  return out;
}

}  // namespace

ConsoleView::ConsoleView(const CommandTable& table, const ConsoleConfig& config,
                         std::string lcm_url)
    : table_(table), config_(config), lcm_url_(std::move(lcm_url)) {}

Frame ConsoleView::render(const ConsoleState& s, const KeyInput& input, int64_t now_us,
                          int width) const {
  Frame f;
  title(f, s, now_us);
  processes(f, s, now_us);
  controller(f, s, now_us);
  sent(f, s, now_us);
  events(f, s);
  help(f, width);
  const std::string prompt = input.prompt();
  if (input.mode() == InputMode::kConfirmRelease) {
    f.add(prompt, Style::kAlert);
  } else {
    f.add(prompt.empty() ? "(':' command line, SPACE e-stop)" : prompt,
          prompt.empty() ? Style::kDim : Style::kTitle);
  }
  for (auto& l : f.lines) {
    if (width > 0 && static_cast<int>(l.text.size()) > width)
      l.text.resize(static_cast<std::size_t>(width));
  }
  return f;
}

void ConsoleView::title(Frame& f, const ConsoleState& s, int64_t now_us) const {
  f.add("RPC operator console   lcm " + lcm_url_, Style::kTitle);
  if (!s.has_bridge()) {
    f.add("BRIDGE: no SENSORS yet", Style::kDim);
    return;
  }
  const double age = (now_us - s.bridge_recv_us()) * 1e-6;
  const int8_t m = s.bridge_mode();
  Style st = Style::kGood;
  if (m == rpc::sensors_t::MODE_DAMPING || m == rpc::sensors_t::MODE_FIXTURE || m == rpc::sensors_t::MODE_HOLD) {
    st = Style::kWarn;
  }
  if (m == rpc::sensors_t::MODE_ESTOP || m == rpc::sensors_t::MODE_FAULT) st = Style::kAlert;
  std::string line =
      "BRIDGE: " + bridge_mode_name(m) + printf_str("   robot t = %.3f s", s.robot_utime() * 1e-6);
  if (age > config_.stale_after_s) {
    line += printf_str("   (SENSORS STALE, %.1f s old)", age);
    st = Style::kAlert;
  }
  if (m == rpc::sensors_t::MODE_ESTOP) line += "   *** E-STOP ENGAGED: R then y releases ***";
  f.add(line, st);
}

void ConsoleView::processes(Frame& f, const ConsoleState& s, int64_t now_us) const {
  f.add(printf_str("%-20s %-9s %9s %9s %8s %13s %7s  %s", "PROCESS", "STATE", "rate Hz", "p99 us",
                   "misses", "drop/rej", "age s", "last error"),
        Style::kTitle);
  if (s.processes().empty()) f.add("  (no PROCESS_STATUS yet)", Style::kDim);
  for (const auto& [name, e] : s.processes()) {
    const auto& p = e.status;
    const double age = (now_us - e.recv_us) * 1e-6;
    const bool stale = age > config_.stale_after_s;
    std::string line = printf_str(
        "%-20s %-9s %9.1f %9.1f %8lld %6lld/%-6lld %7.1f  %s", name.c_str(),
        stale ? "STALE" : state_name(p.state), p.loop_rate_hz, p.compute_p99_us,
        static_cast<long long>(p.deadline_misses), static_cast<long long>(p.messages_dropped),
        static_cast<long long>(p.messages_rejected), age, p.last_error.c_str());
    Style st = Style::kNormal;
    if (p.state == rpc::process_status_t::STATE_DEGRADED) st = Style::kWarn;
    if (stale || p.state == rpc::process_status_t::STATE_FAULT) st = Style::kAlert;
    f.add(line, st);
  }
}

void ConsoleView::controller(Frame& f, const ConsoleState& s, int64_t now_us) const {
  if (!s.has_controller()) {
    f.add("CONTROLLER: no CONTROLLER_STATUS yet", Style::kDim);
    return;
  }
  const auto& c = s.controller();
  const double age = (now_us - s.controller_recv_us()) * 1e-6;
  f.add(printf_str("CONTROLLER  locomotion: %s   manipulation: %s   wbc: %s   qp: status %d, %.0f "
                   "us, %d failures%s",
                   c.locomotion_state.c_str(), c.manipulation_state.c_str(), c.wbc.c_str(),
                   c.qp_status, c.qp_solve_us, c.qp_failures,
                   age > config_.stale_after_s ? "   (STALE)" : ""),
        age > config_.stale_after_s ? Style::kAlert : Style::kTitle);
  f.add("  " + contact_text(c));
  f.add(printf_str("  MPC cmd: vx %+.2f m/s  vy %+.2f m/s  yaw %+.2f rad/s   measured: vx %+.2f  vy %+.2f  "
                   "yaw %+.2f",
                   c.mpc_velocity_command[0], c.mpc_velocity_command[1],
                   c.mpc_velocity_command[2], c.mpc_velocity_measured[0],
                   c.mpc_velocity_measured[1], c.mpc_velocity_measured[2]));
  f.add("  " + error_line("CoM", c.com_des, c.com_act) + "   " +
        error_line("DCM", c.dcm_des, c.dcm_act));
  f.add(
      printf_str("  controller: operator #%d %s %s%s%s", c.last_operator_id,
                 c.last_operator_command.c_str(), c.last_operator_accepted ? "accepted" : "REFUSED",
                 c.last_operator_reason.empty() ? "" : ": ", c.last_operator_reason.c_str()),
      c.last_operator_accepted || c.last_operator_id == 0 ? Style::kNormal : Style::kWarn);
  f.add(printf_str("  controller: gains #%d %s%s%s", c.last_gains_request_id,
                   c.last_gains_ok ? "ok" : "FAILED", c.last_gains_reply.empty() ? "" : ": ",
                   c.last_gains_reply.c_str()),
        c.last_gains_ok || c.last_gains_request_id == 0 ? Style::kNormal : Style::kWarn);
}

std::string ConsoleView::sent_line(const char* label, const SentEntry& e, int64_t now_us,
                                   Style* style) const {
  *style = Style::kNormal;
  if (!e.valid) return printf_str("%s (none)", label);
  std::string ack;
  switch (e.ack.state) {
    case AckState::kAccepted:
      ack = "ACCEPTED";
      *style = Style::kGood;
      break;
    case AckState::kRefused:
      ack = "REFUSED";
      *style = Style::kAlert;
      break;
    case AckState::kPending:
      if ((now_us - e.sent_us) * 1e-6 > config_.ack_timeout_s) {
        ack = printf_str("no ack after %.1f s", config_.ack_timeout_s);
        *style = Style::kWarn;
      } else {
        ack = "waiting for ack";
      }
      break;
  }
  if (!e.ack.text.empty()) ack += ": " + e.ack.text;
  return printf_str("%s #%d %s %s -> %s", label, e.sent.id, channel_name(e.sent.channel),
                    e.sent.text.c_str(), ack.c_str());
}

void ConsoleView::sent(Frame& f, const ConsoleState& s, int64_t now_us) const {
  Style st = Style::kNormal;
  std::string line = sent_line("SENT command", s.last_command(), now_us, &st);
  f.add(line, st);
  line = sent_line("SENT gains  ", s.last_gains(), now_us, &st);
  f.add(line, st);
  if (!s.last_refusal().empty()) f.add("LAST REFUSED " + s.last_refusal(), Style::kAlert);
}

void ConsoleView::events(Frame& f, const ConsoleState& s) const {
  f.add("EVENTS (newest first)", Style::kTitle);
  for (const auto& e : s.events())
    f.add("  " + e, e.rfind("REFUSED", 0) == 0 ? Style::kAlert : Style::kNormal);
}

void ConsoleView::help(Frame& f, int width) const {
  f.add("KEYS", Style::kTitle);
  for (const auto& group : table_.groups()) {
    std::string line = printf_str("  %-10s", group.c_str());
    for (const auto& c : table_.all()) {
      if (c.group != group || c.key == 0) continue;
      const std::string item = " [" + c.key_label + "] " + c.name;
      if (width > 0 && line.size() + item.size() > static_cast<std::size_t>(width)) {
        f.add(line);
        line = std::string(12, ' ');
      }
      line += item;
    }
    f.add(line);
  }
  f.add(
      "  [:] command line: set <task>.<kp|kd|weight> <v...> [ramp <s>] | <command name> | quit   "
      "[Esc] cancel");
  f.add("      hand <frame> <world|torso> <x y z> [<roll pitch yaw>] [<duration s>]   mpc|walk-velocity <vx vy yaw_rate>   posture <name>");
  f.add("  [Ctrl-E] e-stop from any mode (also on the command line)   [Ctrl-C] or :quit exits");
}

}  // namespace rpc::operator_console
