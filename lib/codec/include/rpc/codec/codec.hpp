// Codec: the one place where the framework's plain data (rpc::interface, rpc::planning) meets the
// LCM messages (lcmtypes/). Nodes call these at their edge; libraries below never see a message.
//
//   from_msg(msg, out): false (out partly written) when the message's counts do not match the
//                       sizes `out` was prepared with (resize() once), or a count field disagrees
//                       with its array. No allocation: a wrong-sized message is refused, never
//                       allowed to resize a tick's buffers.
//   to_msg(in, msg):    fills the message; its vectors are resized only when their size differs
//                       (once, on the first call).
// Quaternions are (w, x, y, z) on the wire. Numbers are copied as they are: finiteness is the
// receiving algorithm's check (it knows what to do with a NaN).
#pragma once

#include "rpc/ground_truth_t.hpp"
#include "rpc/interface/ground_truth.hpp"
#include "rpc/interface/joint_command.hpp"
#include "rpc/interface/robot_state.hpp"
#include "rpc/interface/sensor_data.hpp"
#include "rpc/joint_command_t.hpp"
#include "rpc/locomotion_plan_t.hpp"
#include "rpc/plan_request_t.hpp"
#include "rpc/planning/locomotion_plan.hpp"
#include "rpc/planning/plan_request.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/state_t.hpp"

namespace rpc::codec {

bool from_msg(const rpc::sensors_t& m, rpc::interface::SensorData& out);
void to_msg(const rpc::interface::SensorData& in, rpc::sensors_t& m);

bool from_msg(const rpc::state_t& m, rpc::interface::RobotState& out);
void to_msg(const rpc::interface::RobotState& in, rpc::state_t& m);

bool from_msg(const rpc::ground_truth_t& m, rpc::interface::GroundTruth& out);
void to_msg(const rpc::interface::GroundTruth& in, rpc::ground_truth_t& m);

bool from_msg(const rpc::joint_command_t& m, rpc::interface::JointCommand& out);
void to_msg(const rpc::interface::JointCommand& in, rpc::joint_command_t& m);

/// False also for an unknown walk command (`m.command`).
bool from_msg(const rpc::plan_request_t& m, rpc::planning::PlanRequest& out);
void to_msg(const rpc::planning::PlanRequest& in, rpc::plan_request_t& m);

/// Copies into `out` (reserve() it: then no allocation for plans within the reserved sizes).
/// False when a count field disagrees with its array, or a phase type is unknown.
bool from_msg(const rpc::locomotion_plan_t& m, rpc::planning::LocomotionPlan& out);
void to_msg(const rpc::planning::LocomotionPlan& in, rpc::locomotion_plan_t& m);

/// Robot time [us] <-> [s].
inline double seconds(int64_t utime) { return static_cast<double>(utime) * 1e-6; }
int64_t utime_of(double seconds);

}  // namespace rpc::codec
