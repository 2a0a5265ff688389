#include "rpc/estimation/input_validator.hpp"

#include <cmath>

namespace rpc::estimation {

namespace {

bool all_finite(const double* x, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) return false;
  }
  return true;
}

}  // namespace

const char* to_string(InputVerdict v) {
  switch (v) {
    case InputVerdict::kOk:
      return "ok";
    case InputVerdict::kBadSize:
      return "SENSORS rejected: joint/foot count or array size mismatch";
    case InputVerdict::kNonFinite:
      return "SENSORS rejected: NaN/Inf or invalid IMU quaternion";
    case InputVerdict::kRepeat:
      return "SENSORS repeated (same seq and utime)";
    case InputVerdict::kStale:
      return "SENSORS rejected: stale (seq or utime not increasing)";
  }
  return "?";
}

bool InputValidator::sizes_ok(const rpc::sensors_t& s) const {
  const auto nj = static_cast<std::size_t>(num_joints_);
  if (s.num_joints != num_joints_ || s.q.size() != nj || s.qd.size() != nj || s.tau.size() != nj)
    return false;
  if (s.num_feet != num_feet_ || s.foot_wrench.size() != static_cast<std::size_t>(num_feet_))
    return false;
  for (const auto& w : s.foot_wrench) {
    if (w.size() != 6) return false;
  }
  return true;
}

bool InputValidator::finite_ok(const rpc::sensors_t& s) {
  if (!all_finite(s.q.data(), s.q.size()) || !all_finite(s.qd.data(), s.qd.size()) ||
      !all_finite(s.tau.data(), s.tau.size())) {
    return false;
  }
  if (!all_finite(s.imu_quat, 4) || !all_finite(s.imu_gyro, 3) || !all_finite(s.imu_accel, 3))
    return false;
  for (const auto& w : s.foot_wrench) {
    if (!all_finite(w.data(), w.size())) return false;
  }
  const double n2 = s.imu_quat[0] * s.imu_quat[0] + s.imu_quat[1] * s.imu_quat[1] +
                    s.imu_quat[2] * s.imu_quat[2] + s.imu_quat[3] * s.imu_quat[3];
  return n2 >= 0.25 && n2 <= 4.0;
}

InputVerdict InputValidator::check(const rpc::sensors_t& s) {
  if (!sizes_ok(s)) return InputVerdict::kBadSize;
  if (!finite_ok(s)) return InputVerdict::kNonFinite;
  if (has_ref_) {
    if (s.seq == last_seq_ && s.utime == last_utime_) return InputVerdict::kRepeat;
    if (s.seq <= last_seq_ || s.utime <= last_utime_) return InputVerdict::kStale;
  }
  has_ref_ = true;
  last_seq_ = s.seq;
  last_utime_ = s.utime;
  return InputVerdict::kOk;
}

bool InputValidator::ground_truth_ok(const rpc::ground_truth_t& gt) const {
  if (gt.num_feet != num_feet_ || gt.foot_contact.size() != static_cast<std::size_t>(num_feet_))
    return false;
  return all_finite(gt.base_pos, 3) && all_finite(gt.base_quat, 4) &&
         all_finite(gt.base_lin_vel, 3) && all_finite(gt.base_ang_vel, 3);
}

}  // namespace rpc::estimation
