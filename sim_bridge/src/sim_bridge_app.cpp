#include "rpc/sim_bridge/sim_bridge_app.hpp"

#include <cmath>
#include <stdexcept>

#include "rpc/model/kinematics.hpp"
#include "rpc/model/model.hpp"
#include "rpc/sim/make_backend.hpp"

namespace rpc::sim_bridge {

std::unique_ptr<PhysicsBackend> make_backend(const SimConfig& cfg) {
  try {
    return rpc::sim::make_backend(cfg.engine, cfg.spec);
  } catch (const std::invalid_argument& e) {
    throw rpc::config::ConfigError(cfg.file + ": engine: " + e.what());
  }
}

SimBridgeApp::SimBridgeApp(const SimConfig& cfg) : cfg_(cfg), backend_(make_backend(cfg)), rng_(cfg.noise.seed) {
  compute_initial_state();
  backend_->set_state(base0_, q0_, Eigen::VectorXd::Zero(q0_.size()));
  const auto model = rpc::model::Model::from_urdf(
      cfg_.spec.urdf_path, cfg_.spec.floating_base ? rpc::model::BaseType::kFloating : rpc::model::BaseType::kFixed);
  BridgeSettings bs;
  bs.effort_limit.resize(backend_->num_joints());
  for (int j = 0; j < backend_->num_joints(); ++j) {
    bs.effort_limit[j] = model.joints()[static_cast<std::size_t>(model.joint_index(backend_->joint_names()[j]))].effort_limit;
  }
  bs.damping_kd = cfg_.damping_kd;
  bs.command_timeout_s = cfg_.command_timeout_s;
  bs.substeps = cfg_.substeps;
  core_ = std::make_unique<SimBridgeCore>(*backend_, bs);
  fixture_active_ = cfg_.fixture.enabled && cfg_.spec.floating_base;
  if (cfg_.spec.floating_base) root_body_ = backend_->body_index(model.bodies()[0].name);
  q_.setZero(backend_->num_joints());
  qd_.setZero(backend_->num_joints());
  feet_.resize(cfg_.spec.foot_frames.size());
}

void SimBridgeApp::compute_initial_state() {
  const auto model = rpc::model::Model::from_urdf(
      cfg_.spec.urdf_path, cfg_.spec.floating_base ? rpc::model::BaseType::kFloating : rpc::model::BaseType::kFixed);
  q0_.setZero(backend_->num_joints());
  for (const auto& [name, value] : cfg_.initial_joints) {
    const int j = model.joint_index(name);  // throws naming the joint and the URDF
    q0_[j] = value;
  }
  base0_ = BaseState();
  if (!cfg_.spec.floating_base) return;
  base0_.quat_WB = Eigen::Quaterniond(Eigen::AngleAxisd(cfg_.base_yaw, Eigen::Vector3d::UnitZ()));
  base0_.pos_W << cfg_.base_xy.x(), cfg_.base_xy.y(), cfg_.base_height;
  if (cfg_.base_height_auto && !cfg_.spec.foot_frames.empty()) {
    Eigen::VectorXd q = rpc::model::neutral_configuration(model);
    q.segment<4>(3) << base0_.quat_WB.w(), base0_.quat_WB.x(), base0_.quat_WB.y(), base0_.quat_WB.z();
    for (const auto& j : model.joints()) q[j.idx_q] = q0_[model.joint_index(j.name)];
    rpc::model::Data data(model);
    rpc::model::forward_kinematics(model, data, q);
    double lowest = 1e9;
    for (const auto& f : cfg_.spec.foot_frames) {
      lowest = std::min(lowest, data.X_WF[static_cast<std::size_t>(model.frame_index(f))].p.z());
    }
    base0_.pos_W.z() = cfg_.sole_clearance - lowest;
  }
}

void SimBridgeApp::apply_external_wrenches() {
  Eigen::Vector3d f_root = Eigen::Vector3d::Zero(), t_root = Eigen::Vector3d::Zero();
  if (fixture_active_) {
    BaseState b;
    backend_->base_state(b);
    f_root = cfg_.fixture.kp * (base0_.pos_W - b.pos_W) - cfg_.fixture.kd * b.lin_vel_W;
    const Eigen::AngleAxisd err(base0_.quat_WB * b.quat_WB.conjugate());
    t_root = 0.1 * cfg_.fixture.kp * err.angle() * err.axis() - 0.1 * cfg_.fixture.kd * b.ang_vel_W;
  }
  const bool dist = dist_body_ >= 0 && utime_ < dist_end_utime_;
  if (dist_body_ >= 0 && !dist) {
    backend_->set_external_wrench(dist_body_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    dist_body_ = -1;
  }
  if (dist && dist_body_ == root_body_) {
    f_root += dist_force_;
    t_root += dist_torque_;
  } else if (dist) {
    backend_->set_external_wrench(dist_body_, dist_force_, dist_torque_);
  }
  if (root_body_ >= 0) backend_->set_external_wrench(root_body_, f_root, t_root);
}

void SimBridgeApp::tick() {
  if (fixture_active_ && cfg_.fixture.release_after > 0 &&
      static_cast<double>(utime_) * 1e-6 >= cfg_.fixture.release_after) {
    fixture_active_ = false;
  }
  apply_external_wrenches();
  core_->tick(utime_);
  ++seq_;
  utime_ = static_cast<int64_t>(std::llround(static_cast<double>(seq_ - 1) * cfg_.servo_dt * 1e6));
}

bool SimBridgeApp::apply_disturbance(const rpc::wrench_disturbance_t& d, std::string* error) {
  int body = -1;
  try {
    body = backend_->body_index(d.body);
  } catch (const std::exception& e) {
    if (error != nullptr) *error = e.what();
    return false;
  }
  for (double x : {d.force[0], d.force[1], d.force[2], d.torque[0], d.torque[1], d.torque[2], d.duration}) {
    if (!std::isfinite(x)) {
      if (error != nullptr) *error = "DISTURBANCE with NaN/Inf rejected";
      return false;
    }
  }
  if (dist_body_ >= 0 && dist_body_ != body) {
    backend_->set_external_wrench(dist_body_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
  dist_body_ = body;
  dist_force_ = Eigen::Vector3d(d.force[0], d.force[1], d.force[2]);
  dist_torque_ = Eigen::Vector3d(d.torque[0], d.torque[1], d.torque[2]);
  dist_end_utime_ = utime_ + static_cast<int64_t>(std::llround(d.duration * 1e6));
  return true;
}

void SimBridgeApp::release_fixture() { fixture_active_ = false; }

void SimBridgeApp::fill_sensors(rpc::sensors_t& msg) {
  const int n = backend_->num_joints();
  msg.utime = utime_;
  msg.seq = seq_;
  msg.num_joints = static_cast<int16_t>(n);
  msg.q.resize(static_cast<std::size_t>(n));
  msg.qd.resize(static_cast<std::size_t>(n));
  msg.tau.resize(static_cast<std::size_t>(n));
  backend_->joint_state(q_, qd_);
  const NoiseConfig& nz = cfg_.noise;
  const bool noisy = nz.any();
  for (int j = 0; j < n; ++j) {
    msg.q[static_cast<std::size_t>(j)] = q_[j] + (noisy ? nz.joint_pos_std * normal_(rng_) : 0.0);
    msg.qd[static_cast<std::size_t>(j)] = qd_[j] + (noisy ? nz.joint_vel_std * normal_(rng_) : 0.0);
    msg.tau[static_cast<std::size_t>(j)] = core_->applied_tau()[j];
  }
  ImuReading imu;
  backend_->imu(imu);
  msg.imu_quat[0] = imu.quat_WI.w();
  msg.imu_quat[1] = imu.quat_WI.x();
  msg.imu_quat[2] = imu.quat_WI.y();
  msg.imu_quat[3] = imu.quat_WI.z();
  for (int k = 0; k < 3; ++k) {
    msg.imu_gyro[k] = imu.gyro_I[k] + nz.gyro_bias[k] + (noisy ? nz.gyro_std * normal_(rng_) : 0.0);
    msg.imu_accel[k] = imu.accel_I[k] + nz.accel_bias[k] + (noisy ? nz.accel_std * normal_(rng_) : 0.0);
  }
  backend_->feet(feet_);
  msg.num_feet = static_cast<int8_t>(feet_.size());
  msg.foot_wrench.resize(feet_.size());
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    msg.foot_wrench[i].resize(6);
    for (int k = 0; k < 6; ++k) msg.foot_wrench[i][static_cast<std::size_t>(k)] = feet_[i].wrench_S[k];
  }
  switch (core_->mode()) {
    case BridgeMode::kNormal: msg.bridge_mode = fixture_active_ ? rpc::sensors_t::MODE_FIXTURE : rpc::sensors_t::MODE_NORMAL; break;
    case BridgeMode::kEstop: msg.bridge_mode = rpc::sensors_t::MODE_ESTOP; break;
    default: msg.bridge_mode = rpc::sensors_t::MODE_DAMPING; break;
  }
}

void SimBridgeApp::fill_truth(rpc::ground_truth_t& msg) {
  msg.utime = utime_;
  msg.seq = seq_;
  BaseState b;
  backend_->base_state(b);
  for (int k = 0; k < 3; ++k) {
    msg.base_pos[k] = b.pos_W[k];
    msg.base_lin_vel[k] = b.lin_vel_W[k];
    msg.base_ang_vel[k] = b.ang_vel_W[k];
  }
  msg.base_quat[0] = b.quat_WB.w();
  msg.base_quat[1] = b.quat_WB.x();
  msg.base_quat[2] = b.quat_WB.y();
  msg.base_quat[3] = b.quat_WB.z();
  Eigen::Vector3d c, vc;
  backend_->com(c, vc);
  for (int k = 0; k < 3; ++k) {
    msg.com_pos[k] = c[k];
    msg.com_vel[k] = vc[k];
  }
  backend_->feet(feet_);
  msg.num_feet = static_cast<int8_t>(feet_.size());
  msg.foot_contact.resize(feet_.size());
  msg.foot_force_world.resize(feet_.size());
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    msg.foot_contact[i] = feet_[i].force_W.z() > cfg_.foot_contact_threshold;
    msg.foot_force_world[i].resize(3);
    for (int k = 0; k < 3; ++k) msg.foot_force_world[i][static_cast<std::size_t>(k)] = feet_[i].force_W[k];
  }
  msg.num_other_contacts = static_cast<int16_t>(backend_->non_foot_ground_contacts());
}

void SimBridgeApp::fill_description(rpc::robot_description_t& msg) const {
  msg.utime = utime_;
  msg.seq = seq_;
  msg.robot = cfg_.robot;
  msg.floating_base = cfg_.spec.floating_base;
  msg.servo_dt = cfg_.servo_dt;
  msg.num_joints = static_cast<int16_t>(backend_->num_joints());
  msg.joint_names = backend_->joint_names();
  msg.num_feet = static_cast<int8_t>(cfg_.spec.foot_frames.size());
  msg.foot_frames = cfg_.spec.foot_frames;
}

}  // namespace rpc::sim_bridge
