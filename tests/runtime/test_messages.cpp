// Message set: round trips through LCM's encoder, and the one-datagram bound
// for every message published at the servo rate.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "rpc/controller_status_t.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/joint_command_t.hpp"
#include "rpc/locomotion_plan_t.hpp"
#include "rpc/mpc_plan_t.hpp"
#include "rpc/mpc_request_t.hpp"
#include "rpc/process_status_t.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/state_t.hpp"

namespace {

constexpr int kJoints = 27;  // humanoid: 25 actuated + 2 passive knee joints
constexpr int kMaxDatagram = 1400;

template <class Msg>
std::vector<uint8_t> encode(const Msg& m) {
  std::vector<uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return buf;
}

template <class Msg>
Msg decode(const std::vector<uint8_t>& buf) {
  Msg m;
  EXPECT_EQ(m.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return m;
}

std::vector<double> random_vec(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  std::vector<double> v(static_cast<std::size_t>(n));
  for (auto& x : v) x = u(rng);
  return v;
}

rpc::sensors_t make_sensors(std::mt19937& rng, int joints, int feet) {
  rpc::sensors_t m{};
  m.utime = 123456789;
  m.seq = 42;
  m.num_joints = static_cast<int16_t>(joints);
  m.q = random_vec(rng, joints);
  m.qd = random_vec(rng, joints);
  m.tau = random_vec(rng, joints);
  for (int i = 0; i < 4; ++i) m.imu_quat[i] = 0.5;
  for (int i = 0; i < 3; ++i) m.imu_gyro[i] = 0.1 * i, m.imu_accel[i] = 9.81 * i;
  m.num_feet = static_cast<int8_t>(feet);
  m.foot_wrench.assign(static_cast<std::size_t>(feet), std::vector<double>(6, 1.5));
  m.bridge_mode = rpc::sensors_t::MODE_NORMAL;
  return m;
}

rpc::joint_command_t make_command(std::mt19937& rng, int joints) {
  rpc::joint_command_t m{};
  m.utime = 1000;
  m.seq = 7;
  m.num_joints = static_cast<int16_t>(joints);
  m.q_des = random_vec(rng, joints);
  m.qd_des = random_vec(rng, joints);
  m.kp = random_vec(rng, joints);
  m.kd = random_vec(rng, joints);
  m.tau_ff = random_vec(rng, joints);
  m.mode = rpc::joint_command_t::MODE_RUN;
  return m;
}

rpc::state_t make_state(std::mt19937& rng, int joints, int feet) {
  rpc::state_t m{};
  m.utime = 55;
  m.seq = 56;
  m.num_joints = static_cast<int16_t>(joints);
  m.q = random_vec(rng, joints);
  m.qd = random_vec(rng, joints);
  m.num_feet = static_cast<int8_t>(feet);
  m.foot_contact.assign(static_cast<std::size_t>(feet), true);
  m.estimator = rpc::state_t::EST_KF;
  m.rejected_inputs = 3;
  return m;
}

rpc::ground_truth_t make_truth(int feet) {
  rpc::ground_truth_t m{};
  m.utime = 9;
  m.seq = 10;
  m.num_feet = static_cast<int8_t>(feet);
  m.foot_contact.assign(static_cast<std::size_t>(feet), false);
  m.foot_force_world.assign(static_cast<std::size_t>(feet), std::vector<double>(3, 2.0));
  m.num_other_contacts = 0;
  return m;
}

}  // namespace

TEST(Messages, SensorsRoundTrip) {
  std::mt19937 rng(1);
  const auto m = make_sensors(rng, kJoints, 2);
  const auto back = decode<rpc::sensors_t>(encode(m));
  EXPECT_EQ(back.seq, m.seq);
  EXPECT_EQ(back.utime, m.utime);
  EXPECT_EQ(back.q, m.q);
  EXPECT_EQ(back.qd, m.qd);
  EXPECT_EQ(back.tau, m.tau);
  EXPECT_EQ(back.foot_wrench, m.foot_wrench);
  EXPECT_EQ(back.imu_accel[2], m.imu_accel[2]);
}

TEST(Messages, JointCommandRoundTrip) {
  std::mt19937 rng(2);
  const auto m = make_command(rng, kJoints);
  const auto back = decode<rpc::joint_command_t>(encode(m));
  EXPECT_EQ(back.q_des, m.q_des);
  EXPECT_EQ(back.kp, m.kp);
  EXPECT_EQ(back.tau_ff, m.tau_ff);
  EXPECT_EQ(back.seq, m.seq);
}

TEST(Messages, LocomotionPlanRoundTripWithNestedTypes) {
  rpc::locomotion_plan_t p{};
  p.utime = 1;
  p.seq = 2;
  p.request_id = 3;
  p.accepted = true;
  p.reason = "";
  p.num_footsteps = 2;
  p.footsteps.resize(2);
  p.footsteps[1].side = rpc::footstep_t::SIDE_RIGHT;
  p.footsteps[1].sole.pos[0] = 0.25;
  p.num_phases = 1;
  p.phases.resize(1);
  p.phases[0].type = rpc::contact_phase_t::LEFT_SWING;
  p.phases[0].footstep_index = 0;
  p.num_dcm_segments = 1;
  p.dcm.resize(1);
  p.dcm[0].t1 = 0.02;
  p.dcm[0].v1[2] = -1.0;
  p.num_com_segments = 0;
  const auto back = decode<rpc::locomotion_plan_t>(encode(p));
  EXPECT_EQ(+back.footsteps[1].side, +rpc::footstep_t::SIDE_RIGHT);
  EXPECT_DOUBLE_EQ(back.footsteps[1].sole.pos[0], 0.25);
  EXPECT_EQ(+back.phases[0].type, +rpc::contact_phase_t::LEFT_SWING);
  EXPECT_DOUBLE_EQ(back.dcm[0].v1[2], -1.0);
}

TEST(Messages, MpcPlanMultiDimensionalArrays) {
  rpc::mpc_plan_t m{};
  m.horizon = 10;
  m.num_contacts = 4;
  m.force.assign(10, std::vector<std::vector<double>>(4, std::vector<double>(3, 0.0)));
  m.force[9][3][2] = 42.0;
  m.contact.assign(10, std::vector<int8_t>(4, 1));
  m.com_pos.assign(10, std::vector<double>(3, 0.0));
  m.base_rpy.assign(10, std::vector<double>(3, 0.0));
  m.foot_target.assign(4, std::vector<double>(3, 0.0));
  m.moment.assign(10, std::vector<std::vector<double>>(4, std::vector<double>(3, 0.0)));
  m.moment[2][1][0] = -3.5;
  m.com_vel.assign(10, std::vector<double>(3, 0.0));
  m.com_vel[9][0] = 0.3;
  m.request_id = 7;
  const auto back = decode<rpc::mpc_plan_t>(encode(m));
  EXPECT_DOUBLE_EQ(back.force[9][3][2], 42.0);
  EXPECT_DOUBLE_EQ(back.moment[2][1][0], -3.5);
  EXPECT_DOUBLE_EQ(back.com_vel[9][0], 0.3);
  EXPECT_EQ(back.request_id, 7);
}

TEST(Messages, MpcRequestCountSizedArrays) {
  rpc::mpc_request_t m{};
  m.request_id = 3;
  m.num_contacts = 2;
  m.foot_pos.assign(2, std::vector<double>(3, 0.0));
  m.foot_pos[1][2] = 0.01;
  m.foot_yaw.assign(2, 0.0);
  m.measured_contact.assign(2, 1);
  m.num_joints = 27;
  m.num_samples = 13;
  m.joint_plan.assign(13, std::vector<double>(27, 0.0));
  m.joint_plan[12][26] = 1.5;
  const auto back = decode<rpc::mpc_request_t>(encode(m));
  EXPECT_DOUBLE_EQ(back.foot_pos[1][2], 0.01);
  EXPECT_DOUBLE_EQ(back.joint_plan[12][26], 1.5);
  EXPECT_EQ(back.request_id, 3);
}

// Every message published at the servo rate must fit one UDP datagram so LCM
// never fragments it: for the 27-joint humanoid, and for 4 feet (quadruped).
TEST(Messages, ServoRateMessagesFitOneDatagram) {
  std::mt19937 rng(3);
  for (int feet : {2, 4}) {
    const int sensors = make_sensors(rng, kJoints, feet).getEncodedSize();
    const int state = make_state(rng, kJoints, feet).getEncodedSize();
    const int truth = make_truth(feet).getEncodedSize();
    const int command = make_command(rng, kJoints).getEncodedSize();
    // LCM adds its own header and the channel name to the payload.
    const int overhead = 8 + 1 + static_cast<int>(std::string("JOINT_COMMAND").size());
    EXPECT_LE(sensors + overhead, kMaxDatagram) << "SENSORS with " << feet << " feet: " << sensors;
    EXPECT_LE(state + overhead, kMaxDatagram) << "STATE: " << state;
    EXPECT_LE(truth + overhead, kMaxDatagram) << "GROUND_TRUTH: " << truth;
    EXPECT_LE(command + overhead, kMaxDatagram) << "JOINT_COMMAND: " << command;
  }
}

TEST(Messages, StatusMessagesCarryStrings) {
  rpc::process_status_t s{};
  s.name = "controller";
  s.last_error = "qp infeasible";
  const auto back = decode<rpc::process_status_t>(encode(s));
  EXPECT_EQ(back.name, "controller");
  EXPECT_EQ(back.last_error, "qp infeasible");
  rpc::controller_status_t c{};
  c.locomotion_state = "Balance";
  c.num_feet = 2;
  c.contact = {true, false};
  c.contact_force_des.assign(2, std::vector<double>(3, 0.0));
  const auto cb = decode<rpc::controller_status_t>(encode(c));
  EXPECT_EQ(cb.locomotion_state, "Balance");
  EXPECT_EQ(cb.contact[1], false);
}
