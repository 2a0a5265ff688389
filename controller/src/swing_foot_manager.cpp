#include "rpc/controller/swing_foot_manager.hpp"

#include <algorithm>
#include <cmath>

namespace rpc::controller {

SwingFootManager::SwingFootManager(const rpc::model::RobotSystem& robot, int frame,
                                   rpc::wbc::Task& pos, rpc::wbc::Task& ori,
                                   rpc::wbc::Contact& contact, double weight_ramp)
    : robot_(robot), frame_(frame), pos_(pos), ori_(ori), contact_(contact), weight_ramp_(weight_ramp),
      pos_weight_(pos), ori_weight_(ori) {
  pos_.set_enabled(false);
  ori_.set_enabled(false);
}

void SwingFootManager::lift_off(double t0, double t1, const rpc::planning::Footstep& target,
                                double h) {
  t0_ = t0;
  t1_ = std::max(t1, t0 + 1e-3);
  target_ = target;
  const Eigen::Vector3d p0 = sole_position();
  h_ = h + 0.5 * std::abs(target.position.z() - p0.z());  // the apex clears the higher end by h
  const Eigen::Quaterniond q0 = sole_orientation();
  line_ = rpc::interp::MinJerkCurveVec<3>(t0_, t1_, p0, target.position);
  Eigen::Quaterniond q1 = target.orientation;
  if (q0.dot(q1) < 0.0) q1.coeffs() = -q1.coeffs();
  ori_curve_ = rpc::interp::HermiteQuaternionCurve(t0_, t1_, q0, Eigen::Vector3d::Zero(), q1,
                                                   Eigen::Vector3d::Zero());
  contact_.set_active(false);
  if (!landing_) {  // the tasks' weights now are their nominal ones
    pos_weight_.set_nominal(pos_.weight());
    ori_weight_.set_nominal(ori_.weight());
  }
  landing_ = false;
  pos_.set_enabled(true);
  ori_.set_enabled(true);
  if (weight_ramp_ > 0.0) {
    pos_weight_.ramp(t0_, weight_ramp_, kMinWeightScale, 1.0);
    ori_weight_.ramp(t0_, weight_ramp_, kMinWeightScale, 1.0);
  }
  swinging_ = true;
  update(t0);
}

void SwingFootManager::update(double t) {
  if (landing_) {  // holding the footstep while the weights ramp down
    pos_weight_.update(t);
    ori_weight_.update(t);
    if (t >= t_landed_ + weight_ramp_) {
      pos_.set_enabled(false);
      ori_.set_enabled(false);
      pos_weight_.ramp(t, 0.0, 1.0, 1.0);  // restore the nominal weights
      ori_weight_.ramp(t, 0.0, 1.0, 1.0);
      pos_weight_.update(t);
      ori_weight_.update(t);
      landing_ = false;
    }
    return;
  }
  if (!swinging_) return;
  if (weight_ramp_ > 0.0) {
    pos_weight_.update(t);
    ori_weight_.update(t);
  }
  Eigen::Vector3d p, v, a;
  line_.evaluate(t, p, v, a);
  if (t > t1_ && search_speed_ > 0.0) {  // late contact: keep descending, down to the search depth
    const double depth = std::min(search_speed_ * (t - t1_), max_search_depth_);
    p.z() -= depth;
    if (depth < max_search_depth_) v.z() = -search_speed_;
  }
  const double T = t1_ - t0_;
  const double s = std::clamp((t - t0_) / T, 0.0, 1.0);
  const double b = 16.0 * s * s * (1.0 - s) * (1.0 - s);
  const double db = 32.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / T;
  const double ddb = 32.0 * (1.0 - 6.0 * s + 6.0 * s * s) / (T * T);
  p.z() += h_ * b;
  v.z() += h_ * db;
  a.z() += (s > 0.0 && s < 1.0) ? h_ * ddb : 0.0;
  pos_.set_desired_pos(p);
  pos_.set_desired_vel(v);
  pos_.set_desired_acc(a);
  Eigen::Quaterniond q;
  Eigen::Vector3d w, dw;
  ori_curve_.evaluate(t, q, w, dw);
  ori_.set_desired_pos(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
  ori_.set_desired_vel(w);
  ori_.set_desired_acc(dw);
}

void SwingFootManager::touch_down(double t) {
  contact_.set_active(true);
  swinging_ = false;
  if (weight_ramp_ > 0.0) {  // hold the footstep (the curve's end) while the weights ramp down
    // Hold the sole where it touched: an early contact stays where the ground is.
    const Eigen::Quaterniond q = sole_orientation();
    const Eigen::Vector3d p = sole_position();
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();  // a plain vector: an expression would be
                                                           // evaluated into a heap temporary by Ref
    const Eigen::Vector4d q_wxyz(q.w(), q.x(), q.y(), q.z());
    pos_.set_desired_pos(p);
    pos_.set_desired_vel(zero);
    pos_.set_desired_acc(zero);
    ori_.set_desired_pos(q_wxyz);
    ori_.set_desired_vel(zero);
    ori_.set_desired_acc(zero);
    pos_weight_.ramp(t, weight_ramp_, 1.0, kMinWeightScale);
    ori_weight_.ramp(t, weight_ramp_, 1.0, kMinWeightScale);
    t_landed_ = t;
    landing_ = true;
    update(t);
    return;
  }
  pos_.set_enabled(false);
  ori_.set_enabled(false);
}

double SwingFootManager::height_above_target() const {
  return sole_position().z() - target_.position.z();
}

}  // namespace rpc::controller
