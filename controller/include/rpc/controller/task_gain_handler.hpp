// TaskGainHandler: run-time task gains (the GAINS channel). A request names a
// task of the TCIContainer, a field (kp, kd or weight), one value per task
// dimension (or one for all) and a ramp time; the handler validates it
// (unknown task/field, wrong size, negative or non-finite values are refused
// with a reason) and ramps the field linearly from its current value.
// The reply text ("com.kp = 40 40 40 (ramp 0.50 s)" or the reason) goes to
// CONTROLLER_STATUS as the acknowledgement.
// Real-time safety: apply() and update() do not allocate (ramps live in a
// fixed pool; the reply is written into a fixed buffer). Requests are parsed
// from the decoded message in the process shell, between ticks.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "rpc/wbc/tci_container.hpp"

namespace rpc::controller {

class TaskGainHandler {
 public:
  static constexpr int kMaxRamps = 16;
  static constexpr int kMaxDim = 64;

  explicit TaskGainHandler(rpc::wbc::TCIContainer& tci);

  /// Starts a ramp at robot time `now`. Returns false (reply() says why) when refused.
  bool apply(int32_t request_id, const std::string& task, const std::string& field, const double* values, int n,
             double ramp_time, double now);
  /// Advances the active ramps to time `now` (called every tick).
  void update(double now);

  int32_t last_request_id() const { return last_id_; }
  bool last_ok() const { return last_ok_; }
  const char* reply() const { return reply_; }
  int active_ramps() const;

 private:
  struct Ramp {
    rpc::wbc::Task* task = nullptr;
    int field = 0;  // 0 kp, 1 kd, 2 weight
    int dim = 0;
    double t0 = 0.0, duration = 0.0;
    std::array<double, kMaxDim> from{}, to{};
    bool active = false;
  };
  bool refuse(int32_t id, const char* why);

  rpc::wbc::TCIContainer& tci_;
  std::array<Ramp, kMaxRamps> ramps_{};
  Eigen::VectorXd scratch_;
  int32_t last_id_ = -1;
  bool last_ok_ = false;
  char reply_[200] = {0};
};

}  // namespace rpc::controller
