#include "rpc/wbc/internal_constraint.hpp"

namespace rpc::wbc {

InternalConstraint::InternalConstraint(std::string name, int dim, int nv)
    : J_(Eigen::MatrixXd::Zero(dim, nv)),
      Jdot_v_(Eigen::VectorXd::Zero(dim)),
      name_(std::move(name)) {}

}  // namespace rpc::wbc
