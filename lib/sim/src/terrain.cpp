#include "rpc/sim/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rpc::sim {

namespace {
constexpr double kBelowGround = 0.1;  // [m] every box reaches this far below z = 0
}  // namespace

void validate(const TerrainProfile& p) {
  if (!(p.width > 0.0) || !std::isfinite(p.width)) throw std::invalid_argument("terrain width must be > 0");
  if (!(p.run_out >= 0.0) || !std::isfinite(p.run_out) || !std::isfinite(p.y)) {
    throw std::invalid_argument("terrain run_out must be >= 0 and y finite");
  }
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    const Eigen::Vector2d& q = p.points[i];
    const std::string at = "terrain profile point " + std::to_string(i);
    if (!q.allFinite()) throw std::invalid_argument(at + " is not finite");
    if (q.y() < 0.0) throw std::invalid_argument(at + ": height below the ground (z < 0)");
    if (i > 0 && q.x() < p.points[i - 1].x()) throw std::invalid_argument(at + ": x decreases");
  }
}

std::vector<TerrainBox> terrain_boxes(const TerrainProfile& p) {
  validate(p);
  std::vector<TerrainBox> out;
  std::vector<Eigen::Vector2d> pts = p.points;
  if (!pts.empty() && pts.back().y() > 0.0 && p.run_out > 0.0) pts.emplace_back(pts.back().x() + p.run_out, pts.back().y());
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Eigen::Vector2d a = pts[i], b = pts[i + 1];
    const double dx = b.x() - a.x(), dz = b.y() - a.y();
    if (dx <= 0.0) continue;                   // a vertical step: the neighbours' faces make it
    if (a.y() == 0.0 && b.y() == 0.0) continue;  // the ground itself
    const double len = std::hypot(dx, dz);
    const double slope = std::atan2(dz, dx);   // rising towards +x
    const double half_depth = 0.5 * (std::max(a.y(), b.y()) + kBelowGround);
    // Top face = the segment: centre = its midpoint minus half the depth along the face normal.
    const Eigen::Vector2d mid = 0.5 * (a + b);
    const Eigen::Vector2d normal(-std::sin(slope), std::cos(slope));
    TerrainBox box;
    box.center = Eigen::Vector3d(mid.x() - half_depth * normal.x(), p.y, mid.y() - half_depth * normal.y());
    box.half_size = Eigen::Vector3d(0.5 * len, 0.5 * p.width, half_depth);
    box.pitch = -slope;  // R_y(-slope) turns +x into (cos, 0, sin) of the slope
    out.push_back(box);
  }
  return out;
}

double terrain_height(const TerrainProfile& p, double x, double y) {
  if (p.points.empty() || std::abs(y - p.y) > 0.5 * p.width) return 0.0;
  const auto& pts = p.points;
  if (x < pts.front().x()) return 0.0;
  if (x > pts.back().x()) return x <= pts.back().x() + p.run_out ? pts.back().y() : 0.0;
  double h = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Eigen::Vector2d a = pts[i], b = pts[i + 1];
    if (x < a.x() || x > b.x()) continue;
    const double z = b.x() > a.x() ? a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x()) : std::max(a.y(), b.y());
    h = std::max(h, z);
  }
  if (pts.size() == 1) h = x == pts.front().x() ? pts.front().y() : h;
  return h;
}

}  // namespace rpc::sim
