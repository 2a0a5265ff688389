// The pieces of the console below ncurses: message numbering and payloads,
// acknowledgement matching, the key state machine (including the e-stop
// release confirmation) and the rendered view (stale processes, bridge mode,
// CoM/DCM error in cm, acks and refusals).
#include <gtest/gtest.h>

#include "rpc/operator_console/ack.hpp"
#include "rpc/operator_console/command_parser.hpp"
#include "rpc/operator_console/console_state.hpp"
#include "rpc/operator_console/console_view.hpp"
#include "rpc/operator_console/key_input.hpp"
#include "rpc/operator_console/message_factory.hpp"
#include "rpc/sensors_t.hpp"

namespace {

using namespace rpc::operator_console;

Request parsed(const std::string& line) {
  const CommandTable table;
  const GainsLimits limits;
  const ParseResult r = CommandParser(table, limits).parse(line);
  EXPECT_TRUE(r.ok) << line << ": " << r.error;
  return r.request;
}

TEST(MessageFactory, NumbersAndFillsEachChannel) {
  MessageFactory f("console", 100);
  const Outgoing a = f.make(parsed("mpc-vx-up"), 1234);
  EXPECT_EQ(a.channel, Channel::kOperator);
  EXPECT_EQ(a.id, 100);
  EXPECT_EQ(a.op.command_id, 100);
  EXPECT_EQ(a.op.command, "mpc-vx-up");
  EXPECT_EQ(a.op.source, "console");
  EXPECT_EQ(a.op.utime, 1234);
  EXPECT_EQ(a.op.num_values, 3);
  EXPECT_EQ(a.op.values, (std::vector<double>{0.05, 0.0, 0.0}));
  const Outgoing g = f.make(parsed("set com.kd 4 5 6 ramp 2"));
  EXPECT_EQ(g.id, 101);
  EXPECT_EQ(g.gains.request_id, 101);
  EXPECT_EQ(g.gains.task, "com");
  EXPECT_EQ(g.gains.field, "kd");
  EXPECT_EQ(g.gains.num_values, 3);
  EXPECT_EQ(g.gains.values, (std::vector<double>{4, 5, 6}));
  EXPECT_DOUBLE_EQ(g.gains.ramp_time, 2.0);
  const Outgoing e = f.make(parsed("estop"));
  EXPECT_EQ(e.id, 102);
  EXPECT_TRUE(e.estop.engaged);
  EXPECT_EQ(e.estop.source, "console");
  EXPECT_FALSE(f.make(parsed("estop-release")).estop.engaged);
  EXPECT_GT(MessageFactory::first_id_from_clock(), 0);
}

TEST(Ack, MatchesOnlyItsOwnId) {
  MessageFactory f("t", 7);
  const Outgoing op = f.make(parsed("walk-forward"));
  const Outgoing gains = f.make(parsed("set com.kp 1"));
  rpc::controller_status_t s{};
  s.last_operator_id = 6;
  s.last_operator_accepted = true;
  EXPECT_EQ(match_controller_ack(op, s).state, AckState::kPending)
      << "an older id is not this command's ack";
  s.last_operator_id = 7;
  s.last_operator_accepted = false;
  s.last_operator_reason = "not in Balance";
  Ack a = match_controller_ack(op, s);
  EXPECT_EQ(a.state, AckState::kRefused);
  EXPECT_EQ(a.text, "not in Balance");
  EXPECT_EQ(match_controller_ack(gains, s).state, AckState::kPending);
  s.last_gains_request_id = 8;
  s.last_gains_ok = true;
  s.last_gains_reply = "com.kp = 1";
  a = match_controller_ack(gains, s);
  EXPECT_EQ(a.state, AckState::kAccepted);
  EXPECT_EQ(a.text, "com.kp = 1");
  const Outgoing stop = f.make(parsed("estop"));
  const Outgoing release = f.make(parsed("estop-release"));
  EXPECT_EQ(match_bridge_ack(stop, rpc::sensors_t::MODE_NORMAL).state, AckState::kPending);
  EXPECT_EQ(match_bridge_ack(stop, rpc::sensors_t::MODE_ESTOP).state, AckState::kAccepted);
  EXPECT_EQ(match_bridge_ack(release, rpc::sensors_t::MODE_ESTOP).state, AckState::kPending);
  EXPECT_EQ(match_bridge_ack(release, rpc::sensors_t::MODE_DAMPING).state, AckState::kAccepted);
  EXPECT_EQ(match_bridge_ack(op, rpc::sensors_t::MODE_ESTOP).state, AckState::kPending);
}

TEST(KeyInput, KeysCommandLineAndReleaseConfirmation) {
  const CommandTable table;
  KeyInput in(table);
  InputAction a = in.feed('8');
  EXPECT_EQ(a.kind, InputAction::Kind::kSubmit);
  EXPECT_EQ(a.text, "walk-forward");
  a = in.feed(' ');
  EXPECT_EQ(a.text, "estop");
  EXPECT_EQ(in.feed('z').kind, InputAction::Kind::kNotice);
  // Release needs R then y; anything else cancels.
  EXPECT_EQ(in.feed('R').kind, InputAction::Kind::kNone);
  EXPECT_EQ(in.mode(), InputMode::kConfirmRelease);
  EXPECT_NE(in.prompt().find("RELEASE E-STOP?"), std::string::npos);
  a = in.feed('8');
  EXPECT_EQ(a.kind, InputAction::Kind::kNotice) << "a stray key must not release nor walk";
  EXPECT_EQ(in.mode(), InputMode::kKeys);
  in.feed('R');
  a = in.feed('y');
  EXPECT_EQ(a.kind, InputAction::Kind::kSubmit);
  EXPECT_EQ(a.text, "estop-release");
  // Command line: SPACE types, Backspace erases, Enter submits, Esc cancels.
  in.feed(':');
  EXPECT_EQ(in.mode(), InputMode::kCommandLine);
  for (char c : std::string("set com.kpx")) EXPECT_EQ(in.feed(c).kind, InputAction::Kind::kNone);
  in.feed(KeyInput::kBackspace);
  for (char c : std::string(" 40")) in.feed(c);
  EXPECT_EQ(in.prompt(), ":set com.kp 40");
  a = in.feed(KeyInput::kCtrlE);
  EXPECT_EQ(a.text, "estop") << "Ctrl-E is the e-stop on the command line";
  EXPECT_EQ(in.mode(), InputMode::kCommandLine);
  a = in.feed(KeyInput::kEnter);
  EXPECT_EQ(a.kind, InputAction::Kind::kSubmit);
  EXPECT_EQ(a.text, "set com.kp 40");
  EXPECT_EQ(in.mode(), InputMode::kKeys);
  in.feed(':');
  in.feed('x');
  EXPECT_EQ(in.feed(KeyInput::kEscape).kind, InputAction::Kind::kNone);
  EXPECT_EQ(in.mode(), InputMode::kKeys);
  in.feed(':');
  in.feed('q');
  EXPECT_EQ(in.feed(KeyInput::kReturn).kind, InputAction::Kind::kQuit);
}

TEST(ConsoleView, ShowsStaleProcessesBridgeModeErrorsAndAcks) {
  const CommandTable table;
  const ConsoleConfig cfg;
  const ConsoleView view(table, cfg, "udpm://test");
  const KeyInput input(table);
  ConsoleState st;
  const int64_t t0 = 10000000;
  rpc::process_status_t p{};
  p.name = "estimator";
  p.state = rpc::process_status_t::STATE_RUNNING;
  p.loop_rate_hz = 1000.0;
  p.compute_p99_us = 42.5;
  st.on_process_status(p, t0);
  p.name = "planner";
  st.on_process_status(p, t0 - 3000000);  // 3 s old
  rpc::controller_status_t c{};
  c.locomotion_state = "Balance";
  c.manipulation_state = "Hold";
  c.num_feet = 2;
  c.contact = {true, false};
  c.com_des[0] = 0.03;  // 3 cm from com_act
  c.dcm_des[1] = 0.04;  // 4 cm
  c.mpc_velocity_command[0] = 0.25;
  MessageFactory f("console", 50);
  st.on_sent(f.make(parsed("walk-forward")), t0);
  c.last_operator_id = 50;
  c.last_operator_accepted = true;
  c.last_operator_reason = "stepping";
  st.on_controller_status(c, t0);
  st.on_bridge_mode(rpc::sensors_t::MODE_ESTOP, 5000000, t0);
  st.on_refused("set com.kp 9000", "9000 is outside [0, 5000]", t0);
  const Frame fr = view.render(st, input, t0 + 100000, 120);
  const std::string text = fr.text();
  bool planner_stale = false, estimator_stale = false, bridge_alert = false;
  for (const auto& l : fr.lines) {
    EXPECT_LE(l.text.size(), 120u);
    if (l.text.rfind("planner", 0) == 0)
      planner_stale = l.text.find("STALE") != std::string::npos && l.style == Style::kAlert;
    if (l.text.rfind("estimator", 0) == 0)
      estimator_stale = l.text.find("STALE") != std::string::npos;
    if (l.text.rfind("BRIDGE: E-STOP", 0) == 0) bridge_alert = l.style == Style::kAlert;
  }
  EXPECT_TRUE(planner_stale) << text;
  EXPECT_FALSE(estimator_stale) << text;
  EXPECT_TRUE(bridge_alert) << text;
  EXPECT_NE(text.find("locomotion: Balance"), std::string::npos) << text;
  EXPECT_NE(text.find("manipulation: Hold"), std::string::npos);
  EXPECT_NE(text.find("L=ON R=off"), std::string::npos) << text;
  EXPECT_NE(text.find("CoM err   3.00 cm"), std::string::npos) << text;
  EXPECT_NE(text.find("DCM err   4.00 cm"), std::string::npos) << text;
  EXPECT_NE(text.find("vx +0.25"), std::string::npos);
  EXPECT_NE(text.find("#50 OPERATOR walk-forward -> ACCEPTED: stepping"), std::string::npos)
      << text;
  EXPECT_NE(text.find("9000 is outside [0, 5000]"), std::string::npos);
  EXPECT_NE(text.find("[8] walk-forward"), std::string::npos) << "key help comes from the table";
  EXPECT_NE(text.find("[SPACE] estop"), std::string::npos);
  // No ack within ack_timeout is reported as such.
  st.on_sent(f.make(parsed("set com.kp 1")), t0);
  EXPECT_NE(view.render(st, input, t0 + 3000000, 200).text().find("no ack after 2.0 s"),
            std::string::npos);
}

}  // namespace
