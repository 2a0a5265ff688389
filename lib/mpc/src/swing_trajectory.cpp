#include "rpc/mpc/swing_trajectory.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace rpc::mpc {

void SwingConfig::validate() const {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("SwingConfig." + what);
  };
  if (!(apex_height > 0.0)) fail("apex_height must be > 0");
  if (!(liftoff_speed >= 0.0)) fail("liftoff_speed must be >= 0");
  if (!(touchdown_speed >= 0.0)) fail("touchdown_speed must be >= 0");
  if (!(search_speed >= 0.0)) fail("search_speed must be >= 0");
  if (!(max_search_depth >= 0.0)) fail("max_search_depth must be >= 0");
}

bool SwingTrajectory::start(double t0, double t1, const Eigen::Vector3d& p0,
                            const Eigen::Vector3d& target) {
  if (!(t1 - t0 >= kMinDuration)) return false;
  t0_ = t0;
  t1_ = t1;
  t_mid_ = 0.5 * (t0 + t1);
  target_ = target;
  z_apex_ = std::max(p0.z(), target.z()) + config_.apex_height;
  const Eigen::Vector2d zero2 = Eigen::Vector2d::Zero();
  xy_ = rpc::interp::MinJerkCurveVec<2>(t0, t1, p0.head<2>(), zero2, zero2, target.head<2>(), zero2,
                                        zero2);
  up_ =
      rpc::interp::MinJerkCurve(t0, t_mid_, p0.z(), config_.liftoff_speed, 0.0, z_apex_, 0.0, 0.0);
  down_ = rpc::interp::MinJerkCurve(t_mid_, t1, z_apex_, 0.0, 0.0, target.z(),
                                    -config_.touchdown_speed, 0.0);
  active_ = true;
  return true;
}

bool SwingTrajectory::retarget(double t, const Eigen::Vector3d& target) {
  if (!active_ || !(t1_ - t >= kMinDuration)) return false;
  const double ts = std::max(t, t0_);
  Eigen::Vector2d p, v, a;
  xy_.evaluate(ts, p, v, a);
  if (t1_ - ts >= kMinDuration) {
    xy_ = rpc::interp::MinJerkCurveVec<2>(ts, t1_, p, v, a, target.head<2>(),
                                          Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  }
  if (ts < t_mid_) {
    down_ = rpc::interp::MinJerkCurve(t_mid_, t1_, z_apex_, 0.0, 0.0, target.z(),
                                      -config_.touchdown_speed, 0.0);
  } else {
    const rpc::interp::ScalarSample z = down_.evaluate(ts);
    down_ = rpc::interp::MinJerkCurve(ts, t1_, z.pos, z.vel, z.acc, target.z(),
                                      -config_.touchdown_speed, 0.0);
  }
  target_ = target;
  return true;
}

void SwingTrajectory::evaluate(double t, Eigen::Vector3d& p, Eigen::Vector3d& v,
                               Eigen::Vector3d& a) const {
  Eigen::Vector2d pxy, vxy, axy;
  xy_.evaluate(t, pxy, vxy, axy);
  const rpc::interp::ScalarSample z = t < t_mid_ ? up_.evaluate(t) : down_.evaluate(t);
  p << pxy, z.pos;
  v << vxy, z.vel;
  a << axy, z.acc;
  if (t > t1_) {  // late touchdown: keep searching downwards
    const double depth = config_.search_speed * (t - t1_);
    const bool searching = depth < config_.max_search_depth;
    p = target_;
    p.z() -= searching ? depth : config_.max_search_depth;
    v.setZero();
    a.setZero();
    if (searching) v.z() = -config_.search_speed;
  }
}

Eigen::Vector3d SwingTrajectory::position(double t) const {
  Eigen::Vector3d p, v, a;
  evaluate(t, p, v, a);
  return p;
}

}  // namespace rpc::mpc
