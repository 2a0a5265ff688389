#include "rpc/estimation/state_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rpc/config/config.hpp"

namespace rpc::estimation {

namespace rm = rpc::model;

namespace {

// Loads the URDF and checks the configured frames, so that a wrong name fails at
// start-up as "<file>: <key>: <what>".
std::shared_ptr<const rm::Model> load_model(const EstimatorConfig& cfg) {
  using rpc::config::ConfigError;
  std::shared_ptr<const rm::Model> model = cfg.model;
  if (!model) {
    try {
      model = std::make_shared<const rm::Model>(rm::Model::from_urdf(cfg.urdf, rm::BaseType::kFloating));
    } catch (const std::exception& e) {
      throw ConfigError(cfg.file + ": urdf: " + e.what());
    }
  }
  auto check = [&](const std::string& frame, const char* key) {
    try {
      model->frame_index(frame);
    } catch (const std::exception& e) {
      throw ConfigError(cfg.file + ": " + key + ": " + e.what());
    }
  };
  check(cfg.imu_frame, "imu_frame");
  for (const auto& f : cfg.foot_frames) check(f, "foot_frames");
  return model;
}

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

StateEstimator::StateEstimator(const EstimatorConfig& cfg)
    : cfg_(cfg),
      model_(load_model(cfg)),
      kin_(*model_, cfg.imu_frame, cfg.foot_frames, cfg.gravity),
      contacts_(static_cast<int>(cfg.foot_frames.size()), cfg.contact.force_on,
                cfg.contact.force_off),
      validator_(static_cast<int>(model_->joints().size()),
                 static_cast<int>(cfg.foot_frames.size())),
      simple_(cfg),
      kf_(cfg, static_cast<int>(cfg.foot_frames.size())),
      omega_(std::sqrt(cfg.gravity / cfg.com_height_nominal)) {
  // point feet are spheres (centre = foot frame, radius = its height above the ground in contact)
  if (cfg.foot_type == FootType::kPoint) kin_.set_rolling_radius(cfg.foot_ground_height);
}

void StateEstimator::init_state(rpc::interface::RobotState& out) const { out.resize(num_joints(), num_feet()); }
void StateEstimator::init_sensors(rpc::interface::SensorData& s) const { s.resize(num_joints(), num_feet()); }
void StateEstimator::init_ground_truth(rpc::interface::GroundTruth& gt) const { gt.resize(num_feet()); }

UpdateResult StateEstimator::reject(const char* why) {
  ++rejected_;
  last_error_ = why;
  return UpdateResult::kRejected;
}

UpdateResult StateEstimator::screen(const rpc::interface::SensorData& s, double& dt) {
  last_verdict_ = validator_.check(s);
  if (last_verdict_ == InputVerdict::kRepeat) return UpdateResult::kRepeat;
  if (last_verdict_ != InputVerdict::kOk) return reject(to_string(last_verdict_));
  dt = prev_utime_ < 0 ? cfg_.servo_dt : static_cast<double>(s.utime - prev_utime_) * 1e-6;
  dt = std::clamp(dt, 1e-5, 0.05);
  prev_utime_ = s.utime;
  last_error_ = "";
  return UpdateResult::kPublished;
}

bool StateEstimator::resume_at(const Eigen::Vector3d& base_pos, const Eigen::Vector3d& base_vel) {
  if (prev_utime_ >= 0 || kf_.initialized()) return false;
  kf_.resume_at(base_pos, base_vel);
  simple_.resume_at(base_pos);
  return true;
}

UpdateResult StateEstimator::update(const rpc::interface::SensorData& s, rpc::interface::RobotState& out) {
  double dt = 0.0;
  const UpdateResult r = screen(s, dt);
  if (r != UpdateResult::kPublished) return r;
  const LegMeasurement& m = kin_.update(s);
  contacts_.update(m.normal_force.data());
  Eigen::Vector3d p, v;
  auto kind = rpc::interface::EstimatorKind::kKf;
  if (cfg_.mode == EstimatorMode::kSimple) {
    simple_.update(m, contacts_, dt);
    p = simple_.position();
    v = simple_.velocity();
    kind = rpc::interface::EstimatorKind::kSimple;
  } else {
    kf_.update(m, contacts_, dt);
    p = kf_.position();
    v = kf_.velocity();
  }
  if (!fill_state(s, p, v, kind, out)) {
    simple_.reset();
    kf_.reset();
    return reject("estimate not finite: filter re-initialised");
  }
  return UpdateResult::kPublished;
}

UpdateResult StateEstimator::update_cheater(const rpc::interface::SensorData& s,
                                            const rpc::interface::GroundTruth& gt,
                                            rpc::interface::RobotState& out) {
  if (gt.seq != s.seq || !validator_.ground_truth_ok(gt)) {
    return reject("GROUND_TRUTH rejected: seq mismatch, NaN/Inf or foot count");
  }
  double dt = 0.0;
  const UpdateResult r = screen(s, dt);
  if (r != UpdateResult::kPublished) return r;
  const LegMeasurement& m = kin_.compute(s, gt.base_quat_WB, gt.base_ang_vel_W);
  contacts_.update(m.normal_force.data());  // kept warm for a switch of mode; STATE uses gt
  if (!fill_state(s, gt.base_pos_W, gt.base_lin_vel_W, rpc::interface::EstimatorKind::kCheater, out))
    return reject("cheater state not finite");
  for (int i = 0; i < num_feet(); ++i)
    out.foot_contact[static_cast<std::size_t>(i)] = gt.foot_contact[static_cast<std::size_t>(i)];
  return UpdateResult::kPublished;
}

bool StateEstimator::fill_state(const rpc::interface::SensorData& s, const Eigen::Vector3d& p_W,
                                const Eigen::Vector3d& v_W, rpc::interface::EstimatorKind kind,
                                rpc::interface::RobotState& out) const {
  const LegMeasurement& m = kin_.measurement();
  const Eigen::Vector3d com = p_W + m.com_rel_W;
  const Eigen::Vector3d vcom = v_W + m.vcom_rel_W;
  const Eigen::Vector3d dcm = com + vcom / omega_;
  if (!finite3(p_W) || !finite3(v_W) || !finite3(m.omega_W) || !m.quat_WB.coeffs().allFinite() ||
      !finite3(dcm)) {
    return false;
  }
  out.utime = s.utime;
  out.seq = s.seq;
  out.base_quat_WB = m.quat_WB;
  out.base_pos_W = p_W;
  out.base_lin_vel_W = v_W;
  out.base_ang_vel_W = m.omega_W;
  out.com_W = com;
  out.com_vel_W = vcom;
  out.dcm_W = dcm;
  out.q = s.q;
  out.qd = s.qd;
  for (int i = 0; i < num_feet(); ++i)
    out.foot_contact[static_cast<std::size_t>(i)] = contacts_.contact(i);
  out.estimator = kind;
  out.rejected_inputs = static_cast<int32_t>(rejected_);
  return true;
}

}  // namespace rpc::estimation
