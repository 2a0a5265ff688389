// rpc::auth: HMAC-SHA256 over channel and encoding with a strictly increasing, clock-bounded
// counter. A signed JOINT_COMMAND verifies; a flipped byte, another channel, an unsigned message,
// a replay and an old counter do not; keys readable by others are refused naming the file; sign
// and verify do not allocate (they run on the servo path).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <vector>

#include "alloc_counter.hpp"
#include "rpc/auth/auth.hpp"
#include "rpc/joint_command_t.hpp"

namespace {

using rpc::auth::Verdict;

std::string key_file(const std::string& name, int bytes, mode_t mode) {
  const std::string f = testing::TempDir() + "/" + name + "_" + std::to_string(::getpid());
  std::ofstream(f, std::ios::binary) << std::string(static_cast<std::size_t>(bytes), 'k');
  ::chmod(f.c_str(), mode);
  return f;
}

std::vector<uint8_t> encoded_command() {
  rpc::joint_command_t c{};
  c.num_joints = 3;
  for (auto* v : {&c.q_des, &c.qd_des, &c.kp, &c.kd, &c.tau_ff}) v->assign(3, 0.5);
  std::vector<uint8_t> b(static_cast<std::size_t>(c.getEncodedSize()));
  c.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

TEST(Auth, SignedVerifiesAndEveryForgeryDoesNot) {
  const auto key = rpc::auth::load_key(key_file("k1", 32, 0600));
  rpc::auth::Signer signer(key);
  rpc::auth::Verifier bridge(key);
  auto msg = encoded_command();
  const int n = static_cast<int>(msg.size());
  EXPECT_EQ(bridge.verify("JOINT_COMMAND", msg.data(), n), Verdict::kUnsigned);
  ASSERT_TRUE(signer.sign("JOINT_COMMAND", msg.data(), n));
  const auto first = msg;
  EXPECT_EQ(bridge.verify("JOINT_COMMAND", msg.data(), n), Verdict::kOk);
  EXPECT_EQ(bridge.verify("JOINT_COMMAND", msg.data(), n), Verdict::kReplayed) << "the same message again";
  ASSERT_TRUE(signer.sign("JOINT_COMMAND", msg.data(), n));
  EXPECT_EQ(bridge.verify("JOINT_COMMAND", msg.data(), n), Verdict::kOk) << "a new counter";
  EXPECT_EQ(bridge.verify("JOINT_COMMAND", first.data(), n), Verdict::kReplayed) << "an older message";
  ASSERT_TRUE(signer.sign("JOINT_COMMAND", msg.data(), n));
  auto flipped = msg;
  flipped[40] ^= 1;  // inside q_des
  EXPECT_EQ(bridge.verify("JOINT_COMMAND", flipped.data(), n), Verdict::kBadMac);
  rpc::auth::Verifier other_channel(key);
  EXPECT_EQ(other_channel.verify("GAINS", msg.data(), n), Verdict::kBadMac) << "the channel is covered";
  const auto wrong = rpc::auth::load_key(key_file("k2", 40, 0400));
  rpc::auth::Verifier stranger(wrong);
  EXPECT_EQ(stranger.verify("JOINT_COMMAND", msg.data(), n), Verdict::kBadMac) << "another key";
  EXPECT_EQ(bridge.verify("JOINT_COMMAND", msg.data(), 20), Verdict::kTooShort);
}

TEST(Auth, WhatWasSignedBeforeTheVerifierStartedIsStale) {
  const auto key = rpc::auth::load_key(key_file("k3", 32, 0600));
  rpc::auth::Signer signer(key);
  auto msg = encoded_command();
  const int n = static_cast<int>(msg.size());
  ASSERT_TRUE(signer.sign("JOINT_COMMAND", msg.data(), n));
  // Forge the counter 5 s into the past and re-MAC it as the signer would have then.
  const int at = n - rpc::auth::kTrailerBytes;
  uint64_t c = 0;
  for (int i = 0; i < 8; ++i) c = (c << 8) | msg[static_cast<std::size_t>(at + i)];
  c -= 5000000;
  for (int i = 0; i < 8; ++i) msg[static_cast<std::size_t>(at + i)] = static_cast<uint8_t>(c >> (8 * (7 - i)));
  const auto m = rpc::auth::mac(key, "JOINT_COMMAND", msg.data(), n - rpc::auth::kMacBytes);
  std::copy(m.begin(), m.end(), msg.end() - rpc::auth::kMacBytes);
  rpc::auth::Verifier restarted(key, 1.0);
  EXPECT_EQ(restarted.verify("JOINT_COMMAND", msg.data(), n), Verdict::kStale);
}

TEST(Auth, KeysMustBeTheOwnersAndLongEnough) {
  const std::string open = key_file("k4", 32, 0644);
  try {
    rpc::auth::load_key(open);
    FAIL() << "a group-readable key was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(open + ": readable by group or others (mode 644)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(rpc::auth::load_key(key_file("k5", 16, 0600)), std::runtime_error);
  try {
    rpc::auth::load_key("/nonexistent/auth.key");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("./rpc keygen"), std::string::npos) << e.what();
  }
}

TEST(Auth, SignAndVerifyDoNotAllocate) {
  const auto key = rpc::auth::load_key(key_file("k6", 32, 0600));
  rpc::auth::Signer signer(key);
  rpc::auth::Verifier v(key);
  auto msg = encoded_command();
  const int n = static_cast<int>(msg.size());
  std::size_t allocations = 0;
  int ok = 0;
  for (int i = 0; i < 1000; ++i) {
    rpc::test::AllocGuard g;
    signer.sign("JOINT_COMMAND", msg.data(), n);
    ok += v.verify("JOINT_COMMAND", msg.data(), n) == Verdict::kOk;
    allocations += g.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(ok, 1000);
}

}  // namespace
