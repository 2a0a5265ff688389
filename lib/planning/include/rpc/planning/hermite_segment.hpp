// A cubic Hermite piece (end positions and velocities) for transporting trajectories,
// e.g. inside LOCOMOTION_PLAN. Evaluate with rpc::interp::HermiteCurveVec<3>(t0, t1, p0, v0,
// p1, v1). Units: s, m, m/s.
#pragma once

#include <Eigen/Core>

namespace rpc::planning {

struct HermiteSegment {
  double t0 = 0.0, t1 = 0.0;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), v0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero(), v1 = Eigen::Vector3d::Zero();
};

}  // namespace rpc::planning
