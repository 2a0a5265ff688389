// InternalConstraint: a holonomic constraint between joint coordinates
// (closed kinematic loops, coupled joints):  J_int qddot + Jdot_int v = 0.
// Its constraint force lambda enters the dynamics as + J_int^T lambda.
// Contract: J_int has zero floating-base columns (it only couples joints), so the
// floating-base rows of the dynamics do not contain lambda; see
// InternalForceProjection for how the WBCs eliminate lambda.
// Real-time safety: update() never allocates.
#pragma once

#include <Eigen/Core>
#include <string>

#include "rpc/model/robot_system.hpp"

namespace rpc::wbc {

class InternalConstraint {
 public:
  InternalConstraint(std::string name, int dim, int nv);
  virtual ~InternalConstraint() = default;
  InternalConstraint(const InternalConstraint&) = delete;
  InternalConstraint& operator=(const InternalConstraint&) = delete;

  /// Precondition: robot.update(q, v).
  virtual void update(const rpc::model::RobotSystem& robot) = 0;

  const std::string& name() const { return name_; }
  int dim() const { return static_cast<int>(J_.rows()); }
  const Eigen::MatrixXd& jacobian() const { return J_; }
  const Eigen::VectorXd& jdot_v() const { return Jdot_v_; }

 protected:
  Eigen::MatrixXd J_;
  Eigen::VectorXd Jdot_v_;

 private:
  std::string name_;
};

}  // namespace rpc::wbc
