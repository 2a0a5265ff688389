// Gatekeeper of the estimator's input: a SENSORS sample is used only if it is
// well-formed, finite and newer than the last accepted one.
//
// Verdicts, in the order checked:
//   kBadSize   joint / foot count differs from the model/config (also reported by the node when
//              the SENSORS message itself has other counts: rpc::codec refuses it)
//   kNonFinite any NaN/Inf in q, qd, tau, the IMU quaternion, gyro, accelerometer, foot wrenches,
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

#include "rpc/interface/ground_truth.hpp"
#include "rpc/interface/sensor_data.hpp"

namespace rpc::estimation {

enum class InputVerdict { kOk, kBadSize, kNonFinite, kRepeat, kStale };

const char* to_string(InputVerdict v);

class InputValidator {
 public:
  InputValidator(int num_joints, int num_feet) : num_joints_(num_joints), num_feet_(num_feet) {}

  /// Classifies `s`; on kOk remembers its seq/utime.
  InputVerdict check(const rpc::interface::SensorData& s);
  /// True if every number of the base pose/twist and the contact count fit.
  bool ground_truth_ok(const rpc::interface::GroundTruth& gt) const;

  int64_t last_seq() const { return last_seq_; }
  int64_t last_utime() const { return last_utime_; }
  bool has_reference() const { return has_ref_; }
  void reset() { has_ref_ = false; }

 private:
  bool sizes_ok(const rpc::interface::SensorData& s) const;
  static bool finite_ok(const rpc::interface::SensorData& s);

  int num_joints_;
  int num_feet_;
  bool has_ref_ = false;
  int64_t last_seq_ = 0;
  int64_t last_utime_ = 0;
};

}  // namespace rpc::estimation
