// A foot placement: sole frame pose in the world frame and which foot it is.
#pragma once

#include <Eigen/Geometry>

namespace rpc::planning {

enum class FootSide { Left, Right };

inline FootSide other_side(FootSide s) {
  return s == FootSide::Left ? FootSide::Right : FootSide::Left;
}

struct Footstep {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< sole centre, world, m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< sole -> world
  FootSide side = FootSide::Left;

  Footstep() = default;
  Footstep(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, FootSide s)
      : position(p), orientation(q), side(s) {}
};

}  // namespace rpc::planning
