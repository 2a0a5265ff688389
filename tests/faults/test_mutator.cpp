// rpc::fuzz::Mutator, the campaign's hostile publisher: its smallest valid encodings pass schema
// validation for every type of the message set, it finds the array counts of a real message,
// and the datagrams it makes from copies of valid messages fail validation for the classes that
// must (a bad count, a wrong fingerprint) — so the campaign sends what it says it sends.
#include <gtest/gtest.h>

#include <map>

#include "mutator.hpp"
#include "rpc/bus/lcm_wire.hpp"
#include "rpc/schema/schema.hpp"

namespace {

TEST(Mutator, ZeroEncodingsAreValidForEveryType) {
  int n = 0;
  for (const auto& s : rpc::schema::Registry::builtin().structs()) {
    const auto enc = rpc::fuzz::zero_encoding(s.name);
    ASSERT_FALSE(enc.empty()) << s.name;
    const auto c = rpc::schema::validate(s, enc.data(), static_cast<int>(enc.size()));
    EXPECT_TRUE(c.ok()) << s.name << ": " << rpc::schema::to_string(c.fault) << " at " << c.member;
    ++n;
  }
  EXPECT_GE(n, 15);
}

TEST(Mutator, FindsTheArrayCountsOfAMessage) {
  const auto enc = rpc::fuzz::zero_encoding("sensors_t");  // utime, seq, num_joints, ..., num_feet
  const auto counts = rpc::fuzz::count_fields(enc.data(), static_cast<int>(enc.size()));
  ASSERT_EQ(counts.size(), 2u);
  EXPECT_EQ(counts[0], std::make_pair(8 + 8 + 8, 2)) << "num_joints: int16 after the fingerprint, utime, seq";
}

TEST(Mutator, EveryClassIsMadeAndCountMutationsFailValidation) {
  rpc::fuzz::Mutator m(7);
  auto enc = rpc::fuzz::zero_encoding("sensors_t");
  enc[8 + 16 + 1] = 3;  // num_joints = 3 ...
  enc.insert(enc.begin() + 8 + 16 + 2, 3 * 3 * 8, 0);  // ... with q, qd, tau of 3 joints
  const auto* sensors = rpc::schema::Registry::builtin().find("sensors_t");
  ASSERT_TRUE(rpc::schema::validate(*sensors, enc.data(), static_cast<int>(enc.size())).ok());
  m.add("SENSORS", enc.data(), static_cast<int>(enc.size()));
  std::map<rpc::fuzz::Kind, int> made, invalid;
  std::vector<uint8_t> d;
  for (int i = 0; i < 20000; ++i) {
    const auto k = m.next(d);
    ++made[k];
    const auto dg = rpc::bus::wire::parse(d.data(), static_cast<int>(d.size()));
    if (dg.kind != rpc::bus::wire::Kind::kShort ||
        !rpc::schema::validate(*sensors, dg.data, dg.size).ok()) {
      ++invalid[k];
    }
  }
  for (int k = 0; k < static_cast<int>(rpc::fuzz::Kind::kNum); ++k) {
    EXPECT_GT(made[static_cast<rpc::fuzz::Kind>(k)], 1000) << rpc::fuzz::to_string(static_cast<rpc::fuzz::Kind>(k));
  }
  EXPECT_EQ(invalid[rpc::fuzz::Kind::kReplay], 0) << "a replay is the real message";
  EXPECT_EQ(invalid[rpc::fuzz::Kind::kFingerprint], made[rpc::fuzz::Kind::kFingerprint]);
  EXPECT_GT(invalid[rpc::fuzz::Kind::kCount], made[rpc::fuzz::Kind::kCount] / 2) << "most count values break it";
  EXPECT_EQ(invalid[rpc::fuzz::Kind::kNotLcm], made[rpc::fuzz::Kind::kNotLcm]);
  EXPECT_EQ(invalid[rpc::fuzz::Kind::kBadHeader], made[rpc::fuzz::Kind::kBadHeader]);
}

}  // namespace
