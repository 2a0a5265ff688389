#include "rpc/mpc/reference.hpp"

#include <cmath>

namespace rpc::mpc {

Eigen::Vector3d heading_displacement(const VelocityCommand& command, double yaw0, double tau) {
  const double a = command.yaw_rate, yaw1 = yaw0 + a * tau;
  double C = tau * std::cos(yaw0), S = tau * std::sin(yaw0);  // int cos, int sin
  if (std::abs(a * tau) > 1e-9) {
    C = (std::sin(yaw1) - std::sin(yaw0)) / a;
    S = (std::cos(yaw0) - std::cos(yaw1)) / a;
  }
  return Eigen::Vector3d(C * command.vx - S * command.vy, S * command.vx + C * command.vy, 0.0);
}

void fill_velocity_reference(const VelocityCommand& command, double height, MpcProblem& problem) {
  const double dt = problem.dt();
  const Eigen::Vector3d v_H(command.vx, command.vy, 0.0);
  const double yaw0 = problem.x0(kTheta + 2);
  const Eigen::Vector3d p0 = problem.x0.segment<3>(kPos);
  for (int k = 1; k <= problem.horizon(); ++k) {
    const double yaw = yaw0 + command.yaw_rate * k * dt;
    const Eigen::Vector3d p = p0 + heading_displacement(command, yaw0, k * dt);
    auto x = problem.x_ref.col(k - 1);
    x.segment<3>(kTheta) << 0.0, 0.0, yaw;
    x.segment<3>(kPos) << p.x(), p.y(), height;
    x.segment<3>(kOmega) << 0.0, 0.0, command.yaw_rate;
    x.segment<3>(kVel) = rotation_z(yaw) * v_H;
  }
}

void fill_fixed_inertia(const Eigen::Matrix3d& body_inertia, MpcProblem& problem) {
  for (int k = 0; k <= problem.horizon(); ++k) {
    const Eigen::Matrix3d Rz = rotation_z(problem.yaw(k));
    problem.inertia[static_cast<std::size_t>(k)].noalias() = Rz * body_inertia * Rz.transpose();
  }
}

}  // namespace rpc::mpc
