#include "rpc/model/kinematics.hpp"

#include <algorithm>
#include <cassert>

namespace rpc::model {

namespace {

/// Pose of body b in its parent body frame for joint position(s) at q.
SE3 joint_placement(const Body& body, const Eigen::Ref<const Eigen::VectorXd>& q) {
  switch (body.joint_type) {
    case JointType::kRevolute: {
      const Eigen::Matrix3d R_J = Eigen::AngleAxisd(q[body.idx_q], body.axis).toRotationMatrix();
      return {body.X_PJ.R * R_J, body.X_PJ.p};
    }
    case JointType::kPrismatic:
      return {body.X_PJ.R, body.X_PJ.p + body.X_PJ.R * (body.axis * q[body.idx_q])};
    case JointType::kFree: {
      const Eigen::Quaterniond quat(q[body.idx_q + 3], q[body.idx_q + 4], q[body.idx_q + 5],
                                    q[body.idx_q + 6]);
      return {quat.normalized().toRotationMatrix(), q.segment<3>(body.idx_q)};
    }
    case JointType::kWeld:
    default:
      return body.X_PJ;
  }
}

/// Writes the world-frame motion subspace columns of body b into S_W.
void motion_subspace(const Body& body, const SE3& X_WB, Matrix6Xd& S_W) {
  const int c = body.idx_v;
  switch (body.joint_type) {
    case JointType::kRevolute: {
      const Eigen::Vector3d w = X_WB.R * body.axis;
      S_W.col(c) << X_WB.p.cross(w), w;
      break;
    }
    case JointType::kPrismatic:
      S_W.col(c) << X_WB.R * body.axis, Eigen::Vector3d::Zero();
      break;
    case JointType::kFree:
      // Translation dofs: world axes. Rotation dofs: body axes through the origin.
      S_W.block<3, 3>(0, c).setIdentity();
      S_W.block<3, 3>(3, c).setZero();
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d r = X_WB.R.col(k);
        S_W.col(c + 3 + k) << X_WB.p.cross(r), r;
      }
      break;
    case JointType::kWeld:
    default:
      break;
  }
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

void kinematics_pass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>* v) {
  assert(q.size() == model.nq());
  const auto& bodies = model.bodies();
  const int nb = model.num_bodies();
  for (int b = 0; b < nb; ++b) {
    const Body& body = bodies[b];
    const SE3 X_PB = joint_placement(body, q);
    data.X_WB[b] = body.parent < 0 ? X_PB : data.X_WB[body.parent] * X_PB;
    motion_subspace(body, data.X_WB[b], data.S_W);
    if (v != nullptr) {
      const Motion V_parent = body.parent < 0 ? Motion() : data.V_WB[body.parent];
      const Motion A_parent = body.parent < 0 ? Motion() : data.A_WB_bias[body.parent];
      Motion V_J, bias;
      joint_velocity(body, data.S_W, *v, V_parent, V_J, bias);
      data.V_WB[b] = V_parent + V_J;
      data.A_WB_bias[b] = A_parent + bias;
    }
  }
  const auto& frames = model.frames();
  for (int f = 0; f < model.num_frames(); ++f) {
    data.X_WF[f] = data.X_WB[frames[f].body] * frames[f].X_BF;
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
