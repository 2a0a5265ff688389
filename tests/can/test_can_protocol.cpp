// MIT-mode protocol property tests: round trip within one quantisation step over the whole range
// of every field (seeded random + edges), clamping, NaN refusal, both reply lengths, special
// frames, and multi-turn tracking across the ±P_MAX wrap.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "rpc/can/mit_protocol.hpp"
#include "rpc/can/multi_turn_tracker.hpp"

namespace rpc::can {
namespace {

MotorRanges akRanges() {
  MotorRanges r;
  r.p_min = -12.5;
  r.p_max = 12.5;
  r.v_min = -65.0;
  r.v_max = 65.0;
  r.kp_max = 500.0;
  r.kd_max = 5.0;
  r.t_min = -18.0;
  r.t_max = 18.0;
  r.i_min = -40.0;
  r.i_max = 40.0;
  return r;
}

/// Edge values and seeded uniform samples over [lo, hi].
std::vector<double> samples(double lo, double hi, std::mt19937& rng, int n = 2000) {
  const double eps = (hi - lo) * 1e-9;
  std::vector<double> v{lo, hi, lo + eps, hi - eps, 0.5 * (lo + hi)};
  if (lo < 0.0 && hi > 0.0) v.push_back(0.0);
  std::uniform_real_distribution<double> d(lo, hi);
  for (int i = 0; i < n; ++i) v.push_back(d(rng));
  return v;
}

TEST(MitQuant, CodesCoverFullRangeAndAreMonotonic) {
  EXPECT_EQ(floatToUint(-1.0, -1.0, 1.0, 12), 0u);
  EXPECT_EQ(floatToUint(1.0, -1.0, 1.0, 12), 4095u);
  EXPECT_EQ(floatToUint(1.0, -1.0, 1.0, 16), 65535u);
  EXPECT_DOUBLE_EQ(uintToFloat(0, -1.0, 1.0, 12), -1.0);
  EXPECT_DOUBLE_EQ(uintToFloat(4095, -1.0, 1.0, 12), 1.0);
  std::uint32_t prev = 0;
  for (int k = 0; k <= 10000; ++k) {
    const std::uint32_t u = floatToUint(-1.0 + 2.0 * k / 10000.0, -1.0, 1.0, 12);
    EXPECT_GE(u, prev);
    prev = u;
  }
}

TEST(MitCommand, RoundTripWithinOneStepEveryField) {
  const MotorRanges r = akRanges();
  std::mt19937 rng(1234);
  const auto ps = samples(r.p_min, r.p_max, rng), vs = samples(r.v_min, r.v_max, rng);
  const auto kps = samples(0.0, r.kp_max, rng), kds = samples(0.0, r.kd_max, rng);
  const auto ts = samples(r.t_min, r.t_max, rng);
  const double sp = quantStep(r.p_min, r.p_max, 16), sv = quantStep(r.v_min, r.v_max, 12);
  const double skp = quantStep(0, r.kp_max, 12), skd = quantStep(0, r.kd_max, 12);
  const double st = quantStep(r.t_min, r.t_max, 12);
  for (std::size_t k = 0; k < ps.size(); ++k) {
    MotorCommand c{ps[k], vs[k % vs.size()], kps[(k * 7) % kps.size()], kds[(k * 13) % kds.size()],
                   ts[(k * 17) % ts.size()]};
    can_frame f;
    const PackResult pr = packCommand(c, r, 5, f);
    ASSERT_TRUE(pr.ok);
    EXPECT_EQ(pr.clamped, 0);
    EXPECT_EQ(f.can_id, 5u);
    EXPECT_EQ(f.can_dlc, 8);
    MotorCommand d;
    ASSERT_TRUE(unpackCommand(f, r, d));
    EXPECT_LE(std::fabs(d.p_des - c.p_des), 0.5 * sp + 1e-12);
    EXPECT_LE(std::fabs(d.v_des - c.v_des), 0.5 * sv + 1e-12);
    EXPECT_LE(std::fabs(d.kp - c.kp), 0.5 * skp + 1e-12);
    // kd may be lowered by one extra LSB when the frame would alias a special frame.
    EXPECT_LE(std::fabs(d.kd - c.kd), 1.5 * skd + 1e-12);
    EXPECT_LE(std::fabs(d.t_ff - c.t_ff), 0.5 * st + 1e-12);
  }
}

TEST(MitCommand, KnownByteLayout) {
  MotorRanges r;
  r.p_min = -1;
  r.p_max = 1;
  r.v_min = -1;
  r.v_max = 1;
  r.kp_max = 1;
  r.kd_max = 1;
  r.t_min = -1;
  r.t_max = 1;
  MotorCommand c{1.0, -1.0, 1.0, 0.0, 1.0};  // p=FFFF v=000 kp=FFF kd=000 t=FFF
  can_frame f;
  ASSERT_TRUE(packCommand(c, r, 3, f).ok);
  const std::uint8_t want[8] = {0xFF, 0xFF, 0x00, 0x0F, 0xFF, 0x00, 0x0F, 0xFF};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(f.data[i], want[i]) << "byte " << i;
}

TEST(MitCommand, OutOfRangeIsClampedAndFlagged) {
  const MotorRanges r = akRanges();
  const double inf = std::numeric_limits<double>::infinity();
  MotorCommand c{100.0, -1000.0, 1e6, -3.0, inf};
  can_frame f;
  const PackResult pr = packCommand(c, r, 1, f);
  ASSERT_TRUE(pr.ok);
  EXPECT_EQ(pr.clamped, kClampP | kClampV | kClampKp | kClampKd | kClampT);
  MotorCommand d;
  ASSERT_TRUE(unpackCommand(f, r, d));
  EXPECT_DOUBLE_EQ(d.p_des, r.p_max);
  EXPECT_DOUBLE_EQ(d.v_des, r.v_min);
  EXPECT_DOUBLE_EQ(d.kp, r.kp_max);
  EXPECT_DOUBLE_EQ(d.kd, 0.0);
  EXPECT_DOUBLE_EQ(d.t_ff, r.t_max);
}

TEST(MitCommand, NaNRefusedInEveryField) {
  const MotorRanges r = akRanges();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int field = 0; field < 5; ++field) {
    MotorCommand c{0.1, 0.2, 3.0, 0.5, 1.0};
    double* fields[5] = {&c.p_des, &c.v_des, &c.kp, &c.kd, &c.t_ff};
    *fields[field] = nan;
    can_frame f;
    f.can_dlc = 0;
    EXPECT_FALSE(packCommand(c, r, 1, f).ok) << "field " << field;
    EXPECT_EQ(f.can_dlc, 0) << "frame must not be written";
  }
}

TEST(MitCommand, NeverAliasesSpecialFrames) {
  const MotorRanges r = akRanges();
  // All fields at maximum gives FF..FF FFF -> would be FF FF FF FF FF FF FF FF; torque codes
  // 0xFFC..0xFFE with everything else max would alias special frames.
  for (int t_code = 0xFF8; t_code <= 0xFFF; ++t_code) {
    MotorCommand c{r.p_max, r.v_max, r.kp_max, r.kd_max,
                   uintToFloat(static_cast<std::uint32_t>(t_code), r.t_min, r.t_max, 12)};
    can_frame f;
    ASSERT_TRUE(packCommand(c, r, 1, f).ok);
    EXPECT_EQ(specialFrameKind(f), SpecialFrame::kNone) << std::hex << t_code;
    MotorCommand d;
    EXPECT_TRUE(unpackCommand(f, r, d));
  }
}

TEST(MitSpecial, FramesHaveExactBytesAndClassify) {
  const std::pair<SpecialFrame, std::uint8_t> kinds[] = {{SpecialFrame::kEnterMotorMode, 0xFC},
                                                         {SpecialFrame::kExitMotorMode, 0xFD},
                                                         {SpecialFrame::kSetZero, 0xFE}};
  for (const auto& [kind, last] : kinds) {
    can_frame f;
    makeSpecialFrame(kind, 7, f);
    EXPECT_EQ(f.can_id, 7u);
    EXPECT_EQ(f.can_dlc, 8);
    for (int i = 0; i < 7; ++i) EXPECT_EQ(f.data[i], 0xFF);
    EXPECT_EQ(f.data[7], last);
    EXPECT_EQ(specialFrameKind(f), kind);
    MotorCommand d;
    EXPECT_FALSE(unpackCommand(f, akRanges(), d));
  }
  can_frame f;
  makeSpecialFrame(SpecialFrame::kEnterMotorMode, 7, f);
  f.data[7] = 0xFB;
  EXPECT_EQ(specialFrameKind(f), SpecialFrame::kNone);
  makeSpecialFrame(SpecialFrame::kEnterMotorMode, 7, f);
  f.can_dlc = 7;
  EXPECT_EQ(specialFrameKind(f), SpecialFrame::kNone);
}

TEST(MitReply, BothLengthsRoundTripOverWholeRange) {
  const MotorRanges r = akRanges();
  std::mt19937 rng(99);
  const auto ps = samples(r.p_min, r.p_max, rng), vs = samples(r.v_min, r.v_max, rng);
  const auto is = samples(r.i_min, r.i_max, rng);
  const double sp = quantStep(r.p_min, r.p_max, 16), sv = quantStep(r.v_min, r.v_max, 12);
  const double si = quantStep(r.i_min, r.i_max, 12);
  for (int length : {6, 8}) {
    for (std::size_t k = 0; k < ps.size(); ++k) {
      MotorReply in;
      in.motor_id = static_cast<std::uint8_t>(1 + k % 127);
      in.position = ps[k];
      in.velocity = vs[(k * 3) % vs.size()];
      in.current = is[(k * 5) % is.size()];
      in.temperature = static_cast<std::uint8_t>(k % 256);
      in.error_code = static_cast<std::uint8_t>((k * 7) % 256);
      can_frame f;
      ASSERT_TRUE(packReply(in, r, length, 0, f));
      EXPECT_EQ(f.can_dlc, length);
      MotorReply out;
      ASSERT_TRUE(unpackReply(f, r, out));
      EXPECT_EQ(out.motor_id, in.motor_id);
      EXPECT_LE(std::fabs(out.position - in.position), 0.5 * sp + 1e-12);
      EXPECT_LE(std::fabs(out.velocity - in.velocity), 0.5 * sv + 1e-12);
      EXPECT_LE(std::fabs(out.current - in.current), 0.5 * si + 1e-12);
      EXPECT_EQ(out.has_status, length == 8);
      EXPECT_EQ(out.temperature, length == 8 ? in.temperature : 0);
      EXPECT_EQ(out.error_code, length == 8 ? in.error_code : 0);
    }
  }
}

TEST(MitReply, KnownLayoutClampAndBadLengths) {
  MotorRanges r;
  r.p_min = -1;
  r.p_max = 1;
  r.v_min = -1;
  r.v_max = 1;
  r.i_min = -1;
  r.i_max = 1;
  MotorReply in;
  in.motor_id = 9;
  in.position = 5.0;
  in.velocity = -5.0;
  in.current = 1.0;
  in.temperature = 41;
  in.error_code = 3;
  can_frame f;
  ASSERT_TRUE(packReply(in, r, 8, 0, f));
  const std::uint8_t want[8] = {9, 0xFF, 0xFF, 0x00, 0x0F, 0xFF, 41, 3};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(f.data[i], want[i]) << "byte " << i;
  EXPECT_FALSE(packReply(in, r, 7, 0, f));
  for (int dlc : {0, 5, 7}) {
    f.can_dlc = static_cast<std::uint8_t>(dlc);
    MotorReply out;
    EXPECT_FALSE(unpackReply(f, r, out)) << dlc;
  }
  in.velocity = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(packReply(in, r, 6, 0, f));
}

/// Wraps x into [lo, lo+span) like a motor's 16-bit position.
double wrap(double x, double lo, double span) {
  double r = std::fmod(x - lo, span);
  if (r < 0) r += span;
  return lo + r;
}

TEST(MultiTurn, TracksManyTurnsBothDirectionsThroughQuantisation) {
  const MotorRanges r = akRanges();
  const double span = r.p_max - r.p_min;
  MultiTurnTracker t(r.p_min, r.p_max);
  const double dt = 0.001, step = quantStep(r.p_min, r.p_max, 16);
  double q = 11.0;
  for (int k = 0; k < 40000; ++k) {
    const double v = 60.0 * std::sin(k * 0.0004);  // up to 60 rad/s, both directions
    q += v * dt;
    can_frame f;
    MotorReply in;
    in.position = wrap(q, r.p_min, span);
    ASSERT_TRUE(packReply(in, r, 6, 0, f));
    MotorReply out;
    unpackReply(f, r, out);
    const double est = t.update(out.position);
    ASSERT_LE(std::fabs(est - q), step) << "k=" << k;
  }
  EXPECT_GT(std::fabs(q - 11.0), 3 * span);  // really crossed several wraps
}

TEST(MultiTurn, SpeedLimitAndToRaw) {
  MultiTurnTracker t(-12.5, 12.5);
  EXPECT_DOUBLE_EQ(t.update(12.0), 12.0);
  EXPECT_NEAR(t.update(-12.0), 13.0, 1e-12);  // +1 rad across the wrap
  EXPECT_NEAR(t.turnOffset(), 25.0, 1e-12);
  EXPECT_NEAR(t.toRaw(13.5), -11.5, 1e-12);
  // From raw -12.0: +12.4 rad (< S/2) is followed; +13.5 rad (> S/2) reads as -11.5 rad.
  EXPECT_NEAR(t.update(0.4), 13.0 + 12.4, 1e-12);
  EXPECT_NEAR(t.update(0.4 + 13.5 - 25.0), 13.0 + 12.4 - 11.5, 1e-12);
}

}  // namespace
}  // namespace rpc::can
