// The command table (the paper's set, unique names and keys, payloads), the
// console config (defaults, file errors naming the key) and the command-line
// parser: every accepted form and every refusal class.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "rpc/operator_console/command_parser.hpp"
#include "rpc/operator_console/command_table.hpp"
#include "rpc/operator_console/console_config.hpp"
#include "rpc/operator_console/message_factory.hpp"

namespace {

using namespace rpc::operator_console;

TEST(CommandTable, HasThePapersCommandSetOnUniqueKeys) {
  const CommandTable t;
  const std::vector<std::string> expected = {
      "sway",       "walk-forward", "walk-backward", "strafe-left",   "strafe-right",
      "turn-left",  "turn-right",   "step-in-place", "balance",       "mpc-start",
      "mpc-stop",   "mpc-vx-up",    "mpc-vx-down",   "mpc-vy-up",     "mpc-vy-down",
      "mpc-yaw-up", "mpc-yaw-down", "gripper-open",  "gripper-close", "release-fixture",
      "estop",      "estop-release", "walk-vx-up",   "walk-vx-down",  "walk-vy-up",   "walk-vy-down",
      "walk-yaw-up", "walk-yaw-down", "walk-stop"};
  for (const auto& name : expected) {
    const CommandSpec* c = t.find(name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_NE(c->key, 0) << name << " needs a key";
    EXPECT_FALSE(c->help.empty()) << name;
    EXPECT_EQ(t.find_key(c->key), c) << name;
  }
  EXPECT_EQ(t.all().size(), expected.size());
  std::set<int> keys;
  for (const auto& c : t.all())
    EXPECT_TRUE(keys.insert(c.key).second) << "duplicate key for " << c.name;
  EXPECT_EQ(t.find("fly"), nullptr);
  EXPECT_EQ(t.find_key(0), nullptr);
  EXPECT_EQ(t.find_key('z'), nullptr);
}

TEST(CommandTable, PayloadsAndChannels) {
  MpcSteps steps;
  steps.vx = 0.1;
  steps.vy = 0.2;
  steps.yaw_rate = 0.3;
  const CommandTable t(steps);
  EXPECT_EQ(t.find("walk-forward")->channel, Channel::kOperator);
  EXPECT_TRUE(t.find("walk-forward")->values.empty());
  EXPECT_EQ(t.find("mpc-vx-up")->values, (std::vector<double>{0.1, 0.0, 0.0}));
  EXPECT_EQ(t.find("mpc-vx-down")->values, (std::vector<double>{-0.1, 0.0, 0.0}));
  EXPECT_EQ(t.find("mpc-vy-up")->values, (std::vector<double>{0.0, 0.2, 0.0}));
  EXPECT_EQ(t.find("mpc-yaw-down")->values, (std::vector<double>{0.0, 0.0, -0.3}));
  const CommandSpec* e = t.find("estop");
  EXPECT_EQ(e->channel, Channel::kEstop);
  EXPECT_TRUE(e->estop_engaged);
  EXPECT_EQ(e->key, ' ');
  EXPECT_FALSE(e->needs_confirmation);
  const CommandSpec* r = t.find("estop-release");
  EXPECT_EQ(r->channel, Channel::kEstop);
  EXPECT_FALSE(r->estop_engaged);
  EXPECT_TRUE(r->needs_confirmation);
  EXPECT_STREQ(channel_name(Channel::kGains), "GAINS");
  EXPECT_STREQ(channel_name(Channel::kOperator), "OPERATOR");
  EXPECT_STREQ(channel_name(Channel::kEstop), "ESTOP");
}

TEST(ConsoleConfig, RepoFileLoadsAndErrorsNameTheKey) {
  const ConsoleConfig c = load_console_config(default_console_config_path());
  EXPECT_EQ(c.gains.kp.max, 5000.0);
  EXPECT_EQ(c.gains.kd.max, 500.0);
  EXPECT_EQ(c.gains.weight.max, 1e4);
  EXPECT_EQ(c.gains.max_values, 6);
  EXPECT_DOUBLE_EQ(c.stale_after_s, 1.0);
  using rpc::config::Config;
  auto error_of = [](const std::string& yaml) {
    try {
      console_config_from(Config::from_string(yaml, "c.yaml"));
    } catch (const rpc::config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("gains: {kp: {min: 10, max: 1}}").find("c.yaml: gains.kp"), std::string::npos)
      << error_of("gains: {kp: {min: 10, max: 1}}");
  EXPECT_NE(error_of("gainz: {}").find("gainz"), std::string::npos);
  EXPECT_NE(error_of("gains: {max_values: 0}").find("gains.max_values"), std::string::npos);
  EXPECT_NE(error_of("mpc_step: {vx: -1}").find("mpc_step.vx"), std::string::npos);
  EXPECT_NE(error_of("stale_after: abc").find("stale_after"), std::string::npos);
}

class Parser : public ::testing::Test {
 protected:
  Parser() : parser_(table_, limits_) {}
  ParseResult parse(const std::string& line) { return parser_.parse(line); }
  /// The refusal reason, or "accepted".
  std::string why(const std::string& line) {
    const ParseResult r = parse(line);
    return r.ok ? "accepted" : r.error;
  }
  CommandTable table_;
  GainsLimits limits_;
  CommandParser parser_;
};

TEST_F(Parser, TableCommands) {
  const ParseResult r = parse("  walk-forward  ");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.request.channel, Channel::kOperator);
  EXPECT_EQ(r.request.command, "walk-forward");
  EXPECT_EQ(r.request.describe(), "walk-forward");
  const ParseResult e = parse("estop");
  ASSERT_TRUE(e.ok);
  EXPECT_EQ(e.request.channel, Channel::kEstop);
  EXPECT_TRUE(e.request.estop_engaged);
  const ParseResult rel = parse("estop-release");
  ASSERT_TRUE(rel.ok);
  EXPECT_FALSE(rel.request.estop_engaged);
  EXPECT_TRUE(rel.request.needs_confirmation);
  const ParseResult v = parse("mpc-vy-down");
  ASSERT_TRUE(v.ok);
  EXPECT_EQ(v.request.values, (std::vector<double>{0.0, -0.05, 0.0}));
}

TEST_F(Parser, GainLines) {
  ParseResult r = parse("set com.kp 40 40 40");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.request.channel, Channel::kGains);
  EXPECT_EQ(r.request.task, "com");
  EXPECT_EQ(r.request.field, "kp");
  EXPECT_EQ(r.request.values, (std::vector<double>{40, 40, 40}));
  EXPECT_EQ(r.request.ramp_time_s, 0.0);
  EXPECT_EQ(r.request.describe(), "set com.kp 40 40 40");
  r = parse("set torso_ori.kd 1.5e1 ramp 0.5");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.request.task, "torso_ori");
  EXPECT_EQ(r.request.values, (std::vector<double>{15.0}));
  EXPECT_DOUBLE_EQ(r.request.ramp_time_s, 0.5);
  EXPECT_EQ(r.request.describe(), "set torso_ori.kd 15 ramp 0.5");
  EXPECT_EQ(why("set l_foot.weight 0 10000"), "accepted");
  EXPECT_EQ(why("set com.kp 5000 0"), "accepted") << "bounds are inclusive";
  // The script form passes argv words; they are tokenized the same way.
  r = parser_.parse_args({"set", "com.kp", "40", "40"});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.request.values.size(), 2u);
}

TEST_F(Parser, RefusesEveryMalformedLineWithItsReason) {
  EXPECT_EQ(why(""), "empty command");
  EXPECT_EQ(why("   "), "empty command");
  EXPECT_NE(why("fly").find("unknown command 'fly'"), std::string::npos);
  EXPECT_NE(why("walk-forward 3").find("takes no arguments"), std::string::npos);
  EXPECT_NE(why("set").find("missing target"), std::string::npos);
  EXPECT_NE(why("set com 40").find("'com' is not <task>.<kp|kd|weight>"), std::string::npos);
  EXPECT_NE(why("set .kp 40").find("empty task name"), std::string::npos);
  EXPECT_NE(why("set co-m.kp 40").find("task name 'co-m' must be"), std::string::npos);
  EXPECT_NE(why("set com.kx 40").find("unknown field 'kx'"), std::string::npos);
  EXPECT_NE(why("set com.kp").find("no values"), std::string::npos);
  EXPECT_NE(why("set com.kp ramp 1").find("no values"), std::string::npos);
  EXPECT_NE(why("set com.kp 40 abc").find("'abc' is not a number"), std::string::npos);
  EXPECT_NE(why("set com.kp 40x").find("'40x' is not a number"), std::string::npos);
  EXPECT_NE(why("set com.kp nan").find("'nan' is not a finite number"), std::string::npos);
  EXPECT_NE(why("set com.kp inf").find("not a finite number"), std::string::npos);
  EXPECT_NE(why("set com.kp 6000").find("6000 is outside [0, 5000]"), std::string::npos);
  EXPECT_NE(why("set com.kp -1").find("-1 is outside [0, 5000]"), std::string::npos);
  EXPECT_NE(why("set com.kd 501").find("outside [0, 500]"), std::string::npos);
  EXPECT_NE(why("set com.weight 20000").find("outside [0, 10000]"), std::string::npos);
  EXPECT_NE(why("set com.kp 1 2 3 4 5 6 7").find("7 values, at most 6"), std::string::npos);
  EXPECT_NE(why("set com.kp 40 ramp").find("ramp needs <seconds>"), std::string::npos);
  EXPECT_NE(why("set com.kp 40 ramp soon").find("ramp 'soon' is not a number"), std::string::npos);
  EXPECT_NE(why("set com.kp 40 ramp -1").find("outside [0, 10]"), std::string::npos);
  EXPECT_NE(why("set com.kp 40 ramp 11").find("outside [0, 10]"), std::string::npos);
  EXPECT_NE(why("set com.kp 40 ramp 1 40").find("unexpected '40' after ramp"), std::string::npos);
}

TEST_F(Parser, ConfiguredTaskListAndBoundsApply) {
  GainsLimits limits;
  limits.tasks = {"com", "torso_ori"};
  limits.kp = {10.0, 20.0};
  limits.max_values = 2;
  const CommandParser p(table_, limits);
  EXPECT_TRUE(p.parse("set com.kp 15").ok);
  const ParseResult r = p.parse("set hand.kp 15");
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("unknown task 'hand' (configured: com, torso_ori)"), std::string::npos)
      << r.error;
  EXPECT_NE(p.parse("set com.kp 9").error.find("outside [10, 20]"), std::string::npos);
  EXPECT_NE(p.parse("set com.kp 15 15 15").error.find("at most 2"), std::string::npos);
}

}  // namespace

// Hand targets (TELEOP) and the absolute MPC velocity: parsed, refused with reasons, and the
// factory's message carries them (the orientation as a unit quaternion from roll-pitch-yaw).
TEST_F(Parser, HandAndMpcVelocityLines) {
  ParseResult r = parse("hand r_hand_contact torso 0.3 -0.2 0.1");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.request.channel, Channel::kTeleop);
  EXPECT_EQ(r.request.frame, "r_hand_contact");
  EXPECT_EQ(r.request.reference, "torso");
  EXPECT_FALSE(r.request.has_rpy);
  EXPECT_LT(r.request.duration_s, 0.0) << "absent: the controller's default";
  EXPECT_EQ(r.request.describe(), "hand r_hand_contact torso 0.3 -0.2 0.1");
  r = parse("hand ee world 0.5 0 0.4 0 1.5707963267948966 0 2");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.request.has_rpy);
  EXPECT_DOUBLE_EQ(r.request.duration_s, 2.0);
  MessageFactory f("test", 7);
  const Outgoing o = f.make(r.request);
  EXPECT_EQ(o.channel, Channel::kTeleop);
  EXPECT_EQ(o.teleop.seq, 7);
  EXPECT_EQ(o.teleop.frame, "ee");
  EXPECT_EQ(o.teleop.reference, "world");
  EXPECT_DOUBLE_EQ(o.teleop.target.pos[0], 0.5);
  // pitch pi/2 about y: (cos pi/4, 0, sin pi/4, 0)
  EXPECT_NEAR(o.teleop.target.quat[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(o.teleop.target.quat[1], 0.0, 1e-12);
  EXPECT_NEAR(o.teleop.target.quat[2], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(o.teleop.target.quat[3], 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(o.teleop.duration, 2.0);
  EXPECT_LT(o.teleop.gripper, 0.0) << "gripper unchanged";
  const Outgoing keep = f.make(parse("hand ee world 0.5 0 0.4 0").request);
  EXPECT_DOUBLE_EQ(keep.teleop.duration, 0.0) << "0: immediate";
  for (double c : keep.teleop.target.quat) EXPECT_EQ(c, 0.0) << "no angles: keep the orientation";
  EXPECT_NE(why("hand").find("usage"), std::string::npos);
  EXPECT_NE(why("hand ee base 0 0 0").find("reference 'base' must be world or torso"), std::string::npos);
  EXPECT_NE(why("hand ee world 0 0").find("usage"), std::string::npos);
  EXPECT_NE(why("hand ee world 0 0 0 1 2").find("5 numbers"), std::string::npos);
  EXPECT_NE(why("hand ee world 0 0 nan").find("not a finite number"), std::string::npos);
  EXPECT_NE(why("hand ee world 0 0 0 -1").find("outside [0, 60]"), std::string::npos);
  r = parse("posture arms_out");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.request.channel, Channel::kOperator);
  EXPECT_EQ(r.request.command, "posture-arms_out");
  EXPECT_TRUE(r.request.values.empty());
  EXPECT_NE(why("posture").find("usage: posture <name>"), std::string::npos);
  EXPECT_NE(why("posture arms out").find("usage"), std::string::npos);
  EXPECT_NE(why("posture arms-out").find("letters, digits or _"), std::string::npos);
  r = parse("mpc-velocity 0.5 0 -0.2");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.request.channel, Channel::kOperator);
  EXPECT_EQ(r.request.command, "mpc-velocity");
  EXPECT_EQ(r.request.values, (std::vector<double>{0.5, 0.0, -0.2}));
  EXPECT_EQ(r.request.describe(), "mpc-velocity 0.5 0 -0.2");
  EXPECT_NE(why("mpc-velocity 0.5").find("3 numbers"), std::string::npos);
  EXPECT_NE(why("mpc-velocity a b c").find("not a finite number"), std::string::npos);
  r = parse("walk-velocity 0.2 0 0.1");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.request.command, "walk-velocity");
  EXPECT_EQ(r.request.values, (std::vector<double>{0.2, 0.0, 0.1}));
  EXPECT_EQ(r.request.describe(), "walk-velocity 0.2 0 0.1");
  EXPECT_NE(why("walk-velocity 0.2 0").find("walk-velocity: 3 numbers"), std::string::npos);
  r = parse("walk-stop");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.request.command, "walk-stop");
}
