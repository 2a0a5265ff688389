#include "rpc/model/dynamics.hpp"

#include <cassert>

#include "rpc/model/centroidal.hpp"
#include "rpc/model/kinematics.hpp"

namespace rpc::model {

namespace {

Motion column(const Matrix6Xd& S, int c) { return {S.col(c).head<3>(), S.col(c).tail<3>()}; }

Motion gravity_acceleration(const Model& model) {
  // Fictitious upward acceleration of the world replaces the gravity forces.
  return {-model.gravity(), Eigen::Vector3d::Zero()};
}

}  // namespace

namespace detail {

void world_inertias(const Model& model, Data& data) {
  const auto& bodies = model.bodies();
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = bodies[b];
    const SE3& X = data.X_WB[b];
    data.Y_W[b] =
        Inertia::from_com(body.mass, X.act_point(body.com_B), X.R * body.I_com_B * X.R.transpose());
  }
}

void composite_inertias(const Model& model, Data& data) {
  const auto& bodies = model.bodies();
  for (int b = 0; b < model.num_bodies(); ++b) data.Ycrb_W[b] = data.Y_W[b];
  for (int b = model.num_bodies() - 1; b > 0; --b) {
    const int parent = bodies[b].parent;
    if (parent >= 0) data.Ycrb_W[parent] += data.Ycrb_W[b];
  }
}

void mass_matrix_from_composite(const Model& model, Data& data) {
  const auto& bodies = model.bodies();
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = bodies[b];
    for (int k = 0; k < body.nv; ++k) {
      const int j = body.idx_v + k;
      const Force F = data.Ycrb_W[b] * column(data.S_W, j);
      data.F_W.col(j) << F.f, F.n;
      for (int a = b; a >= 0; a = bodies[a].parent) {
        const Body& anc = bodies[a];
        for (int l = 0; l < anc.nv; ++l) {
          const int i = anc.idx_v + l;
          const double m_ij = data.S_W.col(i).dot(data.F_W.col(j));
          data.M(i, j) = m_ij;
          data.M(j, i) = m_ij;
        }
      }
    }
  }
}

void gravity_from_composite(const Model& model, Data& data) {
  const Motion a0 = gravity_acceleration(model);
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = model.bodies()[b];
    if (body.nv == 0) continue;
    const Force f = data.Ycrb_W[b] * a0;
    for (int k = 0; k < body.nv; ++k) {
      data.g[body.idx_v + k] = f.dot(column(data.S_W, body.idx_v + k));
    }
  }
}

void rnea_backward(const Model& model, Data& data, Eigen::VectorXd& tau) {
  const auto& bodies = model.bodies();
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Inertia& Y = data.Y_W[b];
    data.f_W[b] = Y * data.A_W[b] + cross_force(data.V_WB[b], Y * data.V_WB[b]);
  }
  for (int b = model.num_bodies() - 1; b >= 0; --b) {
    const Body& body = bodies[b];
    for (int k = 0; k < body.nv; ++k) {
      tau[body.idx_v + k] = data.f_W[b].dot(column(data.S_W, body.idx_v + k));
    }
    if (body.parent >= 0) data.f_W[body.parent] += data.f_W[b];
  }
}

}  // namespace detail

const Eigen::VectorXd& rnea(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v,
                            const Eigen::Ref<const Eigen::VectorXd>& a) {
  assert(a.size() == model.nv());
  forward_kinematics(model, data, q, v);
  detail::world_inertias(model, data);
  const Motion a0 = gravity_acceleration(model);
  const auto& bodies = model.bodies();
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = bodies[b];
    // A = A_parent + S a + bias; with bias accumulated in A_WB_bias this is
    // A_WB_bias + a0 + sum over the ancestors of S a.
    Motion Sa;
    for (int k = 0; k < body.nv; ++k) Sa += column(data.S_W, body.idx_v + k) * a[body.idx_v + k];
    const Motion A_parent_qdd = body.parent < 0 ? Motion() : data.A_W[body.parent];
    data.A_W[b] = A_parent_qdd + Sa;
  }
  for (int b = 0; b < model.num_bodies(); ++b) data.A_W[b] += data.A_WB_bias[b] + a0;
  detail::rnea_backward(model, data, data.tau);
  return data.tau;
}

const Eigen::VectorXd& nonlinear_effects(const Model& model, Data& data,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& v) {
  forward_kinematics(model, data, q, v);
  detail::world_inertias(model, data);
  const Motion a0 = gravity_acceleration(model);
  for (int b = 0; b < model.num_bodies(); ++b) data.A_W[b] = data.A_WB_bias[b] + a0;
  detail::rnea_backward(model, data, data.nle);
  return data.nle;
}

const Eigen::VectorXd& generalized_gravity(const Model& model, Data& data,
                                           const Eigen::Ref<const Eigen::VectorXd>& q) {
  forward_kinematics(model, data, q);
  detail::world_inertias(model, data);
  detail::composite_inertias(model, data);
  detail::gravity_from_composite(model, data);
  return data.g;
}

const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  forward_kinematics(model, data, q);
  detail::world_inertias(model, data);
  detail::composite_inertias(model, data);
  detail::mass_matrix_from_composite(model, data);
  return data.M;
}

void compute_all_terms(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v) {
  forward_kinematics(model, data, q, v);
  detail::world_inertias(model, data);
  const Motion a0 = gravity_acceleration(model);
  for (int b = 0; b < model.num_bodies(); ++b) data.A_W[b] = data.A_WB_bias[b] + a0;
  detail::rnea_backward(model, data, data.nle);
  detail::composite_inertias(model, data);
  detail::mass_matrix_from_composite(model, data);
  detail::gravity_from_composite(model, data);
  detail::centroidal_from_composite(model, data, v);
}

}  // namespace rpc::model
