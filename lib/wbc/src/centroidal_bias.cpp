#include "rpc/wbc/centroidal_bias.hpp"

#include "rpc/model/spatial.hpp"

namespace rpc::wbc {

using rpc::model::Force;
using rpc::model::Motion;
using rpc::model::skew;

rpc::model::Vector6d centroidal_momentum_bias(const rpc::model::RobotSystem& robot) {
  const auto& data = robot.data();
  Force hdot_O;
  for (int b = 0; b < robot.model().num_bodies(); ++b) {
    const Motion& V = data.V_WB[b];
    const Force hb = data.Y_W[b] * V;
    hdot_O += data.Y_W[b] * data.A_WB_bias[b] + rpc::model::cross_force(V, hb);
  }
  rpc::model::Vector6d out;
  out.head<3>() = hdot_O.f;
  out.tail<3>() = hdot_O.n - data.com_W.cross(hdot_O.f);
  return out;
}

Eigen::Matrix3d centroidal_inertia_rate(const rpc::model::RobotSystem& robot) {
  const auto& data = robot.data();
  const auto& bodies = robot.model().bodies();
  Eigen::Matrix3d Idot = Eigen::Matrix3d::Zero();
  for (int b = 0; b < robot.model().num_bodies(); ++b) {
    const double m = bodies[b].mass;
    if (m <= 0.0) continue;
    const Motion& V = data.V_WB[b];
    const Eigen::Vector3d c = data.Y_W[b].com();
    const Eigen::Vector3d cdot = V.v + V.w.cross(c);
    const Eigen::Vector3d r = c - data.com_W;
    const Eigen::Vector3d rdot = cdot - data.vcom_W;
    const Eigen::Matrix3d I_W = data.Y_W[b].inertia_about_com();
    const Eigen::Matrix3d W = skew(V.w);
    Idot += W * I_W - I_W * W;
    Idot += m * (2.0 * r.dot(rdot) * Eigen::Matrix3d::Identity() - rdot * r.transpose() -
                 r * rdot.transpose());
  }
  return Idot;
}

}  // namespace rpc::wbc
