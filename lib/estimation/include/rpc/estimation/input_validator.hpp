// Gatekeeper of the estimator's input: a SENSORS sample is used only if it is
// well-formed, finite and newer than the last accepted one.
//
// Verdicts, in the order checked:
//   kBadSize   num_joints / num_feet or array sizes differ from the model/config
//   kNonFinite any NaN/Inf in q, qd, tau, imu_quat, imu_gyro, imu_accel, foot_wrench,
//              or an IMU quaternion whose norm is not within [0.5, 2]
//   kRepeat    exactly the last accepted tick again (same seq AND same utime): a lockstep
//              bridge re-sends SENSORS(k) every 100 ms while it waits for the command, so a
//              late controller can catch up. Not fed to the filter and not counted as
//              rejected; the process re-publishes the STATE it already computed for k.
//   kStale     seq <= last accepted seq, or utime <= last accepted utime
//   kOk        accepted: becomes the new reference for staleness.
// ground_truth_finite() checks a GROUND_TRUTH sample for cheater mode.
// Real-time safety: no allocation.
#pragma once

#include <cstdint>

#include "rpc/ground_truth_t.hpp"
#include "rpc/sensors_t.hpp"

namespace rpc::estimation {

enum class InputVerdict { kOk, kBadSize, kNonFinite, kRepeat, kStale };

const char* to_string(InputVerdict v);

class InputValidator {
 public:
  InputValidator(int num_joints, int num_feet) : num_joints_(num_joints), num_feet_(num_feet) {}

  /// Classifies `s`; on kOk remembers its seq/utime.
  InputVerdict check(const rpc::sensors_t& s);
  /// True if every number of the base pose/twist and the contact count fit.
  bool ground_truth_ok(const rpc::ground_truth_t& gt) const;

  int64_t last_seq() const { return last_seq_; }
  int64_t last_utime() const { return last_utime_; }
  bool has_reference() const { return has_ref_; }
  void reset() { has_ref_ = false; }

 private:
  bool sizes_ok(const rpc::sensors_t& s) const;
  static bool finite_ok(const rpc::sensors_t& s);

  int num_joints_;
  int num_feet_;
  bool has_ref_ = false;
  int64_t last_seq_ = 0;
  int64_t last_utime_ = 0;
};

}  // namespace rpc::estimation
