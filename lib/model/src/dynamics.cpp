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
  int first = 0;
  if (bodies[0].joint_type == JointType::kWeld) {  // never moves: a constant
    data.Y_W[0] = model.welded_root_inertia_W();
    data.Ycrb_W[0] = data.Y_W[0];
    first = 1;
  }
  for (int b = first; b < model.num_bodies(); ++b) {
    const Body& body = bodies[b];
    const SE3& X = data.X_WB[b];
    Inertia& Y = data.Y_W[b];
    // (m, m c, I_O) about the world origin: I_O = R I_c R' + m (|c|^2 I - c c').
    const Eigen::Vector3d c = X.act_point(body.com_B);
    const double m = body.mass;
    const double cc = c.squaredNorm();
    const Eigen::Matrix3d& R = X.R;
    const Eigen::Matrix3d& Ic = body.I_com_B;
    if (body.inertia_diagonal) {
      // R diag(d) R' = sum_k d_k r_k r_k' (r_k: columns of R), upper triangle.
      const Eigen::Vector3d d = Ic.diagonal();
      for (int i = 0; i < 3; ++i) {
        for (int j = i; j < 3; ++j) {
          const double v = d[0] * R(i, 0) * R(j, 0) + d[1] * R(i, 1) * R(j, 1) +
                           d[2] * R(i, 2) * R(j, 2) - m * c[i] * c[j] + (i == j ? m * cc : 0.0);
          Y.I_O(i, j) = v;
          Y.I_O(j, i) = v;
        }
      }
    } else {
      Eigen::Matrix3d RI;
      RI.noalias() = R * Ic;
      Y.I_O.noalias() = RI * R.transpose();
      Y.I_O.noalias() -= m * c * c.transpose();
      Y.I_O.diagonal().array() += m * cc;
    }
    Y.m = m;
    Y.h = m * c;
    data.Ycrb_W[b] = Y;  // composite_inertias starts from here
  }
}

void composite_inertias(const Model& model, Data& data) {
  const auto& bodies = model.bodies();
  for (int b = model.num_bodies() - 1; b > 0; --b) {
    const int parent = bodies[b].parent;
    if (parent >= 0) data.Ycrb_W[parent] += data.Ycrb_W[b];
  }
}

void mass_matrix_from_composite(const Model& model, Data& data) {
  // M(i, j) = S_i' Ycrb_j S_j for every ancestor dof i of j (the others are 0),
  // walking the dof_parent chain; raw column-major storage, 6-vectors fixed size.
  // Floating base: its six columns are S_b = [I, [p]x R; 0, R] (p, R: base pose),
  // so the base rows of any column are S_b' F = [f; R' (n - p x f)] in closed form.
  const auto& bodies = model.bodies();
  const std::vector<int>& dof_parent = model.dof_parent();
  const int nv = model.nv();
  const int nfb = model.floating_base() ? 6 : 0;
  const double* S = data.S_W.data();
  double* Fp = data.F_W.data();
  double* Mp = data.M.data();
  const SE3& X_W0 = data.X_WB[0];
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = bodies[b];
    const Inertia& Y = data.Ycrb_W[b];
    for (int k = 0; k < body.nv; ++k) {
      const int j = body.idx_v + k;
      // F_j = Ycrb S_j = [m v - h x w; I_O w + h x v], written out in scalars.
      const double* sj = S + 6 * j;
      double* F = Fp + 6 * j;
      const double vx = sj[0], vy = sj[1], vz = sj[2], wx = sj[3], wy = sj[4], wz = sj[5];
      const double hx = Y.h.x(), hy = Y.h.y(), hz = Y.h.z();
      const double* I = Y.I_O.data();  // symmetric
      const double f0 = Y.m * vx - (hy * wz - hz * wy);
      const double f1 = Y.m * vy - (hz * wx - hx * wz);
      const double f2 = Y.m * vz - (hx * wy - hy * wx);
      const double f3 = I[0] * wx + I[3] * wy + I[6] * wz + (hy * vz - hz * vy);
      const double f4 = I[1] * wx + I[4] * wy + I[7] * wz + (hz * vx - hx * vz);
      const double f5 = I[2] * wx + I[5] * wy + I[8] * wz + (hx * vy - hy * vx);
      F[0] = f0;
      F[1] = f1;
      F[2] = f2;
      F[3] = f3;
      F[4] = f4;
      F[5] = f5;
      const Eigen::Vector3d f(f0, f1, f2), n(f3, f4, f5);
      for (int i = j; i >= nfb; i = dof_parent[i]) {
        const double* si = S + 6 * i;
        const double m_ij =
            si[0] * f0 + si[1] * f1 + si[2] * f2 + si[3] * f3 + si[4] * f4 + si[5] * f5;
        Mp[i + nv * j] = m_ij;
        Mp[j + nv * i] = m_ij;
      }
      if (nfb > 0) {
        Eigen::Matrix<double, 6, 1> base;
        base.head<3>() = f;
        base.tail<3>().noalias() = X_W0.R.transpose() * (n - X_W0.p.cross(f));
        for (int r = 0; r < 6 && r <= j; ++r) {
          Mp[r + nv * j] = base[r];
          Mp[j + nv * r] = base[r];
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
  detail::kinematics_pass(model, data, q, nullptr, false);  // bodies only
  detail::world_inertias(model, data);
  detail::composite_inertias(model, data);
  detail::gravity_from_composite(model, data);
  return data.g;
}

const Eigen::MatrixXd& crba(const Model& model, Data& data,
                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::kinematics_pass(model, data, q, nullptr, false);  // bodies only: M needs no frames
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
