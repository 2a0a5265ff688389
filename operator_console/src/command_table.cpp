#include "rpc/operator_console/command_table.hpp"

#include <stdexcept>

namespace rpc::operator_console {
namespace {

CommandSpec op(const char* name, char key, const char* help, const char* group,
               std::vector<double> values = {}) {
  CommandSpec s;
  s.name = name;
  s.key = key;
  s.key_label = std::string(1, key);
  s.help = help;
  s.group = group;
  s.channel = Channel::kOperator;
  s.values = std::move(values);
  return s;
}

CommandSpec estop(const char* name, int key, const char* label, const char* help, bool engaged) {
  CommandSpec s;
  s.name = name;
  s.key = key;
  s.key_label = label;
  s.help = help;
  s.group = "safety";
  s.channel = Channel::kEstop;
  s.estop_engaged = engaged;
  s.needs_confirmation = !engaged;
  return s;
}

}  // namespace

const char* channel_name(Channel c) {
  switch (c) {
    case Channel::kOperator:
      return "OPERATOR";
    case Channel::kEstop:
      return "ESTOP";
    case Channel::kGains:
      return "GAINS";
    case Channel::kTeleop:
      return "TELEOP";
  }
  return "?";
}

CommandTable::CommandTable(const MpcSteps& m) {
  // Locomotion (DCM) on the number keys, laid out like a numeric keypad.
  add(op("sway", '1', "sway the CoM in double support", "locomotion"));
  add(op("balance", '2', "back to balance (stop stepping / swaying)", "locomotion"));
  add(op("walk-backward", '3', "DCM walk backward", "locomotion"));
  add(op("strafe-left", '4', "DCM side steps to the left", "locomotion"));
  add(op("step-in-place", '5', "DCM step in place", "locomotion"));
  add(op("strafe-right", '6', "DCM side steps to the right", "locomotion"));
  add(op("turn-left", '7', "DCM turn left in place", "locomotion"));
  add(op("walk-forward", '8', "DCM walk forward", "locomotion"));
  add(op("turn-right", '9', "DCM turn right in place", "locomotion"));
  // MPC walking: start/stop, velocity command increments.
  add(op("mpc-start", 'm', "start MPC walking", "mpc"));
  add(op("mpc-stop", 'n', "stop MPC walking (back to balance)", "mpc"));
  add(op("mpc-vx-up", 'w', "MPC forward velocity +", "mpc", {m.vx, 0.0, 0.0}));
  add(op("mpc-vx-down", 's', "MPC forward velocity -", "mpc", {-m.vx, 0.0, 0.0}));
  add(op("mpc-vy-up", 'a', "MPC lateral velocity + (left)", "mpc", {0.0, m.vy, 0.0}));
  add(op("mpc-vy-down", 'd', "MPC lateral velocity - (right)", "mpc", {0.0, -m.vy, 0.0}));
  add(op("mpc-yaw-up", 'q', "MPC yaw rate + (left)", "mpc", {0.0, 0.0, m.yaw_rate}));
  add(op("mpc-yaw-down", 'e', "MPC yaw rate - (right)", "mpc", {0.0, 0.0, -m.yaw_rate}));
  // Continuous DCM walking (walk-velocity): the same steps as the MPC's, on i/k, j/l, u/p; x stops.
  add(op("walk-vx-up", 'i', "walk velocity forward +", "walking", {m.vx, 0.0, 0.0}));
  add(op("walk-vx-down", 'k', "walk velocity forward -", "walking", {-m.vx, 0.0, 0.0}));
  add(op("walk-vy-up", 'j', "walk velocity lateral + (left)", "walking", {0.0, m.vy, 0.0}));
  add(op("walk-vy-down", 'l', "walk velocity lateral - (right)", "walking", {0.0, -m.vy, 0.0}));
  add(op("walk-yaw-up", 'u', "walk yaw rate + (left)", "walking", {0.0, 0.0, m.yaw_rate}));
  add(op("walk-yaw-down", 'p', "walk yaw rate - (right)", "walking", {0.0, 0.0, -m.yaw_rate}));
  add(op("walk-stop", 'x', "stop walking: feet together, then balance", "walking"));
  // Manipulation and simulation.
  add(op("gripper-open", 'o', "open the gripper", "hands"));
  add(op("gripper-close", 'c', "close the gripper", "hands"));
  add(op("release-fixture", 'f', "release the sim's virtual fixture", "sim"));
  // Safety: every bridge obeys ESTOP (joint damping, latched).
  add(estop("estop", ' ', "SPACE", "E-STOP: every bridge damps all joints (latched)", true));
  add(estop("estop-release", 'R', "R y", "release the e-stop (R, then y to confirm)", false));
}

void CommandTable::add(CommandSpec spec) {
  for (const auto& c : commands_) {
    if (c.name == spec.name)
      throw std::logic_error("command table: duplicate name '" + spec.name + "'");
    if (spec.key != 0 && c.key == spec.key) {
      throw std::logic_error("command table: key '" + spec.key_label + "' used by " + c.name +
                             " and " + spec.name);
    }
  }
  commands_.push_back(std::move(spec));
}

const CommandSpec* CommandTable::find(const std::string& name) const {
  for (const auto& c : commands_) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const CommandSpec* CommandTable::find_key(int key) const {
  if (key == 0) return nullptr;
  for (const auto& c : commands_) {
    if (c.key == key) return &c;
  }
  return nullptr;
}

std::vector<std::string> CommandTable::groups() const {
  std::vector<std::string> out;
  for (const auto& c : commands_) {
    bool seen = false;
    for (const auto& g : out) seen = seen || g == c.group;
    if (!seen) out.push_back(c.group);
  }
  return out;
}

}  // namespace rpc::operator_console
