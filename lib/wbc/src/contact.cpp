#include "rpc/wbc/contact.hpp"

#include <stdexcept>

namespace rpc::wbc {

Contact::Contact(const rpc::model::RobotSystem& robot, std::string name, const std::string& frame,
                 int dim, int num_rows, double mu, double max_fz)
    : mu_(mu),
      name_(std::move(name)),
      frame_(robot.tracked_index(frame)),
      dim_(dim),
      max_fz_(max_fz) {
  if (!(mu > 0.0) || !(max_fz >= 0.0)) {
    throw std::invalid_argument("rpc::wbc::Contact '" + name_ + "': need mu > 0 and max_fz >= 0");
  }
  Jc_ = Eigen::MatrixXd::Zero(dim, robot.nv());
  Jc_dot_v_ = Eigen::VectorXd::Zero(dim);
  U_ = Eigen::MatrixXd::Zero(num_rows, dim);
  lower_ = Eigen::VectorXd::Zero(num_rows);
  F_des_ = Eigen::VectorXd::Zero(dim);
}

void Contact::update(const rpc::model::RobotSystem& robot) {
  compute(robot);
  lower_(lower_.size() - 1) = -max_fz_;
}

void Contact::set_max_normal_force(double fz_max) { max_fz_ = fz_max > 0.0 ? fz_max : 0.0; }

void Contact::set_friction(double mu) {
  if (mu > 0.0) mu_ = mu;
}

bool Contact::set_desired_force(const Eigen::Ref<const Eigen::VectorXd>& f) {
  if (f.size() != dim_) return false;
  F_des_ = f;
  return true;
}

}  // namespace rpc::wbc
