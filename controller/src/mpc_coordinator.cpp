#include "rpc/controller/mpc_coordinator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rpc/config/config.hpp"
#include "rpc/controller/control_architecture.hpp"
#include "rpc/controller/mpc_model.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/mpc/reference.hpp"
#include "rpc/mpc/srbd.hpp"

namespace rpc::controller {

using rpc::config::ConfigError;

namespace {

// Gait boundaries (lift-offs) of the periodic gaits: every period / 2 (trot, bound), / 4 (walk);
// biped_walk: every period / 2, the start of a double support.
int64_t boundary_us(const MpcLocomotionConfig& cfg) {
  const double div = cfg.gait == "walk" ? 4.0 : 2.0;
  return std::max<int64_t>(1000, std::llround(cfg.gait_period / div * 1e6));
}

}  // namespace

MpcPlanView::MpcPlanView(int num_feet) {
  wrench.setZero(6, num_feet);
  foot_target.setZero(3, num_feet);
}

MpcCoordinator::MpcCoordinator(ControlArchitecture& arch, const MpcLocomotionConfig& cfg)
    : arch_(arch),
      cfg_(cfg),
      nc_(static_cast<int>(cfg.feet.size())),
      stand_(make_stand_gait(cfg)),
      gait_(make_mpc_gait(cfg)),
      in_(static_cast<int>(cfg.feet.size())),
      plan_(static_cast<int>(cfg.feet.size())),
      incoming_(static_cast<int>(cfg.feet.size())) {
  const ControllerConfig& cc = arch.config();
  const std::string where = cc.file + ": mpc";
  if (arch.floating_base() == nullptr) throw ConfigError(where + ": needs a com task (floating base)");
  dt_us_ = std::llround(cfg.dt * 1e6);
  rpc::model::RobotSystem& robot = arch.robot();
  const MpcModel mm = make_mpc_model(cc, cfg, robot);
  height_ = mm.height;
  contact_index_ = mm.contact_index;
  frame_index_ = mm.frame_index;
  for (std::size_t c = 0; c < cfg.feet.size(); ++c) {
    const MpcFootSpec& f = cfg.feet[c];
    const int i = contact_index_[c];
    rpc::wbc::Task* t = arch.tci().find_task(f.pos_task);
    if (t == nullptr || t->dim() != 3) {
      throw ConfigError(where + ".feet." + f.contact + ".pos_task: '" + f.pos_task + "' is not a link_pos task");
    }
    t->set_enabled(false);
    swing_task_.push_back(t);
    rpc::wbc::Task* o = nullptr;
    if (!f.ori_task.empty()) {
      o = arch.tci().find_task(f.ori_task);
      if (o == nullptr || o->dim() != 3 || o->pos_dim() != 4) {
        throw ConfigError(where + ".feet." + f.contact + ".ori_task: '" + f.ori_task + "' is not a link_ori task");
      }
      o->set_enabled(false);
    }
    swing_ori_task_.push_back(o);
    rf_.push_back(std::make_unique<ReactionForceManager>(*arch.force_managers()[static_cast<std::size_t>(i)],
                                                         cfg.force_ramp));
    surface_.push_back(mm.config.mpc.contacts[c].type == rpc::mpc::ContactType::Surface ? 1 : 0);
  }
  const auto& model = robot.model();
  try {
    loco_ = std::make_unique<rpc::mpc::LocomotionMpc>(mm.config, stand_);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(where + ": " + e.what());
  }
  if (cfg.predicted_inertia) {
    predictor_ = std::make_unique<rpc::mpc::InertiaPredictor>(model);
    loco_->use_inertia_predictor(predictor_.get());
    joint_plan_.setZero(predictor_->num_joints(), cfg.horizon + 1);
    in_.joint_plan = &joint_plan_;
    for (const int j : arch.actuated_joints()) plan_row_.push_back(model.joints()[static_cast<std::size_t>(j)].idx_q - 7);
    for (int c = 0; c < nc_; ++c) {
      const ContactSpec& k = cc.contacts[static_cast<std::size_t>(contact_index_[static_cast<std::size_t>(c)])];
      try {
        leg_ik_.push_back(std::make_unique<rpc::model::LimbIk>(model, k.frame, cc.couplings, !surface_[static_cast<std::size_t>(c)]));
      } catch (const std::invalid_argument& e) {
        throw ConfigError(where + ".inertia: predicted: " + e.what());
      }
    }
  }
  swing_.assign(static_cast<std::size_t>(nc_), rpc::mpc::SwingTrajectory(cfg.swing));
  contact_.assign(static_cast<std::size_t>(nc_), 1);
  measured_contact_.assign(static_cast<std::size_t>(nc_), 0);
  scheduled_.assign(static_cast<std::size_t>(nc_), 1);
  ground_z_.assign(static_cast<std::size_t>(nc_), 0.0);
  foot_pos_.setZero(3, nc_);
  foot_yaw_.setZero(nc_);
  force_.setZero(6, nc_);
  ori0_.assign(static_cast<std::size_t>(nc_), Eigen::Quaterniond::Identity());
  ori1_.assign(static_cast<std::size_t>(nc_), Eigen::Quaterniond::Identity());
}

// ---- operator ------------------------------------------------------------------------------
bool MpcCoordinator::set_velocity(const double* values, int n, bool increment, const char** reason) {
  if (!running_) {
    *reason = "MPC locomotion is not running (mpc-start first)";
    return false;
  }
  if (stopping_) {
    *reason = "MPC locomotion is stopping";
    return false;
  }
  if (n != 3 || values == nullptr) {
    *reason = "expects 3 values [vx m/s, vy m/s, yaw_rate rad/s]";
    return false;
  }
  const Eigen::Vector3d v(values[0], values[1], values[2]);
  if (!v.allFinite()) {
    *reason = "NaN/Inf velocity";
    return false;
  }
  const Eigen::Vector3d wanted = increment ? Eigen::Vector3d(target_ + v) : v;
  target_ = wanted.cwiseMax(-cfg_.max_velocity).cwiseMin(cfg_.max_velocity);
  *reason = target_ != wanted ? "clamped to the configured limits (mpc.velocity.max)" : "";
  return true;
}

void MpcCoordinator::request_stop() {
  target_.setZero();
  stopping_ = true;
  t_all_down_ = -1.0;
}

void MpcCoordinator::set_measured_contacts(const std::uint8_t* contacts, int n) {
  for (int c = 0; c < nc_; ++c) {
    const int i = cfg_.feet[static_cast<std::size_t>(c)].state_index;
    measured_contact_[static_cast<std::size_t>(c)] = (i >= 0 && i < n && contacts[i] != 0) ? 1 : 0;
  }
}

// ---- state ---------------------------------------------------------------------------------
void MpcCoordinator::start(double t) {
  running_ = true;
  stopping_ = false;
  standing_gait_ = true;
  target_.setZero();
  command_.setZero();
  loco_->set_gait(stand_);
  loco_->reset(t);
  measure();
  p_des_ = in_.x0.segment<3>(rpc::mpc::kPos);
  yaw_des_ = yaw_;
  double z = 0.0;
  for (int c = 0; c < nc_; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    contact_[cu] = 1;
    scheduled_[cu] = 1;
    ground_z_[cu] = foot_pos_(2, c);
    z += foot_pos_(2, c);
    swing_task_[cu]->set_enabled(false);
    if (swing_ori_task_[cu] != nullptr) swing_ori_task_[cu]->set_enabled(false);
    rf_[cu]->release(t, 1e-6);
  }
  ground_ = z / nc_;
  force_.setZero();
  for (int c = 0; c < nc_; ++c) force_(2, c) = -loco_->config().mpc.mass * loco_->config().mpc.gravity.z() / nc_;
  arch_.wbc_solver().set_wbic_weights(cfg_.w_floating, cfg_.w_rf);
  if (cfg_.lambda_rf > 0.0) arch_.wbc_solver().set_ihwbc_lambda_rf(cfg_.lambda_rf);
  const int64_t t_us = std::llround(t * 1e6);
  // The first MPC update now; with mpc.process at the next tick (its request is parked there:
  // this tick is already running), with the reset.
  next_mpc_us_ = cfg_.process ? t_us + 1 : t_us;
  plan_valid_ = false;
  reset_pending_ = true;
  awaiting_ = received_ = lost_ = false;
  misses_ = 0;
  prepared_us_ = requested_us_ = -1;
  const int64_t b = boundary_us(cfg_);
  const int64_t earliest = t_us + std::llround(cfg_.start_delay * 1e6);
  gait_start_us_ = ((earliest + b - 1) / b) * b;
  t_prev_ = t;
  t_plan_ = t;
  t_all_down_ = -1.0;
}

void MpcCoordinator::finish(double t) {
  running_ = false;
  stopping_ = false;
  target_.setZero();
  command_.setZero();
  const double ramp = arch_.config().contact_ramp_duration;
  for (int c = 0; c < nc_; ++c) {
    swing_task_[static_cast<std::size_t>(c)]->set_enabled(false);
    if (swing_ori_task_[static_cast<std::size_t>(c)] != nullptr) swing_ori_task_[static_cast<std::size_t>(c)]->set_enabled(false);
    rf_[static_cast<std::size_t>(c)]->release(t, ramp);
  }
  arch_.wbc_solver().set_wbic_weights(arch_.config().wbic.w_floating, arch_.config().wbic.w_rf);
  if (cfg_.lambda_rf > 0.0) arch_.wbc_solver().set_ihwbc_lambda_rf(arch_.config().ihwbc.lambda_rf);
  FloatingBaseManager* fb = arch_.floating_base();
  Eigen::Vector3d to = arch_.support_center();
  to.z() += height_;
  const Eigen::Quaterniond ori(Eigen::AngleAxisd(yaw_des_, Eigen::Vector3d::UnitZ()));
  fb->plan(t, 0.5, p_des_, to, ori, arch_.level_heading());
}

bool MpcCoordinator::stopped(double t) const {
  return stopping_ && standing_gait_ && t_all_down_ >= 0.0 && t - t_all_down_ >= cfg_.settle_time;
}

void MpcCoordinator::ramp_command(double dt) {
  for (int a = 0; a < 3; ++a) {
    const double step = cfg_.max_accel[a] * dt;
    command_[a] += std::clamp(target_[a] - command_[a], -step, step);
  }
}

void MpcCoordinator::measure() {
  const Eigen::VectorXd& q = arch_.q();
  const Eigen::VectorXd& v = arch_.v();
  const rpc::model::RobotSystem& robot = arch_.robot();
  const Eigen::Matrix3d R = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  const Eigen::Vector3d rpy = rpc::mpc::rpy_from_rotation(R);
  const Eigen::Vector3d w_W = R * v.segment<3>(3);
  yaw_ = rpy.z();
  in_.x0.segment<3>(rpc::mpc::kTheta) = rpy;
  in_.x0.segment<3>(rpc::mpc::kPos) = robot.com();
  in_.x0.segment<3>(rpc::mpc::kOmega) = w_W;
  if (cfg_.average_omega) {  // the single body's omega: the average angular velocity I_g^-1 k_G
    const Eigen::Matrix3d I = robot.centroidal_inertia().bottomRightCorner<3, 3>();
    const Eigen::Vector3d k = robot.centroidal_momentum().tail<3>();
    in_.x0.segment<3>(rpc::mpc::kOmega) = I.ldlt().solve(k);
  }
  in_.x0.segment<3>(rpc::mpc::kVel) = robot.com_velocity();
  for (int c = 0; c < nc_; ++c) {
    const auto& X = robot.frame_pose(frame_index_[static_cast<std::size_t>(c)]);
    foot_pos_.col(c) = X.p;
    foot_yaw_(c) = surface_[static_cast<std::size_t>(c)] ? rpc::mpc::rpy_from_rotation(X.R).z() : yaw_;
  }
  const Eigen::Vector3d v_H = rpc::mpc::rotation_z(yaw_).transpose() * robot.com_velocity();
  measured_ = Eigen::Vector3d(v_H.x(), v_H.y(), w_W.z());
}

// VI-MPC: the measured joints plus the joint task's planned displacement over the horizon; the
// legs by inverse kinematics of every foot's plan relative to the base moved by the command.
void MpcCoordinator::predict_joints(double t) {
  const int nj = static_cast<int>(joint_plan_.rows());
  const JointPostureManager* posture = arch_.posture();
  const Eigen::VectorXd& q = arch_.q();
  const Eigen::Vector3d p_base = q.head<3>();
  const Eigen::Matrix3d R_base = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  const rpc::mpc::VelocityCommand cmd{command_.x(), command_.y(), command_.z()};
  for (int k = 0; k < joint_plan_.cols(); ++k) {
    const double tau = k * cfg_.dt, tk = t + tau;
    joint_plan_.col(k) = q.tail(nj);
    if (posture != nullptr) {
      for (std::size_t a = 0; a < plan_row_.size(); ++a) {
        const int i = static_cast<int>(a);
        joint_plan_(plan_row_[a], k) += posture->position(i, tk) - posture->position(i, t);
      }
    }
    if (k == 0) continue;  // the measured legs
    const Eigen::Matrix3d R_bk = rpc::mpc::rotation_z(command_.z() * tau) * R_base;
    const Eigen::Vector3d p_bk = p_base + rpc::mpc::heading_displacement(cmd, yaw_, tau);
    auto col = joint_plan_.col(k);
    for (int c = 0; c < nc_; ++c) {  // warm start: the previous sample's legs
      for (const int j : leg_ik_[static_cast<std::size_t>(c)]->joints()) {
        const int r = arch_.robot().model().joints()[static_cast<std::size_t>(j)].idx_q - 7;
        col[r] = joint_plan_(r, k - 1);
      }
    }
    for (int c = 0; c < nc_; ++c) {
      const auto cu = static_cast<std::size_t>(c);
      Eigen::Vector3d p_W = foot_pos_.col(c);
      Eigen::Matrix3d R_W = arch_.robot().frame_pose(frame_index_[cu]).R;
      if (!contact_[cu] && swing_[cu].active()) {
        Eigen::Vector3d v, a;
        swing_[cu].evaluate(std::min(tk, swing_[cu].t1()), p_W, v, a);
        if (surface_[cu]) R_W = sole_at(c, tk).toRotationMatrix();
      }
      leg_ik_[cu]->solve(col, R_bk.transpose() * R_W, R_bk.transpose() * (p_W - p_bk), 2);
    }
  }
}

// The MPC's input at t: the measured state of the last measure(), the feet and their contact
// decisions, the command, the VI-MPC's predicted joints. (Both the in-tick and the rpc_mpc path.)
void MpcCoordinator::fill_input(double t) {
  in_.time = t;
  if (predictor_ != nullptr) predict_joints(t);
  in_.foot_pos = foot_pos_;
  for (int c = 0; c < nc_; ++c) {
    in_.foot_yaw(c) = foot_yaw_(c);
    in_.measured_contact[static_cast<std::size_t>(c)] = contact_[static_cast<std::size_t>(c)];
  }
  in_.command = rpc::mpc::VelocityCommand{command_.x(), command_.y(), command_.z()};
}

void MpcCoordinator::run_mpc(double t) {
  fill_input(t);
  const rpc::mpc::MpcSolution& s = loco_->update(in_);
  plan_.build_us = loco_->mpc().last_build_us();
  plan_.solve_us = loco_->mpc().last_solve_us();
  plan_.status = static_cast<int>(s.status);
  plan_.ok = s.ok();
  for (int c = 0; c < nc_; ++c) {
    plan_.wrench.col(c) = s.wrench_at(0, c);
    plan_.foot_target.col(c) = loco_->foot_target(c);
  }
  for (int k = 0; k < 2 && k + 1 < s.states.cols(); ++k) {
    plan_.com_pos.col(k) = s.states.col(k + 1).segment<3>(rpc::mpc::kPos);
    plan_.com_vel.col(k) = s.states.col(k + 1).segment<3>(rpc::mpc::kVel);
  }
  if (s.states.cols() < 3) plan_.ok = false;  // (the body targets need x_1, x_2)
  plan_ready_ = true;
  apply_plan(t);
}

// The plan in plan_ (the local MPC's or rpc_mpc's, plan_received()): forces, swing targets.
void MpcCoordinator::apply_plan(double t) {
  build_us_ = plan_.build_us;
  solve_us_ = plan_.solve_us;
  ++updates_;
  if (plan_.ok) {
    force_ = plan_.wrench;
    plan_valid_ = true;
  } else {
    ++failures_;  // the previous forces stay
  }
  t_plan_ = t;
  for (int c = 0; c < nc_; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    if (contact_[cu] || !swing_[cu].active()) continue;
    Eigen::Vector3d target = plan_.foot_target.col(c);
    target.z() = ground_z_[cu] - cfg_.touchdown_depth;
    swing_[cu].retarget(t, target);
    ori1_[cu] = sole_target(swing_[cu].t1() - t);
  }
}

void MpcCoordinator::update_feet(double t) {
  const rpc::mpc::GaitTable& gait = loco_->gait();
  for (int c = 0; c < nc_; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    const bool sched = gait.in_stance(c, t);
    if (contact_[cu]) {
      if (!sched && scheduled_[cu]) {  // scheduled lift-off
        Eigen::Vector3d target = plan_.foot_target.col(c);
        target.z() = ground_z_[cu] - cfg_.touchdown_depth;
        if (swing_[cu].start(t, gait.next_touchdown(c, t), foot_pos_.col(c), target)) {
          contact_[cu] = 0;
          rf_[cu]->lift_off(t);
          swing_task_[cu]->set_enabled(true);
          if (swing_ori_task_[cu] != nullptr) {
            ori0_[cu] = Eigen::Quaterniond(arch_.robot().frame_pose(frame_index_[cu]).R);
            ori1_[cu] = sole_target(swing_[cu].t1() - t);
            swing_ori_task_[cu]->set_enabled(true);
          }
        }
      }
    } else {
      const rpc::mpc::SwingTrajectory& sw = swing_[cu];
      const double progress = (t - sw.t0()) / std::max(sw.t1() - sw.t0(), 1e-6);
      bool landed = progress >= cfg_.contact_events.early_min_progress &&
                    (measured_contact_[cu] != 0 || foot_pos_(2, c) <= ground_z_[cu] + cfg_.touchdown_height);
      if (!landed && t > sw.t1() + cfg_.contact_events.late_timeout) landed = true;  // assume stance
      if (landed) {
        contact_[cu] = 1;
        rf_[cu]->touch_down(t);
        swing_task_[cu]->set_enabled(false);
        if (swing_ori_task_[cu] != nullptr) swing_ori_task_[cu]->set_enabled(false);
      } else {
        Eigen::Vector3d p, v, a;
        sw.evaluate(t, p, v, a);
        swing_task_[cu]->set_desired_pos(p);
        swing_task_[cu]->set_desired_vel(v);
        swing_task_[cu]->set_desired_acc(a);
        if (swing_ori_task_[cu] != nullptr) update_sole(c, t);
      }
    }
    scheduled_[cu] = sched ? 1 : 0;
    if (contact_[cu]) ground_z_[cu] = foot_pos_(2, c);
  }
}

Eigen::Quaterniond MpcCoordinator::sole_target(double dt_touchdown) const {
  const double yaw = yaw_des_ + command_.z() * std::max(dt_touchdown, 0.0);
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

// Sole orientation at t: slerp from the lift-off orientation to the touchdown one (level, yaw of
// the heading at touchdown), min-jerk in time; with ds / dds: the phase's rates.
Eigen::Quaterniond MpcCoordinator::sole_at(int c, double t, double* ds, double* dds) const {
  const auto cu = static_cast<std::size_t>(c);
  const rpc::mpc::SwingTrajectory& sw = swing_[cu];
  const double T = std::max(sw.t1() - sw.t0(), 1e-3);
  const double x = std::clamp((t - sw.t0()) / T, 0.0, 1.0);
  const double s = x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
  if (ds != nullptr) *ds = 30.0 * x * x * (1.0 - x) * (1.0 - x) / T;
  if (dds != nullptr) *dds = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (T * T);
  Eigen::Quaterniond q1 = ori1_[cu];
  if (ori0_[cu].dot(q1) < 0.0) q1.coeffs() = -q1.coeffs();
  return ori0_[cu].slerp(s, q1);
}

// The swing sole's orientation task (world angular velocity / acceleration).
void MpcCoordinator::update_sole(int c, double t) {
  const auto cu = static_cast<std::size_t>(c);
  double ds = 0.0, dds = 0.0;
  const Eigen::Quaterniond q = sole_at(c, t, &ds, &dds);
  Eigen::Quaterniond q1 = ori1_[cu];
  if (ori0_[cu].dot(q1) < 0.0) q1.coeffs() = -q1.coeffs();
  const Eigen::AngleAxisd d(q1 * ori0_[cu].conjugate());  // world-frame rotation q0 -> q1
  const Eigen::Vector3d axis_angle = d.angle() * d.axis();
  rpc::wbc::Task& task = *swing_ori_task_[cu];
  const Eigen::Vector4d q_wxyz(q.w(), q.x(), q.y(), q.z());
  const Eigen::Vector3d w = axis_angle * ds, dw = axis_angle * dds;  // (an expression into a Ref allocates)
  task.set_desired_pos(q_wxyz);
  task.set_desired_vel(w);
  task.set_desired_acc(dw);
}

// Heading: the integrated yaw-rate command, kept within yaw_error_max of the measured heading.
void MpcCoordinator::advance_heading(double dt) {
  yaw_des_ += command_.z() * dt;
  const double e = std::clamp(std::remainder(yaw_des_ - yaw_, 2.0 * M_PI), -cfg_.yaw_error_max, cfg_.yaw_error_max);
  yaw_des_ = yaw_ + e;
}

// The CoM task at p_des_ with velocity v, the torso level at the heading with the commanded yaw rate.
void MpcCoordinator::set_body_targets(const Eigen::Vector3d& v) {
  FloatingBaseManager* fb = arch_.floating_base();
  fb->set_com(p_des_, v, Eigen::Vector3d::Zero());
  fb->set_ori(Eigen::Quaterniond(Eigen::AngleAxisd(yaw_des_, Eigen::Vector3d::UnitZ())),
              Eigen::Vector3d(0.0, 0.0, command_.z()), Eigen::Vector3d::Zero());
}

void MpcCoordinator::update_body(double t, double dt) {
  if (cfg_.body_from_mpc) {
    update_body_from_mpc(t, dt);
    return;
  }
  advance_heading(dt);
  const Eigen::Matrix3d Rz = rpc::mpc::rotation_z(yaw_des_);
  Eigen::Vector3d v_des = Rz * Eigen::Vector3d(command_.x(), command_.y(), 0.0);
  const Eigen::Vector3d com = in_.x0.segment<3>(rpc::mpc::kPos);
  p_des_.head<2>() += v_des.head<2>() * dt;
  Eigen::Vector2d d = p_des_.head<2>() - com.head<2>();
  const double n = d.norm();
  if (n > cfg_.position_error_max) p_des_.head<2>() = com.head<2>() + d * (cfg_.position_error_max / n);
  double z = 0.0;
  int k = 0;
  for (int c = 0; c < nc_; ++c) {
    if (!contact_[static_cast<std::size_t>(c)]) continue;
    z += ground_z_[static_cast<std::size_t>(c)];
    ++k;
  }
  if (k > 0) ground_ = z / k;
  p_des_.z() = ground_ + height_;
  set_body_targets(v_des);
}

// The CoM and heading targets from the MPC's prediction (states after step 0 and 1 of the last
// plan, interpolated at t), so the CoM task does not fight the sway the MPC plans.
void MpcCoordinator::update_body_from_mpc(double t, double dt) {
  if (!plan_valid_ || !plan_.ok) {
    p_des_ = in_.x0.segment<3>(rpc::mpc::kPos);
  } else {
    const double h = loco_->config().mpc.dt;
    const double a = std::clamp((t - t_plan_) / h, 0.0, 2.0);
    const int k = a < 1.0 ? 0 : 1;
    const double w = a - k;
    // x_0 is the plan's input state (plan_x0_), x_1, x_2 its predictions
    const Eigen::Vector3d p0 = k == 0 ? plan_x0_.segment<3>(rpc::mpc::kPos) : Eigen::Vector3d(plan_.com_pos.col(0));
    const Eigen::Vector3d v0 = k == 0 ? plan_x0_.segment<3>(rpc::mpc::kVel) : Eigen::Vector3d(plan_.com_vel.col(0));
    p_des_ = (1.0 - w) * p0 + w * plan_.com_pos.col(k);
    v_des_ = (1.0 - w) * v0 + w * plan_.com_vel.col(k);
  }
  advance_heading(dt);
  set_body_targets(v_des_);
}

// The command ramp and the gait switches of the tick at t (once per tick: from request_due()
// before the tick with mpc.process, else from step()).
void MpcCoordinator::prepare(double t) {
  const int64_t t_us = std::llround(t * 1e6);
  if (prepared_us_ == t_us) return;
  prepared_us_ = t_us;
  dt_ = std::clamp(t - t_prev_, 0.0, 0.01);
  t_prev_ = t;
  ramp_command(dt_);
  // gait switches
  if (standing_gait_ && !stopping_ && cfg_.gait != "stand" && t_us >= gait_start_us_) {
    loco_->set_gait(gait_);
    standing_gait_ = false;
    next_mpc_us_ = t_us;
  }
  if (!standing_gait_ && stopping_ && command_.cwiseAbs().maxCoeff() < cfg_.stop_speed) {
    bool touchdown = false;  // a scheduled touchdown now (a gait boundary: nobody lifts off after it)
    for (int c = 0; c < nc_; ++c) {
      if (gait_.in_stance(c, t) && !scheduled_[static_cast<std::size_t>(c)]) touchdown = true;
    }
    if (touchdown) {
      loco_->set_gait(stand_);
      standing_gait_ = true;
      next_mpc_us_ = t_us;
    }
  }
}

bool MpcCoordinator::request_due(double t) {
  const int64_t t_us = std::llround(t * 1e6);
  if (!running_ || !cfg_.process || lost_ || requested_us_ == t_us) return false;
  prepare(t);
  if (t_us < next_mpc_us_) return false;
  fill_input(t);  // the request from the previous tick's state (measure() and update_feet() of that tick)
  request_x0_ = in_.x0;
  request_reset_ = reset_pending_;
  reset_pending_ = false;
  requested_us_ = t_us;
  ++request_id_;
  if (request_id_ <= 0) request_id_ = 1;
  awaiting_ = true;
  received_ = false;
  return true;
}

void MpcCoordinator::plan_received() {
  if (!awaiting_) return;
  awaiting_ = false;
  received_ = true;
}

void MpcCoordinator::plan_missed() {
  if (!awaiting_) return;
  awaiting_ = false;
  received_ = false;
}

void MpcCoordinator::step(double t) {
  const int64_t t_us = std::llround(t * 1e6);
  prepare(t);
  const double dt = dt_;
  measure();
  if (t_us >= next_mpc_us_) {
    if (!cfg_.process) {
      plan_x0_ = in_.x0;  // (run_mpc's input: this tick's state)
      run_mpc(t);
    } else if (requested_us_ == t_us && received_) {  // rpc_mpc's answer to this tick's request
      plan_ = incoming_;  // (same sizes: no allocation)
      plan_x0_ = request_x0_;
      received_ = false;
      misses_ = 0;
      apply_plan(t);
    } else if (!lost_) {  // no plan (timeout, or nobody asked): the previous forces and targets, counted
      awaiting_ = false;
      ++misses_;
      ++misses_total_;
      if (misses_ >= cfg_.process_max_misses && !lost_) {
        lost_ = true;
        request_stop();
      }
    }
    while (next_mpc_us_ <= t_us) next_mpc_us_ += dt_us_;
  }
  update_feet(t);
  if (lost_ && standing_gait_) {  // no MPC any more: the feet down share the weight equally
    int n = 0;
    for (int c = 0; c < nc_; ++c) n += contact_[static_cast<std::size_t>(c)] ? 1 : 0;
    const double fz = n > 0 ? -loco_->config().mpc.mass * loco_->config().mpc.gravity.z() / n : 0.0;
    force_.setZero();
    for (int c = 0; c < nc_; ++c) force_(2, c) = contact_[static_cast<std::size_t>(c)] ? fz : 0.0;
  }
  // reaction forces of the stance feet
  const rpc::mpc::GaitTable& gait = loco_->gait();
  bool all_down = true;
  for (int c = 0; c < nc_; ++c) {
    const auto cu = static_cast<std::size_t>(c);
    if (!contact_[cu]) {
      all_down = false;
      continue;
    }
    const double ttl = standing_gait_ || !gait.in_stance(c, t) ? ReactionForceManager::kNoLiftOff
                                                                : gait.time_to_liftoff(c, t);
    rf_[cu]->update(t, force_.col(c), ttl);
  }
  if (stopping_ && standing_gait_ && all_down) {
    if (t_all_down_ < 0.0) t_all_down_ = t;
  } else {
    t_all_down_ = -1.0;
  }
  update_body(t, dt);
}

}  // namespace rpc::controller
