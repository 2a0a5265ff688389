#include "rpc/estimation/input_validator.hpp"

#include <cmath>

namespace rpc::estimation {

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

bool InputValidator::sizes_ok(const rpc::interface::SensorData& s) const {
  return s.num_joints() == num_joints_ && s.num_feet() == num_feet_;
}

bool InputValidator::finite_ok(const rpc::interface::SensorData& s) {
  if (!s.q.allFinite() || !s.qd.allFinite() || !s.tau.allFinite() || !s.imu_quat_WI.coeffs().allFinite() ||
      !s.imu_gyro_I.allFinite() || !s.imu_accel_I.allFinite() || !s.foot_wrench_S.allFinite()) {
    return false;
  }
  const double n2 = s.imu_quat_WI.squaredNorm();
  return n2 >= 0.25 && n2 <= 4.0;
}

InputVerdict InputValidator::check(const rpc::interface::SensorData& s) {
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

bool InputValidator::ground_truth_ok(const rpc::interface::GroundTruth& gt) const {
  return gt.num_feet() == num_feet_ && gt.base_pos_W.allFinite() && gt.base_quat_WB.coeffs().allFinite() &&
         gt.base_lin_vel_W.allFinite() && gt.base_ang_vel_W.allFinite();
}

}  // namespace rpc::estimation
