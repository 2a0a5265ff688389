// rpc_send: the non-interactive operator console (scripts, tests).
//   ./rpc send [--lcm URL] [--config FILE] [--source NAME] [--wait-ack] [--timeout S] <command ...>
// (options may come anywhere; a word starting with "--" is always an option)
//   ./rpc send walk-forward
//   ./rpc send set com.kp 40 40 40 ramp 0.5
//   ./rpc send estop | estop-release
//   ./rpc send --list                 the command table
// Same table and parser as the console (rpc_operator). A refused line is
// printed with its reason and nothing is published.
// --wait-ack: waits up to --timeout seconds (default config ack_timeout) for
// CONTROLLER_STATUS acknowledging this command_id / request_id (ESTOP: for
// SENSORS.bridge_mode to follow) and prints it.
// Exit: 0 sent (and accepted), 1 refused by the controller, 2 usage or refused
// locally, 3 no acknowledgement in time.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "rpc/controller_status_t.hpp"
#include "rpc/operator_console/ack.hpp"
#include "rpc/operator_console/command_parser.hpp"
#include "rpc/operator_console/outgoing_publisher.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/bus/lcm_bus.hpp"
#include "rpc/bus/typed.hpp"
#include "rpc/sensors_t.hpp"

namespace {

using namespace rpc::operator_console;
using rpc::bus::LcmBus;

struct SendArgs {
  std::string lcm_url;
  std::string config = default_console_config_path();
  std::string source = "rpc_send";
  std::string auth_key;
  bool wait_ack = false;
  double timeout_s = -1.0;
  bool list = false;
  bool help = false;
  std::vector<std::string> words;
};

SendArgs parse_send_args(int argc, char** argv) {
  SendArgs a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    auto value = [&]() -> std::string {
      if (!has_value) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--lcm") {
      a.lcm_url = value();
    } else if (arg == "--config") {
      a.config = value();
    } else if (arg == "--source") {
      a.source = value();
    } else if (arg == "--auth-key") {
      a.auth_key = value();
    } else if (arg == "--timeout") {
      const std::string v = value();
      char* end = nullptr;
      a.timeout_s = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(a.timeout_s > 0.0))
        throw std::invalid_argument("--timeout: expected seconds > 0, got '" + v + "'");
    } else if (arg == "--wait-ack") {
      a.wait_ack = true;
    } else if (arg == "--list") {
      a.list = true;
    } else if (arg == "--help" || arg == "-h") {
      a.help = true;
    } else if (arg.rfind("--", 0) == 0) {
      throw std::invalid_argument("unknown option " + arg);
    } else {
      a.words.push_back(arg);
    }
  }
  return a;
}

void print_table(const CommandTable& table) {
  std::printf("%-16s %-6s %-9s %s\n", "command", "key", "channel", "help");
  for (const auto& c : table.all()) {
    std::printf("%-16s %-6s %-9s %s\n", c.name.c_str(), c.key_label.c_str(),
                channel_name(c.channel), c.help.c_str());
  }
  std::printf("%-16s %-6s %-9s %s\n", "set", ":", "GAINS",
              "set <task>.<kp|kd|weight> <v1> [v2 ...] [ramp <seconds>]");
  std::printf("%-16s %-6s %-9s %s\n", "hand", ":", "TELEOP",
              "hand <frame> <world|torso> <x> <y> <z> [<roll> <pitch> <yaw>] [<duration>] (0: immediate)");
  std::printf("%-16s %-6s %-9s %s\n", "mpc-velocity", ":", "OPERATOR", "mpc-velocity <vx> <vy> <yaw_rate> (m/s, rad/s)");
  std::printf("%-16s %-6s %-9s %s\n", "walk-velocity", ":", "OPERATOR", "walk-velocity <vx> <vy> <yaw_rate> (m/s, rad/s)");
}

// Waits until `ack` (updated by the subscriptions) leaves pending; returns the exit code.
int wait_for_ack(LcmBus& node, const Outgoing& out, const Ack& ack, double timeout_s) {
  const int64_t deadline = rpc::runtime::mono_us() + static_cast<int64_t>(timeout_s * 1e6);
  while (ack.state == AckState::kPending && rpc::runtime::mono_us() < deadline)
    node.handle(20000);
  if (ack.state == AckState::kPending) {
    std::fprintf(stderr, "rpc_send: no acknowledgement of #%d (%s) within %.1f s\n", out.id,
                 out.channel == Channel::kEstop ? "SENSORS.bridge_mode" : "CONTROLLER_STATUS",
                 timeout_s);
    return 3;
  }
  const bool ok = ack.state == AckState::kAccepted;
  std::printf("ack #%d %s: %s%s%s\n", out.id, out.text.c_str(), ok ? "ACCEPTED" : "REFUSED",
              ack.text.empty() ? "" : ": ", ack.text.c_str());
  return ok ? 0 : 1;
}

int run(const SendArgs& args) {
  const ConsoleConfig cfg = load_console_config(args.config);
  const CommandTable table(cfg.mpc);
  if (args.list) {
    print_table(table);
    return 0;
  }
  const CommandParser parser(table, cfg.gains);
  const ParseResult parsed = parser.parse_args(args.words);
  if (!parsed.ok) {
    std::fprintf(stderr, "rpc_send: refused: %s (nothing sent)\n", parsed.error.c_str());
    return 2;
  }
  LcmBus node(args.lcm_url);
  MessageFactory factory(args.source, MessageFactory::first_id_from_clock());
  const Outgoing out = factory.make(parsed.request);
  // Subscribe before publishing so the acknowledgement cannot be missed.
  Ack ack;
  if (args.wait_ack && out.channel == Channel::kEstop) {
    rpc::bus::subscribe<rpc::sensors_t>(node, "SENSORS", [&](const rpc::sensors_t& s) {
      if (ack.state == AckState::kPending) ack = match_bridge_ack(out, s.bridge_mode);
    });
  } else if (args.wait_ack) {
    rpc::bus::subscribe<rpc::controller_status_t>(node, "CONTROLLER_STATUS",
                                             [&](const rpc::controller_status_t& s) {
                                               if (ack.state == AckState::kPending)
                                                 ack = match_controller_ack(out, s);
                                             });
  }
  const auto signer = signer_from(args.auth_key);
  publish_outgoing(node, out, signer.get());
  std::printf("sent #%d %s %s\n", out.id, channel_name(out.channel), out.text.c_str());
  std::fflush(stdout);
  if (!args.wait_ack) return 0;
  return wait_for_ack(node, out, ack, args.timeout_s > 0.0 ? args.timeout_s : cfg.ack_timeout_s);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const SendArgs args = parse_send_args(argc, argv);
    if (args.help || (args.words.empty() && !args.list)) {
      std::fprintf(stderr,
                   "usage: rpc_send [--lcm URL] [--config FILE] [--source NAME] [--wait-ack] "
                   "[--timeout S] <command ...>\n"
                   "       rpc_send --list      (the command table)\n");
      return args.help ? 0 : 2;
    }
    return run(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rpc_send: %s\n", e.what());
    return 2;
  }
}
