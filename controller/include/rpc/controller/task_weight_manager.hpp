// TaskWeightManager: ramps a task's weight vector linearly between two scales
// of its nominal weight (the implicit-hierarchy transitions of IHWBC, e.g. a
// foot task from contact-level to swing-level weight).
// Real-time safety: no allocation after construction.
#pragma once

#include <algorithm>

#include "rpc/wbc/task.hpp"

namespace rpc::controller {

class TaskWeightManager {
 public:
  explicit TaskWeightManager(rpc::wbc::Task& task) : task_(task), nominal_(task.weight()), w_(task.weight()) {}

  void ramp(double t0, double duration, double from_scale, double to_scale) {
    t0_ = t0;
    duration_ = std::max(duration, 1e-9);
    from_ = from_scale;
    to_ = to_scale;
  }
  void update(double t) {
    const double s = std::clamp((t - t0_) / duration_, 0.0, 1.0);
    w_ = nominal_ * (from_ + s * (to_ - from_));
    task_.set_weight(w_);
  }
  /// New nominal weight (the task gain handler changed it).
  void set_nominal(const Eigen::VectorXd& w) { nominal_ = w; }

 private:
  rpc::wbc::Task& task_;
  Eigen::VectorXd nominal_, w_;
  double t0_ = 0.0, duration_ = 1e-9, from_ = 1.0, to_ = 1.0;
};

}  // namespace rpc::controller
