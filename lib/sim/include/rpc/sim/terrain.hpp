// Terrain: static boxes on the flat ground, built from a height profile along the world x axis
// (a ramp, a plateau, a step), the same geometry in both engines.
//
// A profile is a polyline of (x, z) points, x non-decreasing, z >= 0: the ground height is 0
// before the first point, linear between points, and the last point's height continues for
// `run_out` metres after it. Two points at the same x make a vertical step. Every segment above
// the ground becomes one box whose top face is the segment (a sloped segment is a box pitched
// about y), `width` wide, centred on y = `y`, reaching below z = 0.
//
// Sim config (config/sim/...; see sim_robot.hpp):
//   terrain:
//     profile: [[1.0, 0.0], [1.8, 0.07], [2.4, 0.07], [3.2, 0.0]]   # a 5 deg ramp up and down
//     width: 3.0          # [m] across (y), default 3
//     y: 0.0              # [m] centre line, default 0
//     run_out: 20.0       # [m] of the last height after the last point, default 20
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rpc::sim {

/// A static box: centre, half extents in its own frame, and its pitch about the world y axis
/// (positive pitch tilts the box's +x end down, as a right-handed rotation about y).
struct TerrainBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();
  double pitch = 0.0;
};

struct TerrainProfile {
  std::vector<Eigen::Vector2d> points;  ///< (x, z), x non-decreasing, z >= 0
  double width = 3.0;
  double y = 0.0;
  double run_out = 20.0;
  bool empty() const { return points.empty(); }
};

/// Throws std::invalid_argument naming the first offending point.
void validate(const TerrainProfile& profile);
/// The boxes of a valid profile (none for an empty one).
std::vector<TerrainBox> terrain_boxes(const TerrainProfile& profile);
/// Ground height at (x, y): the profile inside its width, 0 elsewhere (at a vertical step, the
/// higher side).
double terrain_height(const TerrainProfile& profile, double x, double y);

}  // namespace rpc::sim
