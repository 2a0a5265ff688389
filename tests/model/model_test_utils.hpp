// Shared helpers for the rpc::model tests: robot list, seeded random states,
// relative errors.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "rpc/model/model.hpp"

namespace rpc::model::test {

struct RobotCase {
  std::string name;
  std::string urdf;  ///< absolute path
  BaseType base;
};

/// gtest prints parameters with this (the robot name instead of raw bytes).
inline void PrintTo(const RobotCase& c, std::ostream* os) { *os << c.name; }

inline std::vector<RobotCase> robot_cases() {
  const std::string dir = std::string(RPC_SOURCE_DIR) + "/config/robots/";
  return {{"humanoid", dir + "humanoid/humanoid.urdf", BaseType::kFloating},
          {"quadruped", dir + "quadruped/quadruped.urdf", BaseType::kFloating},
          {"arm", dir + "arm/arm.urdf", BaseType::kFixed}};
}

/// The URDFs written for the URDF-support tests (tests/model/urdf, gen_urdfs.py):
/// mimic couplings, massless links, fixed-child mass, continuous joints, meshes
/// and a 60-DoF tree.
inline std::vector<RobotCase> test_urdf_cases() {
  const std::string dir = std::string(RPC_SOURCE_DIR) + "/tests/model/urdf/";
  return {{"mimic_gripper", dir + "mimic_gripper.urdf", BaseType::kFixed},
          {"prismatic_mimic_gripper", dir + "prismatic_mimic_gripper.urdf", BaseType::kFixed},
          {"massless_links", dir + "massless_links.urdf", BaseType::kFloating},
          {"meshes", dir + "meshes.urdf", BaseType::kFixed},
          {"tree60", dir + "tree60.urdf", BaseType::kFloating}};
}

/// Random configuration: joints uniform within their limits (continuous joints
/// in [-pi, pi]), base position in [-1, 1]^3, uniformly random base orientation.
inline Eigen::VectorXd random_q(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  if (model.floating_base()) {
    q.head<3>() << u(rng), u(rng), u(rng);
    Eigen::Vector4d quat(n(rng), n(rng), n(rng), n(rng));
    q.segment<4>(3) = quat.normalized();
  }
  for (const Joint& j : model.joints()) {
    const double lo = std::isfinite(j.lower) ? j.lower : -M_PI;
    const double hi = std::isfinite(j.upper) ? j.upper : M_PI;
    q[j.idx_q] = lo + (hi - lo) * 0.5 * (u(rng) + 1.0);
  }
  return q;
}

/// Random vector with entries uniform in [-scale, scale].
inline Eigen::VectorXd random_vec(int n, double scale, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

/// Norm-wise relative error ||a - b|| / max(1, ||b||) (Frobenius). The floor of 1
/// (in the SI units of the quantity) keeps near-zero references (e.g. a bias
/// force that vanishes at rest) from turning round-off into large ratios.
template <typename A, typename B>
double rel_err(const A& a, const B& b) {
  return (a - b).norm() / std::max(1.0, static_cast<double>(b.norm()));
}

}  // namespace rpc::model::test
