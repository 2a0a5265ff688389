#include "rpc/wbc/task.hpp"

#include <cassert>
#include <stdexcept>

namespace rpc::wbc {

Task::Task(std::string name, int dim, int pos_dim, int nv)
    : name_(std::move(name)), dim_(dim), pos_dim_(pos_dim) {
  if (dim < 1 || pos_dim < 0 || nv < 1) {
    throw std::invalid_argument("rpc::wbc::Task '" + name_ + "': bad sizes");
  }
  J_ = Eigen::MatrixXd::Zero(dim, nv);
  Jdot_v_ = Eigen::VectorXd::Zero(dim);
  pos_ = Eigen::VectorXd::Zero(pos_dim);
  vel_ = Eigen::VectorXd::Zero(dim);
  pos_err_ = Eigen::VectorXd::Zero(dim);
  vel_err_ = Eigen::VectorXd::Zero(dim);
  xddot_cmd_ = Eigen::VectorXd::Zero(dim);
  pos_des_ = Eigen::VectorXd::Zero(pos_dim);
  vel_des_ = Eigen::VectorXd::Zero(dim);
  acc_des_ = Eigen::VectorXd::Zero(dim);
  kp_ = Eigen::VectorXd::Zero(dim);
  kd_ = Eigen::VectorXd::Zero(dim);
  w_ = Eigen::VectorXd::Ones(dim);
}

void Task::update(const RobotSystem& robot, const VecRef& q, const VecRef& v) {
  assert(q.size() == robot.nq() && v.size() == robot.nv());
  compute(robot, q, v);
  vel_err_ = vel_des_ - vel_;
  xddot_cmd_ = acc_des_ + kp_.cwiseProduct(pos_err_) + kd_.cwiseProduct(vel_err_);
}

bool Task::set_kp(const VecRef& x) {
  if (x.size() != dim_) return false;
  kp_ = x;
  return true;
}
bool Task::set_kd(const VecRef& x) {
  if (x.size() != dim_) return false;
  kd_ = x;
  return true;
}
bool Task::set_weight(const VecRef& x) {
  if (x.size() != dim_) return false;
  w_ = x;
  return true;
}
bool Task::set_desired_pos(const VecRef& x) {
  if (x.size() != pos_dim_) return false;
  pos_des_ = x;
  return true;
}
bool Task::set_desired_vel(const VecRef& x) {
  if (x.size() != dim_) return false;
  vel_des_ = x;
  return true;
}
bool Task::set_desired_acc(const VecRef& x) {
  if (x.size() != dim_) return false;
  acc_des_ = x;
  return true;
}

}  // namespace rpc::wbc
