#include "rpc/planning/dcm_segment.hpp"

#include <algorithm>
#include <cmath>

namespace rpc::planning {

using Eigen::Vector3d;

DcmSegment DcmSegment::exponential(double t0, double duration, const Vector3d& vrp,
                                   const Vector3d& dcm_start, const Vector3d& com_start,
                                   double omega) {
  DcmSegment s;
  s.t0_ = t0;
  s.duration_ = duration;
  s.omega_ = omega;
  s.vrp_ = vrp;
  s.c_ = dcm_start - vrp;
  s.com_k_ = com_start - vrp - 0.5 * s.c_;
  return s;
}

DcmSegment DcmSegment::cubic(double t0, double duration, const Vector3d& dcm_start,
                             const Vector3d& dcm_vel_start, const Vector3d& dcm_end,
                             const Vector3d& dcm_vel_end, const Vector3d& com_start, double omega) {
  DcmSegment s;
  s.is_cubic_ = true;
  s.t0_ = t0;
  s.duration_ = duration;
  s.omega_ = omega;
  s.cubic_ = rpc::interp::HermiteCurveVec<3>(0.0, duration, dcm_start, dcm_vel_start, dcm_end,
                                             dcm_vel_end);
  Vector3d p, v, a;
  s.cubic_.evaluate(0.0, p, v, a);
  const Vector3d xp0 =
      p - v / omega + a / (omega * omega) - s.cubic_.jerk() / (omega * omega * omega);
  s.com_k_ = com_start - xp0;
  return s;
}

double DcmSegment::tau(double t) const { return std::min(std::max(t - t0_, 0.0), duration_); }

void DcmSegment::dcm(double t, Vector3d& pos, Vector3d& vel) const {
  const double tt = tau(t);
  if (is_cubic_) {
    Vector3d acc;
    cubic_.evaluate(tt, pos, vel, acc);
    return;
  }
  const double e = std::exp(omega_ * tt);
  pos = vrp_ + e * c_;
  vel = (omega_ * e) * c_;
}

void DcmSegment::com(double t, Vector3d& pos, Vector3d& vel) const {
  const double tt = tau(t);
  const double w = omega_, em = std::exp(-w * tt);
  if (is_cubic_) {
    Vector3d p, v, a;
    cubic_.evaluate(tt, p, v, a);
    const Vector3d j = cubic_.jerk();
    pos = p - v / w + a / (w * w) - j / (w * w * w) + em * com_k_;
    vel = v - a / w + j / (w * w) - (w * em) * com_k_;
    return;
  }
  const double ep = std::exp(w * tt);
  pos = vrp_ + (0.5 * ep) * c_ + em * com_k_;
  vel = (0.5 * w * ep) * c_ - (w * em) * com_k_;
}

}  // namespace rpc::planning
