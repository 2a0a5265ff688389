#include "rpc/planning/footstep_generator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "rpc/planning/yaw.hpp"

namespace rpc::planning {

namespace {

struct MidFrame {
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
};

MidFrame mid_frame(const Footstep& left, const Footstep& right) {
  MidFrame m;
  m.x = 0.5 * (left.position.x() + right.position.x());
  m.y = 0.5 * (left.position.y() + right.position.y());
  m.z = 0.5 * (left.position.z() + right.position.z());
  m.yaw = mean_yaw(yaw_of(left.orientation), yaw_of(right.orientation));
  return m;
}

MidFrame advance(const MidFrame& m, double dx, double dy, double dyaw) {
  const double c = std::cos(m.yaw), s = std::sin(m.yaw);
  MidFrame n = m;
  n.x += c * dx - s * dy;
  n.y += s * dx + c * dy;
  n.yaw = wrap_angle(m.yaw + dyaw);
  return n;
}

Footstep nominal_foot(const MidFrame& m, FootSide side, double width) {
  const double lateral = side == FootSide::Left ? 0.5 * width : -0.5 * width;
  const double c = std::cos(m.yaw), s = std::sin(m.yaw);
  return Footstep(Eigen::Vector3d(m.x - s * lateral, m.y + c * lateral, m.z), yaw_quaternion(m.yaw),
                  side);
}

void require(bool ok, const char* field) {
  if (!ok) throw std::invalid_argument(std::string("FootstepConfig.") + field + " out of range");
}

}  // namespace

FootstepGenerator::FootstepGenerator(const FootstepConfig& config) : config_(config) {
  require(config.step_length > 0.0, "step_length");
  require(config.step_width > 0.0, "step_width");
  require(config.min_separation >= 0.0 && config.min_separation < config.step_width,
          "min_separation");
  require(config.strafe_length > 0.0 &&
              config.strafe_length <= config.step_width - config.min_separation,
          "strafe_length");
  require(config.turn_angle > 0.0 && config.turn_angle <= 0.5 * M_PI, "turn_angle");
  require(config.num_steps >= 1, "num_steps");
}

FootSide FootstepGenerator::first_swing(WalkCommand command, const Footstep& left_stance,
                                        const Footstep& right_stance) const {
  switch (command) {
    case WalkCommand::StrafeLeft:
    case WalkCommand::TurnLeft:
      return FootSide::Left;
    case WalkCommand::StrafeRight:
    case WalkCommand::TurnRight:
    case WalkCommand::InPlace:
    case WalkCommand::Velocity:
    case WalkCommand::Stop:
      return FootSide::Right;
    case WalkCommand::Forward:
    case WalkCommand::Backward:
      break;
  }
  const MidFrame m = mid_frame(left_stance, right_stance);
  const Eigen::Vector3d heading(std::cos(m.yaw), std::sin(m.yaw), 0.0);
  const double lead = heading.dot(right_stance.position - left_stance.position);  // >0: right ahead
  const double dir = command == WalkCommand::Forward ? 1.0 : -1.0;
  constexpr double kTie = 1e-3;  // m
  return dir * lead > kTie ? FootSide::Left : FootSide::Right;
}

std::vector<Footstep> FootstepGenerator::generate(WalkCommand command, const Footstep& left_stance,
                                                  const Footstep& right_stance) const {
  std::vector<Footstep> out;
  out.reserve(static_cast<std::size_t>(config_.num_steps) + 1);
  generate(command, left_stance, right_stance, out);
  return out;
}

void FootstepGenerator::increment(WalkCommand command, double& dx, double& dy, double& dyaw) const {
  dx = dy = dyaw = 0.0;
  switch (command) {
    case WalkCommand::Forward:
      dx = config_.step_length;
      break;
    case WalkCommand::Backward:
      dx = -config_.step_length;
      break;
    case WalkCommand::StrafeLeft:
      dy = config_.strafe_length;
      break;
    case WalkCommand::StrafeRight:
      dy = -config_.strafe_length;
      break;
    case WalkCommand::TurnLeft:
      dyaw = config_.turn_angle;
      break;
    case WalkCommand::TurnRight:
      dyaw = -config_.turn_angle;
      break;
    case WalkCommand::InPlace:
    case WalkCommand::Velocity:  // the increment comes from the velocity (PlanBuilder)
    case WalkCommand::Stop:
      break;
  }
}

void FootstepGenerator::generate(WalkCommand command, const Footstep& left_stance,
                                 const Footstep& right_stance, std::vector<Footstep>& out) const {
  double dx, dy, dyaw;
  increment(command, dx, dy, dyaw);
  generate_increments(dx, dy, dyaw, config_.num_steps,
                      first_swing(command, left_stance, right_stance), left_stance, right_stance,
                      out);
}

void FootstepGenerator::generate_increments(double dx, double dy, double dyaw, int n,
                                            FootSide first, const Footstep& left_stance,
                                            const Footstep& right_stance,
                                            std::vector<Footstep>& out) const {
  out.clear();
  MidFrame m = mid_frame(left_stance, right_stance);
  FootSide side = first;
  for (int i = 0; i < n; ++i) {
    m = advance(m, dx, dy, dyaw);
    out.push_back(nominal_foot(m, side, config_.step_width));
    side = other_side(side);
  }
  const bool moved = dx != 0.0 || dy != 0.0 || dyaw != 0.0;
  if (moved && n > 0) out.push_back(nominal_foot(m, side, config_.step_width));
}

FootSide FootstepGenerator::first_swing(double dx, double dy, double dyaw, const Footstep& left_stance,
                                        const Footstep& right_stance) const {
  constexpr double kEps = 1e-9;
  if (dy > kEps) return FootSide::Left;
  if (dy < -kEps) return FootSide::Right;
  if (dyaw > kEps) return FootSide::Left;
  if (dyaw < -kEps) return FootSide::Right;
  return first_swing(dx < 0.0 ? WalkCommand::Backward : WalkCommand::Forward, left_stance, right_stance);
}

void FootstepGenerator::generate_continuation(double dx, double dy, double dyaw, int n, const Footstep& landed,
                                              std::vector<Footstep>& out) const {
  generate_continuation(dx, dy, dyaw, n, landed, Eigen::Vector3d::Zero(), out);
}

void FootstepGenerator::generate_continuation(double dx, double dy, double dyaw, int n, const Footstep& landed,
                                              const Eigen::Vector3d& ground_normal,
                                              std::vector<Footstep>& out) const {
  generate_flat_continuation(dx, dy, dyaw, n, landed, out);
  if (ground_normal.isZero(0.0)) return;
  const Eigen::Vector3d nrm = ground_normal.normalized();
  for (Footstep& f : out) {  // onto the plane through the landed sole, tilted with it
    const Eigen::Vector3d d = f.position - landed.position;
    f.position.z() = landed.position.z() - (nrm.x() * d.x() + nrm.y() * d.y()) / nrm.z();
    // Sole z along the normal, sole x in the vertical plane of the footstep's heading (so the
    // heading, i.e. the yaw, stays the flat footstep's).
    const double yaw = yaw_of(f.orientation);
    const Eigen::Vector3d h(std::cos(yaw), std::sin(yaw), 0.0);
    const Eigen::Vector3d x = (nrm.z() * h - h.dot(nrm) * Eigen::Vector3d::UnitZ()).normalized();
    Eigen::Matrix3d R;
    R << x, nrm.cross(x), nrm;
    f.orientation = Eigen::Quaterniond(R);
  }
}

void FootstepGenerator::generate_flat_continuation(double dx, double dy, double dyaw, int n, const Footstep& landed,
                                                   std::vector<Footstep>& out) const {
  out.clear();
  // The body frame the landed foot was placed in: its sole pose minus the nominal lateral offset.
  const double yaw = yaw_of(landed.orientation);
  const double lateral = landed.side == FootSide::Left ? 0.5 * config_.step_width : -0.5 * config_.step_width;
  MidFrame m;
  m.x = landed.position.x() + std::sin(yaw) * lateral;
  m.y = landed.position.y() - std::cos(yaw) * lateral;
  m.z = landed.position.z();
  m.yaw = yaw;
  FootSide side = other_side(landed.side);
  for (int i = 0; i < n; ++i) {
    m = advance(m, dx, dy, dyaw);
    out.push_back(nominal_foot(m, side, config_.step_width));
    side = other_side(side);
  }
  out.push_back(nominal_foot(m, side, config_.step_width));  // closing step: feet side by side in M
}

}  // namespace rpc::planning
