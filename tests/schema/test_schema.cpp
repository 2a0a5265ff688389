// rpc::schema against the lcm-gen generated C++ types: the same fingerprints for every type, and a
// validator that accepts every real encoding and rejects what would make decode() throw or
// over-allocate (negative / huge counts, truncation, bad strings, trailing bytes).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../common/alloc_counter.hpp"
#include "rpc/contact_phase_t.hpp"
#include "rpc/controller_status_t.hpp"
#include "rpc/estop_t.hpp"
#include "rpc/footstep_t.hpp"
#include "rpc/ground_truth_t.hpp"
#include "rpc/hermite_segment_t.hpp"
#include "rpc/imu_t.hpp"
#include "rpc/joint_command_t.hpp"
#include "rpc/locomotion_plan_t.hpp"
#include "rpc/mpc_plan_t.hpp"
#include "rpc/mpc_request_t.hpp"
#include "rpc/operator_command_t.hpp"
#include "rpc/plan_request_t.hpp"
#include "rpc/pose_t.hpp"
#include "rpc/process_status_t.hpp"
#include "rpc/robot_description_t.hpp"
#include "rpc/schema/schema.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/state_t.hpp"
#include "rpc/task_gains_t.hpp"
#include "rpc/teleop_target_t.hpp"
#include "rpc/wrench_disturbance_t.hpp"

namespace {

using rpc::schema::Fault;
using rpc::schema::Registry;

template <class Msg>
std::vector<uint8_t> encode(const Msg& m) {
  std::vector<uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return buf;
}

#define RPC_ALL_TYPES(X)                                                                             \
  X(contact_phase_t) X(controller_status_t) X(estop_t) X(footstep_t) X(ground_truth_t) X(hermite_segment_t) \
  X(imu_t) X(joint_command_t) X(locomotion_plan_t) X(mpc_plan_t) X(mpc_request_t) X(operator_command_t) X(plan_request_t) \
  X(pose_t) X(process_status_t) X(robot_description_t) X(sensors_t) X(state_t) X(task_gains_t)           \
  X(teleop_target_t) X(wrench_disturbance_t)

TEST(Schema, FingerprintsEqualLcmGen) {
  const Registry& r = Registry::builtin();
  int n = 0;
#define CHECK_HASH(T)                                                                 \
  {                                                                                   \
    const auto* s = r.find("rpc." #T);                                                \
    ASSERT_NE(s, nullptr) << #T;                                                      \
    EXPECT_EQ(s->fingerprint, rpc::T::getHash()) << #T;                               \
    EXPECT_EQ(r.by_fingerprint(rpc::T::getHash()), s);                                \
    ++n;                                                                              \
  }
  RPC_ALL_TYPES(CHECK_HASH)
  EXPECT_EQ(static_cast<int>(r.structs().size()), n) << "a type of lcmtypes/ is missing from this test";
}

rpc::sensors_t sample_sensors(int nj, int nf) {
  rpc::sensors_t s{};
  s.utime = 123456;
  s.seq = 42;
  s.num_joints = static_cast<int16_t>(nj);
  s.q.assign(nj, 0.25);
  s.qd.assign(nj, -1.0);
  s.tau.assign(nj, 3.0);
  s.imu_quat[0] = 1.0;
  s.num_feet = static_cast<int8_t>(nf);
  s.foot_wrench.assign(nf, std::vector<double>(6, 1.5));
  return s;
}

rpc::locomotion_plan_t sample_plan() {
  rpc::locomotion_plan_t p{};
  p.request_id = 7;
  p.accepted = true;
  p.reason = "ok";
  p.num_footsteps = 3;
  p.footsteps.resize(3);
  p.num_phases = 2;
  p.phases.resize(2);
  p.num_dcm_segments = 4;
  p.dcm.resize(4);
  p.num_com_segments = 1;
  p.com.resize(1);
  return p;
}

TEST(Schema, AcceptsRealEncodingsAndEveryTruncationIsRejected) {
  const Registry& r = Registry::builtin();
  const auto bytes = encode(sample_sensors(27, 2));
  const auto* s = r.find("sensors_t");
  EXPECT_TRUE(rpc::schema::validate(*s, bytes.data(), static_cast<int>(bytes.size())).ok());
  for (std::size_t len = 0; len < bytes.size(); ++len) {
    const auto c = rpc::schema::validate(*s, bytes.data(), static_cast<int>(len));
    EXPECT_EQ(c.fault, Fault::kTruncated) << "length " << len;
  }
  auto longer = bytes;
  longer.push_back(0);
  EXPECT_EQ(rpc::schema::validate(*s, longer.data(), static_cast<int>(longer.size())).fault, Fault::kTrailing);
  const auto plan = encode(sample_plan());
  EXPECT_TRUE(rpc::schema::validate(*r.find("locomotion_plan_t"), plan.data(), static_cast<int>(plan.size())).ok());
  // A SENSORS datagram is not a STATE.
  EXPECT_EQ(rpc::schema::validate(*r.find("state_t"), bytes.data(), static_cast<int>(bytes.size())).fault,
            Fault::kFingerprint);
}

TEST(Schema, NegativeAndHugeCountsAndBadStrings) {
  const Registry& r = Registry::builtin();
  const auto* s = r.find("sensors_t");
  auto bytes = encode(sample_sensors(27, 2));
  // num_joints is the int16 after the fingerprint (8) + utime (8) + seq (8).
  auto neg = bytes;
  neg[24] = 0xff;
  neg[25] = 0xf0;
  const auto c = rpc::schema::validate(*s, neg.data(), static_cast<int>(neg.size()));
  EXPECT_EQ(c.fault, Fault::kNegativeCount);
  EXPECT_STREQ(c.member, "q");
  auto huge = bytes;
  huge[24] = 0x7f;
  huge[25] = 0xff;
  EXPECT_EQ(rpc::schema::validate(*s, huge.data(), static_cast<int>(huge.size())).fault, Fault::kTruncated);
  // The generated decode really throws on the negative count (what the validator prevents).
  rpc::sensors_t m{};
  EXPECT_ANY_THROW(m.decode(neg.data(), 0, static_cast<int>(neg.size())));

  rpc::estop_t e{};
  e.source = "console";
  auto eb = encode(e);
  // string length (int32) sits after fingerprint 8 + utime 8 + seq 8 + engaged 1 = 25.
  auto zero = eb;
  zero[25] = zero[26] = zero[27] = zero[28] = 0;
  EXPECT_EQ(rpc::schema::validate(*r.find("estop_t"), zero.data(), static_cast<int>(zero.size())).fault,
            Fault::kBadString);
  // The string's bytes follow its length: 7 characters of "console" and then its NUL at 29 + 7.
  auto no_nul = eb;
  ASSERT_EQ(no_nul[29 + 7], 0);
  no_nul[29 + 7] = 'x';
  EXPECT_EQ(rpc::schema::validate(*r.find("estop_t"), no_nul.data(), static_cast<int>(no_nul.size())).fault,
            Fault::kBadString);
}

// Random mutations of real datagrams: whatever the validator accepts decodes without an exception
// and consumes exactly the datagram.
TEST(Schema, FuzzValidatedDatagramsAlwaysDecode) {
  const Registry& r = Registry::builtin();
  std::mt19937 rng(7);
  const auto sensors = encode(sample_sensors(27, 2));
  const auto plan = encode(sample_plan());
  rpc::controller_status_t st{};
  st.num_feet = 2;
  st.contact = {true, false};
  st.contact_force_des.assign(2, std::vector<double>(3, 100.0));
  st.locomotion_state = "Balance";
  const auto status = encode(st);
  int accepted = 0, total = 0;
  for (int iter = 0; iter < 30000; ++iter) {
    const int which = iter % 3;
    auto d = which == 0 ? sensors : which == 1 ? plan : status;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) d[rng() % d.size()] = static_cast<uint8_t>(rng());
    if (rng() % 4 == 0) d.resize(rng() % (d.size() + 1));
    ++total;
    const char* name = which == 0 ? "sensors_t" : which == 1 ? "locomotion_plan_t" : "controller_status_t";
    const auto c = rpc::schema::validate(*r.find(name), d.data(), static_cast<int>(d.size()));
    if (!c.ok()) continue;
    ++accepted;
    int used = -1;
    EXPECT_NO_THROW({
      if (which == 0) {
        rpc::sensors_t m{};
        used = m.decode(d.data(), 0, static_cast<int>(d.size()));
      } else if (which == 1) {
        rpc::locomotion_plan_t m{};
        used = m.decode(d.data(), 0, static_cast<int>(d.size()));
      } else {
        rpc::controller_status_t m{};
        used = m.decode(d.data(), 0, static_cast<int>(d.size()));
      }
    });
    EXPECT_EQ(used, static_cast<int>(d.size()));
  }
  EXPECT_GT(accepted, 100) << "the mutations should leave some datagrams valid (flipped doubles)";
  EXPECT_LT(accepted, total);
}

TEST(Schema, ValidateDoesNotAllocate) {
  const Registry& r = Registry::builtin();
  const auto bytes = encode(sample_plan());
  const auto* s = r.find("locomotion_plan_t");
  rpc::test::AllocGuard guard;
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(rpc::schema::validate(*s, bytes.data(), static_cast<int>(bytes.size())).ok());
  EXPECT_EQ(guard.count(), 0u);
}

TEST(Schema, ParseErrorsNameFileAndLine) {
  try {
    Registry::parse({{"bad.lcm", "package p;\nstruct a_t {\n  int16_t n;\n  double x[m];\n}\n"}});
    FAIL();
  } catch (const rpc::schema::SchemaError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.lcm:4: array size 'm' of 'x' is not an earlier member");
  }
  try {
    Registry::parse({{"bad.lcm", "package p;\nstruct a_t {\n  foo_t f;\n}\n"}});
    FAIL();
  } catch (const rpc::schema::SchemaError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.lcm: a_t.f: unknown type 'foo_t'");
  }
}

}  // namespace
