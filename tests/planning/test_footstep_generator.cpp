// FootstepGenerator: geometric properties of every command.
#include <gtest/gtest.h>

#include <cmath>

#include "rpc/planning/footstep_generator.hpp"
#include "rpc/planning/yaw.hpp"

namespace rpc::planning {
namespace {

using Eigen::Vector3d;

constexpr double kTol = 1e-12;

struct Stance {
  Footstep left, right;
};

// Feet side by side, heading yaw0, mid point p0.
Stance stance_at(const Vector3d& p0, double yaw0, double width) {
  const Vector3d lat(-std::sin(yaw0), std::cos(yaw0), 0.0);
  return {Footstep(p0 + 0.5 * width * lat, yaw_quaternion(yaw0), FootSide::Left),
          Footstep(p0 - 0.5 * width * lat, yaw_quaternion(yaw0), FootSide::Right)};
}

FootstepConfig config() {
  FootstepConfig c;
  c.step_length = 0.2;
  c.step_width = 0.22;
  c.strafe_length = 0.06;
  c.turn_angle = 0.25;
  c.num_steps = 5;
  c.min_separation = 0.12;
  return c;
}

Vector3d midpoint(const Footstep& a, const Footstep& b) { return 0.5 * (a.position + b.position); }

// Walks the plan, keeping the latest pose of each foot; checks at every footstep that the
// feet alternate sides when expected, and that the left foot stays on the left of the
// right foot by at least min_separation (no crossing), measured in the right foot's frame.
void expect_no_crossing(const Stance& s0, const std::vector<Footstep>& steps, double min_sep) {
  Footstep l = s0.left, r = s0.right;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    (steps[i].side == FootSide::Left ? l : r) = steps[i];
    const Vector3d l_in_r = r.orientation.conjugate() * (l.position - r.position);
    EXPECT_GE(l_in_r.y(), min_sep - 1e-12) << "step " << i;
  }
}

void expect_side_by_side(const Footstep& a, const Footstep& b, double width) {
  ASSERT_NE(a.side, b.side);
  const Footstep& l = a.side == FootSide::Left ? a : b;
  const Footstep& r = a.side == FootSide::Left ? b : a;
  EXPECT_NEAR(wrap_angle(yaw_of(l.orientation) - yaw_of(r.orientation)), 0.0, kTol);
  const Vector3d l_in_r = r.orientation.conjugate() * (l.position - r.position);
  EXPECT_NEAR(l_in_r.x(), 0.0, kTol);
  EXPECT_NEAR(l_in_r.y(), width, kTol);
  EXPECT_NEAR(l_in_r.z(), 0.0, kTol);
}

void expect_alternating(const std::vector<Footstep>& steps, FootSide first) {
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps[0].side, first);
  for (std::size_t i = 1; i < steps.size(); ++i) EXPECT_NE(steps[i].side, steps[i - 1].side);
}

TEST(FootstepGenerator, ForwardDisplacementWidthAndClosingStep) {
  const FootstepConfig c = config();
  const FootstepGenerator gen(c);
  const double yaw0 = 0.4;
  const Stance s = stance_at(Vector3d(1.0, -2.0, 0.05), yaw0, c.step_width);
  const auto steps = gen.generate(WalkCommand::Forward, s.left, s.right);
  ASSERT_EQ(steps.size(), std::size_t(c.num_steps + 1));
  expect_alternating(steps, FootSide::Right);
  const Vector3d heading(std::cos(yaw0), std::sin(yaw0), 0.0);
  const Vector3d disp =
      midpoint(steps[steps.size() - 1], steps[steps.size() - 2]) - midpoint(s.left, s.right);
  EXPECT_NEAR(disp.dot(heading), c.num_steps * c.step_length, kTol);
  EXPECT_NEAR((disp - disp.dot(heading) * heading).norm(), 0.0, kTol);
  // Every footstep: consecutive footsteps are step_length apart along the heading (the
  // first is one step from the start), and each foot keeps its lateral offset w/2.
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Vector3d rel = steps[i].position - midpoint(s.left, s.right);
    const double along = rel.dot(heading);
    const double expect_along = std::min<double>(double(i + 1), c.num_steps) * c.step_length;
    EXPECT_NEAR(along, expect_along, kTol) << i;
    const double lateral = (rel - along * heading).norm();
    EXPECT_NEAR(lateral, 0.5 * c.step_width, kTol) << i;
    EXPECT_NEAR(yaw_of(steps[i].orientation), yaw0, kTol);
    EXPECT_NEAR(steps[i].position.z(), 0.05, kTol);
  }
  expect_side_by_side(steps[steps.size() - 1], steps[steps.size() - 2], c.step_width);
  expect_no_crossing(s, steps, c.min_separation);
}

TEST(FootstepGenerator, BackwardDisplacement) {
  const FootstepConfig c = config();
  const FootstepGenerator gen(c);
  const Stance s = stance_at(Vector3d::Zero(), 0.0, c.step_width);
  const auto steps = gen.generate(WalkCommand::Backward, s.left, s.right);
  ASSERT_EQ(steps.size(), std::size_t(c.num_steps + 1));
  const Vector3d disp = midpoint(steps.back(), steps[steps.size() - 2]);
  EXPECT_NEAR(disp.x(), -c.num_steps * c.step_length, kTol);
  EXPECT_NEAR(disp.y(), 0.0, kTol);
  expect_side_by_side(steps.back(), steps[steps.size() - 2], c.step_width);
}

TEST(FootstepGenerator, ForwardStartsWithTheLaggingFoot) {
  const FootstepConfig c = config();
  const FootstepGenerator gen(c);
  Stance s = stance_at(Vector3d::Zero(), 0.0, c.step_width);
  s.left.position.x() -= 0.05;  // left foot behind
  EXPECT_EQ(gen.generate(WalkCommand::Forward, s.left, s.right)[0].side, FootSide::Left);
  EXPECT_EQ(gen.generate(WalkCommand::Backward, s.left, s.right)[0].side, FootSide::Right);
  s.left.position.x() += 0.10;  // left foot ahead
  EXPECT_EQ(gen.generate(WalkCommand::Forward, s.left, s.right)[0].side, FootSide::Right);
  EXPECT_EQ(gen.generate(WalkCommand::Backward, s.left, s.right)[0].side, FootSide::Left);
}

TEST(FootstepGenerator, StrafeBothWaysWithoutCrossing) {
  const FootstepConfig c = config();
  const FootstepGenerator gen(c);
  const double yaw0 = -0.7;
  const Stance s = stance_at(Vector3d(0.3, 0.2, 0.0), yaw0, c.step_width);
  const Vector3d lateral(-std::sin(yaw0), std::cos(yaw0), 0.0);
  for (const WalkCommand cmd : {WalkCommand::StrafeLeft, WalkCommand::StrafeRight}) {
    const double sign = cmd == WalkCommand::StrafeLeft ? 1.0 : -1.0;
    const auto steps = gen.generate(cmd, s.left, s.right);
    ASSERT_EQ(steps.size(), std::size_t(c.num_steps + 1));
    expect_alternating(steps, cmd == WalkCommand::StrafeLeft ? FootSide::Left : FootSide::Right);
    const Vector3d disp =
        midpoint(steps.back(), steps[steps.size() - 2]) - midpoint(s.left, s.right);
    EXPECT_NEAR(disp.dot(lateral), sign * c.num_steps * c.strafe_length, kTol);
    EXPECT_NEAR((disp - disp.dot(lateral) * lateral).norm(), 0.0, kTol);
    expect_side_by_side(steps.back(), steps[steps.size() - 2], c.step_width);
    expect_no_crossing(s, steps, c.step_width - c.strafe_length);
  }
}

TEST(FootstepGenerator, TurnsChangeHeadingByNTimesAngle) {
  const FootstepConfig c = config();
  const FootstepGenerator gen(c);
  const double yaw0 = 3.0;  // near +pi: exercises angle wrapping
  const Stance s = stance_at(Vector3d(-1.0, 0.5, 0.0), yaw0, c.step_width);
  for (const WalkCommand cmd : {WalkCommand::TurnLeft, WalkCommand::TurnRight}) {
    const double sign = cmd == WalkCommand::TurnLeft ? 1.0 : -1.0;
    const auto steps = gen.generate(cmd, s.left, s.right);
    ASSERT_EQ(steps.size(), std::size_t(c.num_steps + 1));
    expect_alternating(steps, cmd == WalkCommand::TurnLeft ? FootSide::Left : FootSide::Right);
    const double yaw_end = yaw_of(steps.back().orientation);
    EXPECT_NEAR(wrap_angle(yaw_end - yaw0 - sign * c.num_steps * c.turn_angle), 0.0, kTol);
    // Turning in place about the mid-feet point.
    EXPECT_LE((midpoint(steps.back(), steps[steps.size() - 2]) - midpoint(s.left, s.right)).norm(),
              kTol);
    // Per footstep the heading advances by one turn_angle (the closing step by none).
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const double k = std::min<double>(double(i + 1), c.num_steps);
      EXPECT_NEAR(wrap_angle(yaw_of(steps[i].orientation) - yaw0 - sign * k * c.turn_angle), 0.0,
                  kTol);
    }
    expect_side_by_side(steps.back(), steps[steps.size() - 2], c.step_width);
    // Closed form of the lateral gap while turning about the mid point: w (1 + cos a) / 2.
    expect_no_crossing(s, steps, 0.5 * c.step_width * (1.0 + std::cos(c.turn_angle)));
  }
}

TEST(FootstepGenerator, InPlaceSteppingKeepsFeetAtNominal) {
  const FootstepConfig c = config();
  const FootstepGenerator gen(c);
  const Stance s = stance_at(Vector3d(2.0, 1.0, 0.1), 1.0, c.step_width);
  const auto steps = gen.generate(WalkCommand::InPlace, s.left, s.right);
  ASSERT_EQ(steps.size(), std::size_t(c.num_steps));
  expect_alternating(steps, FootSide::Right);
  for (const Footstep& f : steps) {
    const Footstep& ref = f.side == FootSide::Left ? s.left : s.right;
    EXPECT_LE((f.position - ref.position).norm(), kTol);
  }
  expect_side_by_side(steps.back(), steps[steps.size() - 2], c.step_width);
}

// Terrain (issue 17): a continuation with a ground normal puts every footstep on the plane
// through the landed sole (n . (p - p_landed) = 0), each sole's z axis along n, with the same
// horizontal positions and yaw as on flat ground; a zero normal is the flat continuation.
TEST(FootstepGenerator, ContinuationLiesOnTheEstimatedGroundPlane) {
  const FootstepGenerator gen(config());
  const Footstep landed(Vector3d(0.4, 0.11, 0.03), yaw_quaternion(0.2), FootSide::Left);
  std::vector<Footstep> flat, zero, plane;
  gen.generate_continuation(0.15, 0.0, 0.1, 3, landed, flat);
  gen.generate_continuation(0.15, 0.0, 0.1, 3, landed, Vector3d::Zero(), zero);
  const double slope = 5.0 * M_PI / 180.0;
  const Vector3d n = (Vector3d(-std::sin(slope), 0.02, std::cos(slope))).normalized();
  gen.generate_continuation(0.15, 0.0, 0.1, 3, landed, n, plane);
  ASSERT_EQ(plane.size(), 4u);
  ASSERT_EQ(zero.size(), flat.size());
  for (std::size_t i = 0; i < plane.size(); ++i) {
    EXPECT_TRUE(zero[i].position.isApprox(flat[i].position, kTol)) << i;
    EXPECT_NEAR(n.dot(plane[i].position - landed.position), 0.0, kTol) << i;
    EXPECT_NEAR(plane[i].position.x(), flat[i].position.x(), kTol) << i;
    EXPECT_NEAR(plane[i].position.y(), flat[i].position.y(), kTol) << i;
    EXPECT_GT(plane[i].position.z(), landed.position.z()) << i << ": uphill ahead";
    EXPECT_TRUE((plane[i].orientation * Vector3d::UnitZ()).isApprox(n, kTol)) << i;
    EXPECT_NEAR(wrap_angle(yaw_of(plane[i].orientation) - yaw_of(flat[i].orientation)), 0.0, 1e-12) << i;
    EXPECT_EQ(plane[i].side, flat[i].side);
  }
}

TEST(FootstepGenerator, RejectsBadConfig) {
  FootstepConfig c = config();
  c.step_length = 0.0;
  EXPECT_THROW(FootstepGenerator{c}, std::invalid_argument);
  c = config();
  c.strafe_length = c.step_width;  // would let the feet meet
  EXPECT_THROW(FootstepGenerator{c}, std::invalid_argument);
  c = config();
  c.num_steps = 0;
  EXPECT_THROW(FootstepGenerator{c}, std::invalid_argument);
  c = config();
  c.turn_angle = 2.0;
  EXPECT_THROW(FootstepGenerator{c}, std::invalid_argument);
}

}  // namespace
}  // namespace rpc::planning
