#include "rpc/operator_console/message_factory.hpp"

#include <cmath>

#include "rpc/runtime/clock.hpp"

namespace rpc::operator_console {

MessageFactory::MessageFactory(std::string source, int32_t first_id)
    : source_(std::move(source)), next_id_(first_id) {}

int32_t MessageFactory::first_id_from_clock() {
  return static_cast<int32_t>((rpc::runtime::wall_us() / 1000) % 1000000000) + 1;
}

Outgoing MessageFactory::make(const Request& r, int64_t robot_utime) {
  Outgoing out;
  out.channel = r.channel;
  out.id = next_id_++;
  out.text = r.describe();
  switch (r.channel) {
    case Channel::kOperator:
      out.op.utime = robot_utime;
      out.op.seq = out.id;
      out.op.command_id = out.id;
      out.op.command = r.command;
      out.op.source = source_;
      out.op.num_values = static_cast<int16_t>(r.values.size());
      out.op.values = r.values;
      break;
    case Channel::kEstop:
      out.estop.utime = robot_utime;
      out.estop.seq = out.id;
      out.estop.engaged = r.estop_engaged;
      out.estop.source = source_;
      break;
    case Channel::kGains:
      out.gains.utime = robot_utime;
      out.gains.seq = out.id;
      out.gains.request_id = out.id;
      out.gains.task = r.task;
      out.gains.field = r.field;
      out.gains.num_values = static_cast<int16_t>(r.values.size());
      out.gains.values = r.values;
      out.gains.ramp_time = r.ramp_time_s;
      break;
    case Channel::kTeleop: {
      out.teleop.utime = robot_utime;
      out.teleop.seq = out.id;
      out.teleop.frame = r.frame;
      out.teleop.reference = r.reference;
      for (int k = 0; k < 3; ++k) out.teleop.target.pos[k] = r.pos[k];
      // No angles: quat (0, 0, 0, 0) = keep the hand's current target orientation.
      for (double& c : out.teleop.target.quat) c = 0.0;
      if (r.has_rpy) {  // R = Rz(yaw) Ry(pitch) Rx(roll) as (w, x, y, z)
        const double cr = std::cos(r.rpy[0] / 2), sr = std::sin(r.rpy[0] / 2), cp = std::cos(r.rpy[1] / 2),
                     sp = std::sin(r.rpy[1] / 2), cy = std::cos(r.rpy[2] / 2), sy = std::sin(r.rpy[2] / 2);
        out.teleop.target.quat[0] = cr * cp * cy + sr * sp * sy;
        out.teleop.target.quat[1] = sr * cp * cy - cr * sp * sy;
        out.teleop.target.quat[2] = cr * sp * cy + sr * cp * sy;
        out.teleop.target.quat[3] = cr * cp * sy - sr * sp * cy;
      }
      out.teleop.duration = r.duration_s;
      out.teleop.gripper = -1.0;
      break;
    }
  }
  return out;
}

}  // namespace rpc::operator_console
