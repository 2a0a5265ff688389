#include "rpc/model/centroidal.hpp"

#include "rpc/model/dynamics.hpp"
#include "rpc/model/kinematics.hpp"

namespace rpc::model {

namespace detail {

void composite_momentum_columns(const Model& model, Data& data) {
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = model.bodies()[b];
    for (int k = 0; k < body.nv; ++k) {
      const int j = body.idx_v + k;
      const Force F = data.Ycrb_W[b] * Motion(data.S_W.col(j).head<3>(), data.S_W.col(j).tail<3>());
      data.F_W.col(j) << F.f, F.n;
    }
  }
}

void centroidal_from_composite(const Model& model, Data& data,
                               const Eigen::Ref<const Eigen::VectorXd>& v) {
  const Inertia& Y = data.Ycrb_W[0];
  data.mass = Y.m;
  data.com_W = Y.com();
  const double inv_m = 1.0 / Y.m;
  for (int j = 0; j < model.nv(); ++j) {
    const Eigen::Vector3d f = data.F_W.col(j).head<3>();
    const Eigen::Vector3d n = data.F_W.col(j).tail<3>();
    data.J_com.col(j) = f * inv_m;
    data.A_g.col(j) << f, n - data.com_W.cross(f);
  }
  data.I_g.setZero();
  data.I_g.topLeftCorner<3, 3>() = Y.m * Eigen::Matrix3d::Identity();
  data.I_g.bottomRightCorner<3, 3>() = Y.inertia_about_com();
  if (v.size() == model.nv()) {
    data.h_g.noalias() = data.A_g * v;
    data.vcom_W = data.h_g.head<3>() * inv_m;
  }
}

}  // namespace detail

const Eigen::Vector3d& center_of_mass(const Model& model, Data& data,
                                      const Eigen::Ref<const Eigen::VectorXd>& q) {
  forward_kinematics(model, data, q);
  detail::world_inertias(model, data);
  Inertia total;
  for (int b = 0; b < model.num_bodies(); ++b) total += data.Y_W[b];
  data.mass = total.m;
  data.com_W = total.com();
  return data.com_W;
}

void center_of_mass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v) {
  forward_kinematics(model, data, q, v);
  detail::world_inertias(model, data);
  Inertia total;
  Eigen::Vector3d p_lin = Eigen::Vector3d::Zero();
  for (int b = 0; b < model.num_bodies(); ++b) {
    total += data.Y_W[b];
    p_lin += (data.Y_W[b] * data.V_WB[b]).f;
  }
  data.mass = total.m;
  data.com_W = total.com();
  data.vcom_W = p_lin / total.m;
}

const Matrix3Xd& jacobian_center_of_mass(const Model& model, Data& data,
                                         const Eigen::Ref<const Eigen::VectorXd>& q) {
  forward_kinematics(model, data, q);
  detail::world_inertias(model, data);
  detail::composite_inertias(model, data);
  detail::composite_momentum_columns(model, data);
  detail::centroidal_from_composite(model, data, Eigen::VectorXd());
  return data.J_com;
}

void centroidal_momentum(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& v) {
  forward_kinematics(model, data, q);
  detail::world_inertias(model, data);
  detail::composite_inertias(model, data);
  detail::composite_momentum_columns(model, data);
  detail::centroidal_from_composite(model, data, v);
}

}  // namespace rpc::model
