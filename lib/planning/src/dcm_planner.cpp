#include "rpc/planning/dcm_planner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rpc/planning/yaw.hpp"

namespace rpc::planning {

using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

void require(bool ok, const char* field) {
  if (!ok) throw std::invalid_argument(std::string("DcmPlannerConfig.") + field + " out of range");
}

bool finite(const Footstep& f) {
  return f.position.allFinite() && f.orientation.coeffs().allFinite() &&
         f.orientation.norm() > 1e-6;
}

}  // namespace

DcmPlanner::DcmPlanner(const DcmPlannerConfig& config) : config_(config) {
  require(config.t_transfer > 0.0, "t_transfer");
  require(config.t_ds > 0.0, "t_ds");
  require(config.t_ss > 0.0, "t_ss");
  require(config.alpha_ds >= 0.0 && config.alpha_ds <= 1.0, "alpha_ds");
  require(config.t_settle >= 0.0, "t_settle");
  require(config.z_vrp > 0.0, "z_vrp");
  require(config.gravity > 0.0, "gravity");
  omega_ = config.omega();
  reserve(16);
}

void DcmPlanner::reserve(int max_steps) {
  const std::size_t n = std::size_t(std::max(max_steps, 0));
  vrp_.reserve(n + 1);
  xi_ini_.reserve(n + 1);
  swing_side_.reserve(n);
  segments_.reserve(2 * n + 2);
  phases_.reserve(2 * n + 2);
  pelvis_.reserve(2 * n + 2);
}

bool DcmPlanner::plan(double t_start, const DcmState& initial, const Footstep& left_stance,
                      const Footstep& right_stance, const std::vector<Footstep>& steps,
                      double t_transfer) {
  phases_.clear();
  segments_.clear();
  pelvis_.clear();
  if (!std::isfinite(t_start) || !std::isfinite(t_transfer) || !initial.com.allFinite() || !initial.dcm.allFinite() ||
      !initial.dcm_vel.allFinite() || !finite(left_stance) || !finite(right_stance)) {
    error_ = "non-finite initial state or stance feet";
    return false;
  }
  for (const Footstep& f : steps) {
    if (!finite(f)) {
      error_ = "non-finite footstep";
      return false;
    }
  }
  t_start_ = t_start;
  compute_vrps(left_stance, right_stance, steps);
  backward_recursion();
  build_segments(initial, t_transfer > 0.0 ? t_transfer : config_.t_transfer);
  build_pelvis(left_stance, right_stance, steps);
  t_end_ = phases_.back().t_end();
  error_ = "";
  return true;
}

void DcmPlanner::compute_vrps(const Footstep& left, const Footstep& right,
                              const std::vector<Footstep>& steps) {
  vrp_.clear();
  swing_side_.clear();
  const Vector3d up(0.0, 0.0, config_.z_vrp);
  Footstep cur_left = left, cur_right = right;
  for (const Footstep& f : steps) {
    const Footstep& stance = f.side == FootSide::Left ? cur_right : cur_left;
    vrp_.push_back(stance.position + up);
    swing_side_.push_back(f.side);
    (f.side == FootSide::Left ? cur_left : cur_right) = f;
  }
  vrp_.push_back(0.5 * (cur_left.position + cur_right.position) + up);
  final_left_ = cur_left;
  final_right_ = cur_right;
}

void DcmPlanner::backward_recursion() {
  const std::size_t m = vrp_.size();  // N + 1
  xi_ini_.resize(m);                  // within reserved capacity
  xi_ini_[m - 1] = vrp_[m - 1];
  const double decay = std::exp(-omega_ * (config_.t_ss + config_.t_ds));
  for (std::size_t k = m - 1; k-- > 0;) {
    xi_ini_[k] = vrp_[k] + decay * (xi_ini_[k + 1] - vrp_[k]);
  }
}

void DcmPlanner::push_phase(PhaseType type, double duration, int step, const DcmSegment& seg) {
  ContactPhase p;
  p.type = type;
  p.t_start = phases_.empty() ? t_start_ : phases_.back().t_end();
  p.duration = duration;
  p.step_index = step;
  phases_.push_back(p);
  segments_.push_back(seg);
}

void DcmPlanner::build_segments(const DcmState& initial, double t_transfer) {
  const double w = omega_, tds = config_.t_ds, a = config_.alpha_ds;
  const double grow_end = std::exp(w * (1.0 - a) * tds), decay_ini = std::exp(-w * a * tds);
  const std::size_t n_steps = swing_side_.size();
  Vector3d com = initial.com, com_v;
  // Initial transfer into the end of the first double support (VRP r_1).
  Vector3d xi_end = vrp_[0] + grow_end * (xi_ini_[0] - vrp_[0]);
  push_phase(PhaseType::InitialTransfer, t_transfer, -1,
             DcmSegment::cubic(t_start_, t_transfer, initial.dcm, initial.dcm_vel, xi_end,
                               w * (xi_end - vrp_[0]), com, w));
  for (std::size_t i = 0; i < n_steps; ++i) {
    segments_.back().com(phases_.back().t_end(), com, com_v);
    const Vector3d& r = vrp_[i];
    const PhaseType swing =
        swing_side_[i] == FootSide::Left ? PhaseType::LeftSwing : PhaseType::RightSwing;
    push_phase(swing, config_.t_ss, int(i),
               DcmSegment::exponential(phases_.back().t_end(), config_.t_ss, r, xi_end, com, w));
    segments_.back().com(phases_.back().t_end(), com, com_v);
    const Vector3d& rn = vrp_[i + 1];
    const Vector3d xi_ds0 = r + decay_ini * (xi_ini_[i + 1] - r);
    xi_end = rn + grow_end * (xi_ini_[i + 1] - rn);
    push_phase(PhaseType::DoubleSupport, tds, int(i),
               DcmSegment::cubic(phases_.back().t_end(), tds, xi_ds0, w * (xi_ds0 - r), xi_end,
                                 w * (xi_end - rn), com, w));
  }
  if (config_.t_settle > 0.0) {
    segments_.back().com(phases_.back().t_end(), com, com_v);
    push_phase(PhaseType::FinalSettle, config_.t_settle, -1,
               DcmSegment::exponential(phases_.back().t_end(), config_.t_settle, vrp_.back(),
                                       vrp_.back(), com, w));
  }
}

void DcmPlanner::build_pelvis(const Footstep& left, const Footstep& right,
                              const std::vector<Footstep>& steps) {
  double yaw_l = yaw_of(left.orientation), yaw_r = yaw_of(right.orientation);
  Quaterniond q = yaw_quaternion(mean_yaw(yaw_l, yaw_r));
  const Vector3d zero = Vector3d::Zero();
  for (const ContactPhase& p : phases_) {
    Quaterniond q_next = q;
    if (p.is_swing()) {
      const Footstep& f = steps[std::size_t(p.step_index)];
      (f.side == FootSide::Left ? yaw_l : yaw_r) = yaw_of(f.orientation);
      q_next = yaw_quaternion(mean_yaw(yaw_l, yaw_r));
    }
    pelvis_.emplace_back(p.t_start, p.t_end(), q, zero, q_next, zero);
    q = q_next;
  }
}

int DcmPlanner::phase_index(double t) const {
  // Last phase whose start is <= t (first phase for t before the start).
  const auto it = std::upper_bound(phases_.begin(), phases_.end(), t,
                                   [](double tt, const ContactPhase& p) { return tt < p.t_start; });
  return it == phases_.begin() ? 0 : int(it - phases_.begin()) - 1;
}

Vector3d DcmPlanner::dcm(double t) const {
  Vector3d p, v;
  segment(t).dcm(t, p, v);
  return p;
}

Vector3d DcmPlanner::dcm_vel(double t) const {
  Vector3d p, v;
  segment(t).dcm(t, p, v);
  return v;
}

Vector3d DcmPlanner::com(double t) const {
  Vector3d p, v;
  segment(t).com(t, p, v);
  return p;
}

Vector3d DcmPlanner::com_vel(double t) const {
  Vector3d p, v;
  segment(t).com(t, p, v);
  return v;
}

Vector3d DcmPlanner::vrp(double t) const {
  Vector3d p, v;
  segment(t).dcm(t, p, v);
  return p - v / omega_;
}

Quaterniond DcmPlanner::pelvis_orientation(double t) const {
  return pelvis_[std::size_t(phase_index(t))].orientation(t);
}

Vector3d DcmPlanner::pelvis_angular_velocity(double t) const {
  return pelvis_[std::size_t(phase_index(t))].angular_velocity(t);
}

void DcmPlanner::export_dcm_segments(double resolution, std::vector<HermiteSegment>& out) const {
  export_segments(resolution, false, out);
}

void DcmPlanner::export_com_segments(double resolution, std::vector<HermiteSegment>& out) const {
  export_segments(resolution, true, out);
}

void DcmPlanner::export_segments(double resolution, bool com,
                                 std::vector<HermiteSegment>& out) const {
  if (!(resolution > 0.0)) throw std::invalid_argument("export: resolution must be > 0");
  out.clear();
  for (std::size_t k = 0; k < phases_.size(); ++k) {
    const DcmSegment& seg = segments_[k];
    const int pieces = std::max(1, int(std::ceil(phases_[k].duration / resolution - 1e-9)));
    const double h = phases_[k].duration / pieces;
    for (int j = 0; j < pieces; ++j) {
      HermiteSegment s;
      s.t0 = phases_[k].t_start + j * h;
      s.t1 = j + 1 == pieces ? phases_[k].t_end() : s.t0 + h;
      if (com) {
        seg.com(s.t0, s.p0, s.v0);
        seg.com(s.t1, s.p1, s.v1);
      } else {
        seg.dcm(s.t0, s.p0, s.v0);
        seg.dcm(s.t1, s.p1, s.v1);
      }
      out.push_back(s);
    }
  }
}

}  // namespace rpc::planning
