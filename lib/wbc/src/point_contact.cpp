#include "rpc/wbc/point_contact.hpp"

namespace rpc::wbc {

PointContact::PointContact(const rpc::model::RobotSystem& robot, std::string name,
                           const std::string& frame, double mu, double max_fz)
    : Contact(robot, std::move(name), frame, 3, kRows, mu, max_fz) {}

void PointContact::compute(const rpc::model::RobotSystem& robot) {
  Jc_ = robot.frame_jacobian(tracked_frame()).topRows<3>();
  Jc_dot_v_ = robot.frame_jdot_v(tracked_frame()).head<3>();
  Eigen::Matrix<double, kRows, 3> U_C;
  U_C << 0, 0, 1,  //
      -1, 0, mu_,  //
      1, 0, mu_,   //
      0, -1, mu_,  //
      0, 1, mu_,   //
      0, 0, -1;
  U_.noalias() = U_C * R_WC_.transpose();
  lower_.setZero();
}

}  // namespace rpc::wbc
