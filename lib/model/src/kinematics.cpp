#include "rpc/model/kinematics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace rpc::model {

namespace {

/// R * Rot(axis e_k, angle with cos c, sin s), columns mixed in place of a
/// full product (R = R_WJ, the joint frame in the world).
void rotate_about_unit_axis(const Eigen::Matrix3d& R, int k, double c, double s,
                            Eigen::Matrix3d& out) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;  // Rot_k: e_i -> c e_i + s e_j, e_j -> -s e_i + c e_j
  out.col(k) = R.col(k);
  out.col(i) = c * R.col(i) + s * R.col(j);
  out.col(j) = c * R.col(j) - s * R.col(i);
}

/// Joint twist S qd and the bias Sdot qd + V x (S qd) term, world frame.
void joint_velocity(const Body& body, const Matrix6Xd& S_W,
                    const Eigen::Ref<const Eigen::VectorXd>& v, const Motion& V_parent, Motion& V_J,
                    Motion& bias) {
  if (body.nv == 1) {
    V_J = Motion(S_W.col(body.idx_v).head<3>(), S_W.col(body.idx_v).tail<3>()) * v[body.idx_v];
    bias = V_parent.cross(V_J);
  } else if (body.nv == 6) {
    // Free joint: translation columns are constant; d/dt of rotation columns
    // applied to w_B gives (v_W x w_W, 0).
    const Eigen::Vector3d v_W = v.segment<3>(body.idx_v);
    const Eigen::Vector3d w_W = S_W.block<3, 3>(3, body.idx_v + 3) * v.segment<3>(body.idx_v + 3);
    V_J = Motion(v_W + S_W.block<3, 3>(0, body.idx_v + 3) * v.segment<3>(body.idx_v + 3), w_W);
    bias = Motion(v_W.cross(w_W), Eigen::Vector3d::Zero());
  } else {
    V_J = Motion();
    bias = Motion();
  }
}

}  // namespace

namespace detail {

/// X_WB and the world-frame motion subspace column(s) S (6 per dof) of body b,
/// from the parent's pose X_WP (nullptr for the root) and q.
void body_pose(const Body& body, const SE3* X_WP, const Eigen::Ref<const Eigen::VectorXd>& q,
               SE3& X_WB, double* S) {
  switch (body.joint_type) {
    case JointType::kRevolute:
    case JointType::kPrismatic: {
      // Joint frame in the world: R_WJ = R_WP R_PJ, p_WJ = p_WP + R_WP p_PJ.
      Eigen::Matrix3d R_WJ;
      if (body.joint_rotation_identity) {
        R_WJ = X_WP->R;
      } else {
        R_WJ.noalias() = X_WP->R * body.X_PJ.R;
      }
      X_WB.p.noalias() = X_WP->R * body.X_PJ.p;
      X_WB.p += X_WP->p;
      const double qj = q[body.idx_q];
      Eigen::Vector3d a_W;  // joint axis in the world
      if (body.axis_index >= 0) {
        a_W = body.axis_sign * R_WJ.col(body.axis_index);
      } else {
        a_W.noalias() = R_WJ * body.axis;
      }
      if (body.joint_type == JointType::kRevolute) {
        double sn, cs;
        detail::sin_cos(qj, sn, cs);
        if (body.axis_index >= 0) {
          rotate_about_unit_axis(R_WJ, body.axis_index, cs, body.axis_sign * sn, X_WB.R);
        } else {  // Rodrigues: R_J = c I + s [a]x + (1 - c) a a'
          const Eigen::Vector3d& a = body.axis;
          Eigen::Matrix3d R_J;
          R_J << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
          R_J *= sn;
          R_J.noalias() += (1.0 - cs) * a * a.transpose();
          R_J.diagonal().array() += cs;
          X_WB.R.noalias() = R_WJ * R_J;
        }
        const Eigen::Vector3d v = X_WB.p.cross(a_W);
        S[0] = v.x();
        S[1] = v.y();
        S[2] = v.z();
        S[3] = a_W.x();
        S[4] = a_W.y();
        S[5] = a_W.z();
      } else {
        X_WB.R = R_WJ;
        X_WB.p += a_W * qj;
        S[0] = a_W.x();
        S[1] = a_W.y();
        S[2] = a_W.z();
        S[3] = S[4] = S[5] = 0.0;
      }
      break;
    }
    case JointType::kFree: {
      const Eigen::Quaterniond quat(q[body.idx_q + 3], q[body.idx_q + 4], q[body.idx_q + 5],
                                    q[body.idx_q + 6]);
      X_WB.R = quat.normalized().toRotationMatrix();
      X_WB.p = q.segment<3>(body.idx_q);
      // Translation dofs: world axes. Rotation dofs: body axes through the origin.
      Eigen::Map<Eigen::Matrix<double, 6, 6>> S6(S);
      S6.leftCols<3>() << Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Zero();
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d r = X_WB.R.col(k);
        S6.col(3 + k) << X_WB.p.cross(r), r;
      }
      break;
    }
    case JointType::kWeld:
    default:
      X_WB = X_WP == nullptr ? body.X_PJ : *X_WP * body.X_PJ;
      break;
  }
}


void sin_cos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {  // large or NaN: the library's full range reduction
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // x = k pi/2 + r, |r| <= pi/4, with pi/2 split in three parts (Cody-Waite;
  // the first two have 33 significant bits, so k * part is exact for |k| < 2^20).
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2_1 = 1.57079632673412561417e+00;
  constexpr double kPio2_2 = 6.07710050630396597660e-11;
  constexpr double kPio2_3 = 2.02226624879595063154e-21;
  const double k = std::nearbyint(x * kTwoOverPi);
  const double r = ((x - k * kPio2_1) - k * kPio2_2) - k * kPio2_3;
  const double z = r * r;
  // Taylor series to r^15 / r^18: truncation < 7e-17 |sin r| and 3e-21 on |r| <= pi/4.
  const double sr =
      r + r * z *
              (-1.0 / 6 +
               z * (1.0 / 120 +
                    z * (-1.0 / 5040 +
                         z * (1.0 / 362880 +
                              z * (-1.0 / 39916800 +
                                   z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0)))))));
  const double cr =
      1.0 +
      z * (-0.5 +
           z * (1.0 / 24 +
                z * (-1.0 / 720 +
                     z * (1.0 / 40320 +
                          z * (-1.0 / 3628800 +
                               z * (1.0 / 479001600.0 +
                                    z * (-1.0 / 87178291200.0 +
                                         z * (1.0 / 20922789888000.0 +
                                              z * (-1.0 / 6402373705728000.0)))))))));
  switch (static_cast<long long>(k) & 3) {
    case 0:
      s = sr;
      c = cr;
      break;
    case 1:
      s = cr;
      c = -sr;
      break;
    case 2:
      s = -sr;
      c = -cr;
      break;
    default:
      s = -cr;
      c = sr;
      break;
  }
}

void kinematics_pass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>* v, bool frames_too) {
  assert(q.size() == model.nq());
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  double* S = data.S_W.data();
  for (int b = 0; b < nb; ++b) {
    const Body& body = bodies[b];
    body_pose(body, body.parent < 0 ? nullptr : &data.X_WB[body.parent], q, data.X_WB[b],
              S + 6 * body.idx_v);
    if (v != nullptr) {
      const Motion V_parent = body.parent < 0 ? Motion() : data.V_WB[body.parent];
      const Motion A_parent = body.parent < 0 ? Motion() : data.A_WB_bias[body.parent];
      Motion V_J, bias;
      joint_velocity(body, data.S_W, *v, V_parent, V_J, bias);
      data.V_WB[b] = V_parent + V_J;
      data.A_WB_bias[b] = A_parent + bias;
    }
  }
  if (!frames_too) return;
  const auto& frames = model.frames();
  for (int f = 0; f < model.num_frames(); ++f) {
    const Frame& fr = frames[f];
    const SE3& X_WB = data.X_WB[fr.body];
    SE3& X_WF = data.X_WF[f];
    if (fr.rotation_identity && fr.X_BF.p.isZero(0.0)) {  // the body's own link frame
      X_WF = X_WB;
      continue;
    }
    if (fr.rotation_identity) {
      X_WF.R = X_WB.R;
    } else {
      X_WF.R.noalias() = X_WB.R * fr.X_BF.R;
    }
    X_WF.p.noalias() = X_WB.R * fr.X_BF.p;
    X_WF.p += X_WB.p;
  }
}

}  // namespace detail

void forward_kinematics(const Model& model, Data& data,
                        const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::kinematics_pass(model, data, q, nullptr);
}

void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v) {
  assert(v.size() == model.nv());
  detail::kinematics_pass(model, data, q, &v);
}

void frame_jacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                    Eigen::Ref<Eigen::MatrixXd> J) {
  assert(J.rows() == 6 && J.cols() == model.nv());
  const Frame& fr = model.frames()[frame];
  const SE3& X_WF = data.X_WF[frame];
  const Eigen::Vector3d& p = X_WF.p;
  const bool local = rf == ReferenceFrame::kLocal;
  const Eigen::Matrix3d R_FW = X_WF.R.transpose();
  if (J.outerStride() == 6) {
    std::fill_n(J.data(), 6 * J.cols(), 0.0);  // contiguous: one linear fill
  } else {
    J.setZero();
  }
  for (int b = fr.body; b >= 0; b = model.bodies()[b].parent) {
    const Body& body = model.bodies()[b];
    for (int c = body.idx_v; c < body.idx_v + body.nv; ++c) {
      // Column of the point velocity at p: v_O + w x p.
      const double* s = data.S_W.data() + 6 * c;
      Eigen::Vector3d lin(s[0] + s[4] * p.z() - s[5] * p.y(), s[1] + s[5] * p.x() - s[3] * p.z(),
                          s[2] + s[3] * p.y() - s[4] * p.x());
      Eigen::Vector3d w(s[3], s[4], s[5]);
      if (local) {
        lin = R_FW * lin;
        w = R_FW * w;
      }
      J.block<3, 1>(0, c) = lin;
      J.block<3, 1>(3, c) = w;
    }
  }
}

Vector6d frame_velocity(const Model& model, const Data& data, int frame, ReferenceFrame rf) {
  const SE3& X_WF = data.X_WF[frame];
  const Motion& V = data.V_WB[model.frames()[frame].body];
  const Eigen::Vector3d v_p = V.v + V.w.cross(X_WF.p);
  Vector6d out;
  if (rf == ReferenceFrame::kLocal) {
    out << X_WF.R.transpose() * v_p, X_WF.R.transpose() * V.w;
  } else {
    out << v_p, V.w;
  }
  return out;
}

Vector6d frame_jdot_v(const Model& model, const Data& data, int frame, ReferenceFrame rf) {
  const SE3& X_WF = data.X_WF[frame];
  const int b = model.frames()[frame].body;
  const Motion& V = data.V_WB[b];
  const Motion& A = data.A_WB_bias[b];
  // Point p fixed to the body: pddot = a_O + alpha x p + w x pdot, pdot = v_O + w x p.
  const Eigen::Vector3d v_p = V.v + V.w.cross(X_WF.p);
  const Eigen::Vector3d a_p = A.v + A.w.cross(X_WF.p) + V.w.cross(v_p);
  Vector6d out;
  if (rf == ReferenceFrame::kLocal) {
    out << X_WF.R.transpose() * a_p, X_WF.R.transpose() * A.w;
  } else {
    out << a_p, A.w;
  }
  return out;
}

void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
               Eigen::Ref<Eigen::VectorXd> q_out) {
  assert(q.size() == model.nq() && v.size() == model.nv() && q_out.size() == model.nq());
  int q0 = 0;
  int v0 = 0;
  if (model.floating_base()) {
    const Eigen::Quaterniond quat(q[3], q[4], q[5], q[6]);
    const Eigen::Vector3d dtheta = v.segment<3>(3) * dt;
    const double angle = dtheta.norm();
    Eigen::Quaterniond dquat = Eigen::Quaterniond::Identity();
    if (angle > 0.0) dquat = Eigen::Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle));
    const Eigen::Quaterniond out = (quat.normalized() * dquat).normalized();
    q_out.head<3>() = q.head<3>() + v.head<3>() * dt;
    q_out[3] = out.w();
    q_out[4] = out.x();
    q_out[5] = out.y();
    q_out[6] = out.z();
    q0 = 7;
    v0 = 6;
  }
  q_out.tail(model.nq() - q0) = q.tail(model.nq() - q0) + v.tail(model.nv() - v0) * dt;
}

Eigen::VectorXd neutral_configuration(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  if (model.floating_base()) q[3] = 1.0;
  for (const Joint& j : model.joints()) {
    q[j.idx_q] = std::clamp(0.0, j.lower, j.upper);
  }
  return q;
}

}  // namespace rpc::model
