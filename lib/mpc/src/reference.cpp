#include "rpc/mpc/reference.hpp"

namespace rpc::mpc {

void fill_velocity_reference(const VelocityCommand& command, double height, MpcProblem& problem) {
  const double dt = problem.dt();
  const Eigen::Vector3d v_H(command.vx, command.vy, 0.0);
  const double yaw0 = problem.x0(kTheta + 2);
  Eigen::Vector3d p = problem.x0.segment<3>(kPos);
  for (int k = 1; k <= problem.horizon(); ++k) {
    const double yaw = yaw0 + command.yaw_rate * k * dt;
    p += dt * rotation_z(yaw - 0.5 * command.yaw_rate * dt) * v_H;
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
