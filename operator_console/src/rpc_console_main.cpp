// rpc_console: the interactive operator console (ncurses; any terminal, tmux).
//   ./rpc console [--config config/operator/console.yaml] [--lcm URL] [--name operator_console]
// Shows PROCESS_STATUS of every process, CONTROLLER_STATUS, SENSORS.bridge_mode;
// keys and the ':' command line send OPERATOR / GAINS / ESTOP through the
// shared command table (see docs/operator_console.md). Publishes its own
// PROCESS_STATUS (10 Hz) so the supervisor treats it as a process. Ctrl-C,
// SIGTERM or ":quit" leave cleanly (the terminal is restored).
#include <cstdio>

#include "rpc/controller_status_t.hpp"
#include "rpc/operator_console/command_parser.hpp"
#include "rpc/operator_console/console_state.hpp"
#include "rpc/operator_console/console_view.hpp"
#include "rpc/operator_console/curses_screen.hpp"
#include "rpc/operator_console/key_input.hpp"
#include "rpc/operator_console/outgoing_publisher.hpp"
#include "rpc/bus/lcm_bus.hpp"
#include "rpc/node/status_reporter.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/runtime/log.hpp"
#include "rpc/runtime/process_args.hpp"
#include "rpc/runtime/shutdown.hpp"
#include "rpc/sensors_t.hpp"

namespace {

using namespace rpc::operator_console;
using namespace rpc::runtime;

constexpr int64_t kRedrawPeriodUs = 100000;  // 10 Hz

class ConsoleProcess {
 public:
  ConsoleProcess(const ConsoleConfig& cfg, const ProcessArgs& args)
      : cfg_(cfg),
        table_(cfg_.mpc),
        parser_(table_, cfg_.gains),
        input_(table_),
        bus_(args.lcm_url),
        view_(table_, cfg_, bus_.url()),
        factory_("console", MessageFactory::first_id_from_clock()),
        status_(bus_, args.name, 200),
        signer_(signer_from(args.get("auth-key"))) {
    using rpc::bus::RawMessage;
    rpc::bus::subscribe<rpc::process_status_t>(bus_, "PROCESS_STATUS", [this](const rpc::process_status_t& s, const RawMessage& rx) {
      state_.on_process_status(s, rx.recv_mono_us);
    });
    rpc::bus::subscribe<rpc::controller_status_t>(bus_, "CONTROLLER_STATUS",
                                                  [this](const rpc::controller_status_t& s, const RawMessage& rx) {
                                                    state_.on_controller_status(s, rx.recv_mono_us);
                                                  });
    rpc::bus::subscribe<rpc::sensors_t>(bus_, "SENSORS", [this](const rpc::sensors_t& s, const RawMessage& rx) {
      state_.on_bridge_mode(s.bridge_mode, s.utime, rx.recv_mono_us);
    });
  }

  int run() {
    CursesScreen screen;
    status_.set_state(ProcessState::kRunning);
    status_.publish();
    int64_t next_draw_us = 0;
    bool quit = false;
    while (!shutdown_requested() && !quit) {
      bus_.handle(20000);
      status_.stats().tick_begin();
      bool dirty = false;
      for (int key = screen.read_key(); key >= 0 && !quit; key = screen.read_key()) {
        quit = handle(input_.feed(key));
        dirty = true;
      }
      const int64_t now = mono_us();
      if (dirty || now >= next_draw_us) {
        screen.draw(view_.render(state_, input_, now, screen.cols()));
        next_draw_us = now + kRedrawPeriodUs;
      }
      status_.stats().tick_end();
      status_.maybe_publish(mono_us());
    }
    status_.set_state(ProcessState::kStopping);
    status_.publish();
    return 0;
  }

 private:
  /// Returns true when the console should quit.
  bool handle(const InputAction& a) {
    switch (a.kind) {
      case InputAction::Kind::kQuit:
        return true;
      case InputAction::Kind::kNotice:
        state_.on_notice(a.text, mono_us());
        break;
      case InputAction::Kind::kSubmit:
        submit(a.text);
        break;
      case InputAction::Kind::kNone:
        break;
    }
    return false;
  }

  void submit(const std::string& line) {
    const ParseResult r = parser_.parse(line);
    if (!r.ok) {
      state_.on_refused(line, r.error, mono_us());
      status_.stats().add_rejected(1);
      return;
    }
    const Outgoing out = factory_.make(r.request, state_.robot_utime());
    publish_outgoing(bus_, out, signer_.get());
    state_.on_sent(out, mono_us());
  }

  const ConsoleConfig cfg_;
  const CommandTable table_;
  const CommandParser parser_;
  KeyInput input_;
  rpc::bus::LcmBus bus_;
  ConsoleView view_;
  MessageFactory factory_;
  ConsoleState state_;
  rpc::node::StatusReporter status_;
  std::unique_ptr<rpc::auth::Signer> signer_;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    const ProcessArgs args = parse_process_args(argc, argv, "operator_console");
    set_log_name(args.name.c_str());
    if (args.help) {
      std::fprintf(
          stderr,
          "usage: rpc_console [--config config/operator/console.yaml] [--lcm URL] [--name NAME]\n");
      return 0;
    }
    install_shutdown_handlers();
    const ConsoleConfig cfg =
        load_console_config(args.config.empty() ? default_console_config_path() : args.config);
    ConsoleProcess p(cfg, args);
    return p.run();
  } catch (const std::exception& e) {
    log_error("%s", e.what());
    return 1;
  }
}
