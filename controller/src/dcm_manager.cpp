#include "rpc/controller/dcm_manager.hpp"

#include <algorithm>

#include "rpc/interp/hermite_curve_vec.hpp"

namespace rpc::controller {

using rpc::planning::HermiteSegment;

void DcmManager::start(const LocomotionPlan& plan, const Eigen::Quaterniond& torso_now) {
  plan_ = &plan;
  com_cursor_ = 0;
  dcm_cursor_ = 0;
  torso_ = rpc::interp::HermiteQuaternionCurve(plan.t_start, plan.t_start + 1e-3, torso_now,
                                               Eigen::Vector3d::Zero(), torso_now,
                                               Eigen::Vector3d::Zero());
}

std::size_t DcmManager::find(const std::vector<HermiteSegment>& segs, double tau,
                             std::size_t& cursor) const {
  const std::size_t n = segs.size();
  if (cursor >= n) cursor = 0;
  if (tau < segs[cursor].t0) {  // went back in time: binary search
    auto it = std::upper_bound(segs.begin(), segs.end(), tau,
                               [](double x, const HermiteSegment& s) { return x < s.t1; });
    cursor = it == segs.end() ? n - 1 : static_cast<std::size_t>(it - segs.begin());
  }
  while (cursor + 1 < n && tau >= segs[cursor].t1) ++cursor;
  return cursor;
}

void DcmManager::eval(const std::vector<HermiteSegment>& segs, double t, std::size_t& cursor,
                      Eigen::Vector3d& p, Eigen::Vector3d& v) const {
  const double tau = std::clamp(t - plan_->t_start, 0.0, plan_->duration);
  const HermiteSegment& s = segs[find(segs, tau, cursor)];
  const rpc::interp::HermiteCurveVec<3> c(s.t0, s.t1, s.p0, s.v0, s.p1, s.v1);
  Eigen::Vector3d a;
  c.evaluate(tau, p, v, a);
  if (t - plan_->t_start > plan_->duration) v.setZero();  // after the end: hold
}

Eigen::Vector3d DcmManager::com(double t) const {
  Eigen::Vector3d p, v;
  eval(plan_->com, t, com_cursor_, p, v);
  return p;
}

Eigen::Vector3d DcmManager::com_vel(double t) const {
  Eigen::Vector3d p, v;
  eval(plan_->com, t, com_cursor_, p, v);
  return v;
}

Eigen::Vector3d DcmManager::dcm(double t) const {
  Eigen::Vector3d p, v;
  eval(plan_->dcm, t, dcm_cursor_, p, v);
  return p;
}

Eigen::Vector3d DcmManager::dcm_vel(double t) const {
  Eigen::Vector3d p, v;
  eval(plan_->dcm, t, dcm_cursor_, p, v);
  return v;
}

void DcmManager::update(double t, const Eigen::Vector3d& com, const Eigen::Vector3d& com_vel) {
  if (plan_ == nullptr) return;
  const double w = plan_->omega;
  Eigen::Vector3d x, xd, xi, xid;
  eval(plan_->com, t, com_cursor_, x, xd);
  eval(plan_->dcm, t, dcm_cursor_, xi, xid);
  Eigen::Vector3d xdd = -w * (xd - xid);
  if (k_xi_ > 0.0) {
    const Eigen::Vector3d xi_meas = com + com_vel / w;
    xdd += k_xi_ * w * (xi - xi_meas);
  }
  fb_.set_com(x, xd, xdd);
  Eigen::Quaterniond q;
  Eigen::Vector3d om, al;
  torso_.evaluate(t, q, om, al);
  fb_.set_ori(q, om, al);
}

void DcmManager::plan_torso(double t0, double t1, const Eigen::Quaterniond& to) {
  const Eigen::Quaterniond from = torso_.orientation(t0);
  torso_ = rpc::interp::HermiteQuaternionCurve(
      t0, std::max(t1, t0 + 1e-3), from, Eigen::Vector3d::Zero(), to, Eigen::Vector3d::Zero());
}

}  // namespace rpc::controller
