// OdeBackend runtime: set_state, step and the readings. Construction lives in
// ode_backend_build.cpp; the contract is in ode_backend.hpp.
#include <cassert>
#include <cmath>
#include <stdexcept>

#include "ode_backend_detail.hpp"
#include "rpc/model/kinematics.hpp"

namespace rpc::sim {

using ode_detail::to_eigen;
using ode_detail::to_eigen_rotation;
using ode_detail::to_ode_rotation;
using rpc::model::SE3;

SE3 OdeBackend::link_pose(int body) const {
  const BodySlot& slot = bodies_[body];
  if (slot.id == nullptr) return SE3();  // welded root: at the world identity
  const Eigen::Matrix3d R = to_eigen_rotation(dBodyGetRotation(slot.id));
  return {R, to_eigen(dBodyGetPosition(slot.id)) - R * slot.com_B};
}

void OdeBackend::set_state(const BaseState& base, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd) {
  if (q.size() != num_joints() || qd.size() != num_joints()) {
    throw std::invalid_argument("OdeBackend::set_state: q and qd need " +
                                std::to_string(num_joints()) + " entries");
  }
  if (model_.floating_base()) {
    const Eigen::Quaterniond quat = base.quat_WB.normalized();
    q_model_.head<3>() = base.pos_W;
    q_model_.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
    v_model_.head<3>() = base.lin_vel_W;
    v_model_.segment<3>(3) = quat.toRotationMatrix().transpose() * base.ang_vel_W;  // w_B
  }
  for (int j = 0; j < num_joints(); ++j) {
    q_model_[model_.joints()[j].idx_q] = q[j];
    v_model_[model_.joints()[j].idx_v] = qd[j];
  }
  q_joint_ = q;
  rpc::model::forward_kinematics(model_, data_, q_model_, v_model_);
  for (int b = 0; b < model_.num_bodies(); ++b) {
    const BodySlot& slot = bodies_[b];
    if (slot.id == nullptr) continue;
    const SE3& X_WB = data_.X_WB[b];
    const Eigen::Vector3d c_W = X_WB.act_point(slot.com_B);
    // V_WB is the twist at the world origin: the CoM moves with v + w x c.
    const rpc::model::Motion& V = data_.V_WB[b];
    const Eigen::Vector3d vc_W = V.v + V.w.cross(c_W);
    dMatrix3 R;
    to_ode_rotation(X_WB.R, R);
    dBodySetPosition(slot.id, c_W.x(), c_W.y(), c_W.z());
    dBodySetRotation(slot.id, R);
    dBodySetLinearVel(slot.id, vc_W.x(), vc_W.y(), vc_W.z());
    dBodySetAngularVel(slot.id, V.w.x(), V.w.y(), V.w.z());
    dBodySetForce(slot.id, 0.0, 0.0, 0.0);
    dBodySetTorque(slot.id, 0.0, 0.0, 0.0);
  }
  // The transmission joints keep internal angle bookkeeping: rebuild them at
  // the new configuration.
  destroy_couplings();
  build_couplings();
  dJointGroupEmpty(contact_group_);
  num_contacts_ = 0;
  non_foot_contacts_ = 0;
  for (FootReading& f : foot_readings_) f = FootReading{};
  time_ = 0.0;
  imu_vel_prev_W_ = imu_point_velocity();
  imu_acc_W_.setZero();
}

void OdeBackend::step(const Eigen::VectorXd& tau) {
  assert(tau.size() == num_joints());
  dJointGroupEmpty(contact_group_);
  collide_with_ground();
  apply_joint_torques(tau);
  update_passive_rows();
  apply_external_wrenches();
  imu_vel_prev_W_ = imu_point_velocity();
  dWorldStep(world_, spec_.timestep);
  time_ += spec_.timestep;
  imu_acc_W_ = (imu_point_velocity() - imu_vel_prev_W_) / spec_.timestep;
  update_contact_readings();
  unwrap_hinge_angles();
}

void OdeBackend::unwrap_hinge_angles() {
  // ODE's hinge angle lives in (-pi, pi]; a joint moves far less than pi per
  // step, so adding the wrapped increment keeps q continuous beyond +-pi.
  for (int j = 0; j < num_joints(); ++j) {
    const JointSlot& slot = joints_[j];
    const double pos = slot.ode_position();
    q_joint_[j] = slot.prismatic
                      ? pos
                      : q_joint_[j] + std::remainder(pos + slot.angle_offset - q_joint_[j], 2.0 * M_PI);
  }
}

void OdeBackend::collide_with_ground() {
  ContactPool& pool = *contacts_;
  const double erp = contact_erp(spec_.timestep);
  const double cfm = contact_cfm(spec_.timestep);
  int n = 0;
  const auto collide = [&](const GeomSlot& g, dxGeom* piece) {
    // Capacity is kMaxContactsPerGeom per geom and ground piece, so this never overflows.
    const int k = dCollide(g.id, piece, kMaxContactsPerGeom, &pool.contact[n].geom, sizeof(dContact));
    for (int i = n; i < n + k; ++i) {
      dContact& c = pool.contact[i];
      c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c.surface.mu = spec_.ground_friction;
      c.surface.soft_erp = erp;
      c.surface.soft_cfm = cfm;
      dJointID joint = dJointCreateContact(world_, contact_group_, &c);
      // dCollide(robot, ground): the normal pushes the robot geom (body 1).
      dJointAttach(joint, bodies_[g.body].id, nullptr);
      dJointSetFeedback(joint, &pool.feedback[i]);
      pool.body[i] = g.body;
    }
    n += k;
  };
  for (const GeomSlot& g : geoms_) {
    collide(g, ground_);
    if (terrain_.empty()) continue;
    double a[6];
    dGeomGetAABB(g.id, a);
    for (std::size_t t = 0; t < terrain_.size(); ++t) {
      const std::array<double, 6>& b = terrain_aabb_[t];
      if (a[0] > b[1] || a[1] < b[0] || a[2] > b[3] || a[3] < b[2] || a[4] > b[5] || a[5] < b[4]) continue;
      collide(g, terrain_[t]);
    }
  }
  num_contacts_ = n;
}

void OdeBackend::apply_joint_torques(const Eigen::VectorXd& tau) {
  for (int j = 0; j < num_joints(); ++j) {
    if (joints_[j].prismatic) {
      dJointAddSliderForce(joints_[j].id, tau[j]);
    } else {
      dJointAddHingeTorque(joints_[j].id, tau[j]);
    }
  }
}

void OdeBackend::update_passive_rows() {
  // ODE solves a motor row as  J v+ = vel - CFM f  (f its force, v+ the
  // velocity after the step). Armature a and damping d on the joint rate qd:
  //   f = -a (qd+ - qd) / h - d qd+  =  (a qd / h) - (a / h + d) qd+,
  // i.e. vel = a qd / (a + h d) and CFM = h / (a + h d) (constant, set in
  // build_joints). The semi-implicit Euler step then solves
  // (M + diag(a) + h diag(d)) (v+ - v) / h = ..., which is MuJoCo's Euler step
  // with dof_armature and dof_damping.
  //
  // At a stop ODE merges the motor into the stop row and applies the motor's
  // FULL FMax explicitly (into the stop, or away from it times the fudge
  // factor): with FMax 1e4 that throws the joint off its stop. So the passive
  // row is switched off (FMax 0) while the joint is at a stop, where the stop
  // row holds it anyway; ODE tests the stop with the same angle at the start
  // of the step.
  const double a = spec_.joint_armature, d = spec_.joint_damping;
  if (!(a > 0.0) && !(d > 0.0)) return;
  const double k = a + spec_.timestep * d;
  for (const JointSlot& slot : joints_) {
    slot.set_param(dParamFMax, slot.at_stop() ? 0.0 : kPassiveRowMaxEffort);
    if (a > 0.0) slot.set_param(dParamVel, a * slot.rate() / k);
  }
}

void OdeBackend::apply_external_wrenches() {
  for (int b = 0; b < model_.num_bodies(); ++b) {
    if (!ext_active_[b] || bodies_[b].id == nullptr) continue;
    const Eigen::Vector3d p = link_pose(b).p;
    const Eigen::Vector3d& f = ext_force_W_[b];
    const Eigen::Vector3d& t = ext_torque_W_[b];
    dBodyAddForceAtPos(bodies_[b].id, f.x(), f.y(), f.z(), p.x(), p.y(), p.z());
    dBodyAddTorque(bodies_[b].id, t.x(), t.y(), t.z());
  }
}

void OdeBackend::update_contact_readings() {
  // Accumulate, per foot, the world force and the moment about the sole origin
  // (world axes), then rotate into the sole frame. Each contact point's force
  // acts at its contact position (no torsional/rolling friction).
  const ContactPool& pool = *contacts_;
  for (FootReading& f : foot_readings_) {
    f.contact = false;
    f.wrench_S.setZero();
    f.force_W.setZero();
  }
  int non_foot = 0;
  for (int i = 0; i < num_contacts_; ++i) {
    const int foot = bodies_[pool.body[i]].foot;
    if (foot < 0) {
      ++non_foot;
      continue;
    }
    FootReading& r = foot_readings_[foot];
    const SE3 X_WS = link_pose(feet_[foot].body) * feet_[foot].X_BS;
    const Eigen::Vector3d f_W = to_eigen(pool.feedback[i].f1);
    const Eigen::Vector3d p_W = to_eigen(pool.contact[i].geom.pos);
    r.contact = true;
    r.force_W += f_W;
    r.wrench_S.tail<3>() += (p_W - X_WS.p).cross(f_W);  // world axes for now
  }
  for (std::size_t k = 0; k < feet_.size(); ++k) {
    FootReading& r = foot_readings_[k];
    const Eigen::Matrix3d R_WS = link_pose(feet_[k].body).R * feet_[k].X_BS.R;
    r.wrench_S.head<3>() = R_WS.transpose() * r.force_W;
    r.wrench_S.tail<3>() = R_WS.transpose() * Eigen::Vector3d(r.wrench_S.tail<3>());
  }
  // Feet that share a body: the first foot frame on a body gets its contacts.
  non_foot_contacts_ = non_foot;
}

Eigen::Vector3d OdeBackend::imu_point_velocity() const {
  const BodySlot& slot = bodies_[imu_body_];
  if (slot.id == nullptr) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d p = link_pose(imu_body_).act_point(X_BI_.p);
  dVector3 v;
  dBodyGetPointVel(slot.id, p.x(), p.y(), p.z(), v);
  return to_eigen(v);
}


void OdeBackend::joint_state(Eigen::VectorXd& q, Eigen::VectorXd& qd) const {
  if (q.size() != num_joints()) q.resize(num_joints());
  if (qd.size() != num_joints()) qd.resize(num_joints());
  for (int j = 0; j < num_joints(); ++j) {
    q[j] = q_joint_[j];  // tracked in step(): continuous beyond +-pi
    qd[j] = joints_[j].rate();
  }
}

void OdeBackend::base_state(BaseState& out) const {
  const SE3 X_WB = link_pose(0);
  out.pos_W = X_WB.p;
  out.quat_WB = Eigen::Quaterniond(X_WB.R).normalized();
  const BodySlot& root = bodies_[0];
  if (root.id == nullptr) {
    out.lin_vel_W.setZero();
    out.ang_vel_W.setZero();
    return;
  }
  dVector3 v;
  dBodyGetPointVel(root.id, X_WB.p.x(), X_WB.p.y(), X_WB.p.z(), v);
  out.lin_vel_W = to_eigen(v);
  out.ang_vel_W = to_eigen(dBodyGetAngularVel(root.id));
}

void OdeBackend::imu(ImuReading& out) const {
  const Eigen::Matrix3d R_WI = link_pose(imu_body_).R * X_BI_.R;
  out.quat_WI = Eigen::Quaterniond(R_WI).normalized();
  const BodySlot& slot = bodies_[imu_body_];
  const Eigen::Vector3d w_W =
      slot.id != nullptr ? to_eigen(dBodyGetAngularVel(slot.id)) : Eigen::Vector3d::Zero();
  out.gyro_I = R_WI.transpose() * w_W;
  out.accel_I = R_WI.transpose() * (imu_acc_W_ - model_.gravity());
}

void OdeBackend::feet(std::vector<FootReading>& out) const {
  if (out.size() != foot_readings_.size()) out.resize(foot_readings_.size());
  for (std::size_t k = 0; k < foot_readings_.size(); ++k) out[k] = foot_readings_[k];
}

void OdeBackend::com(Eigen::Vector3d& com_W, Eigen::Vector3d& vcom_W) const {
  com_W.setZero();
  vcom_W.setZero();
  double mass = 0.0;
  for (const BodySlot& slot : bodies_) {
    mass += slot.mass;
    if (slot.id == nullptr) {
      com_W += slot.mass * slot.com_B;  // welded root: link frame = world
      continue;
    }
    com_W += slot.mass * to_eigen(dBodyGetPosition(slot.id));
    vcom_W += slot.mass * to_eigen(dBodyGetLinearVel(slot.id));
  }
  com_W /= mass;
  vcom_W /= mass;
}

int OdeBackend::body_index(const std::string& link) const {
  for (const rpc::model::Frame& f : model_.frames()) {
    if (f.name == link) return f.body;
  }
  throw std::runtime_error("OdeBackend(" + spec_.urdf_path + "): no link named '" + link + "'");
}

void OdeBackend::set_external_wrench(int body, const Eigen::Vector3d& force_W,
                                     const Eigen::Vector3d& torque_W) {
  if (body < 0 || body >= model_.num_bodies()) {
    throw std::out_of_range("OdeBackend::set_external_wrench: body index " + std::to_string(body));
  }
  ext_force_W_[body] = force_W;
  ext_torque_W_[body] = torque_W;
  ext_active_[body] = (force_W.squaredNorm() + torque_W.squaredNorm()) > 0.0 ? 1 : 0;
}

}  // namespace rpc::sim
