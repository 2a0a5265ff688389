#include "rpc/controller/task_gain_handler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace rpc::controller {

TaskGainHandler::TaskGainHandler(rpc::wbc::TCIContainer& tci) : tci_(tci), scratch_(kMaxDim) {}

bool TaskGainHandler::refuse(int32_t id, const char* why) {
  last_id_ = id;
  last_ok_ = false;
  std::snprintf(reply_, sizeof(reply_), "refused: %s", why);
  return false;
}

bool TaskGainHandler::apply(int32_t request_id, const std::string& task, const std::string& field,
                            const double* values, int n, double ramp_time, double now) {
  rpc::wbc::Task* t = tci_.find_task(task);
  if (t == nullptr) return refuse(request_id, "unknown task");
  const int f = field == "kp" ? 0 : field == "kd" ? 1 : field == "weight" ? 2 : -1;
  if (f < 0) return refuse(request_id, "field must be kp, kd or weight");
  const int d = t->dim();
  if (d > kMaxDim) return refuse(request_id, "task too large");
  if (n != 1 && n != d) return refuse(request_id, "wrong number of values for this task");
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(values[i]) || values[i] < 0.0) return refuse(request_id, "values must be finite and >= 0");
  }
  if (!std::isfinite(ramp_time) || ramp_time < 0.0) return refuse(request_id, "ramp time must be >= 0");
  Ramp* slot = nullptr;
  for (auto& r : ramps_) {  // replace a ramp on the same task/field, else take a free slot
    if (r.active && r.task == t && r.field == f) slot = &r;
  }
  for (auto& r : ramps_) {
    if (slot == nullptr && !r.active) slot = &r;
  }
  if (slot == nullptr) return refuse(request_id, "too many gain ramps in progress");
  const Eigen::VectorXd& cur = f == 0 ? t->kp() : f == 1 ? t->kd() : t->weight();
  slot->task = t;
  slot->field = f;
  slot->dim = d;
  slot->t0 = now;
  slot->duration = ramp_time;
  for (int i = 0; i < d; ++i) {
    slot->from[static_cast<std::size_t>(i)] = cur[i];
    slot->to[static_cast<std::size_t>(i)] = values[n == 1 ? 0 : i];
  }
  slot->active = true;
  last_id_ = request_id;
  last_ok_ = true;
  int len = std::snprintf(reply_, sizeof(reply_), "%s.%s =", task.c_str(), field.c_str());
  for (int i = 0; i < n && len < static_cast<int>(sizeof(reply_)) - 16; ++i) {
    len += std::snprintf(reply_ + len, sizeof(reply_) - static_cast<std::size_t>(len), " %g", values[i]);
  }
  if (len < static_cast<int>(sizeof(reply_)) - 24) {
    std::snprintf(reply_ + len, sizeof(reply_) - static_cast<std::size_t>(len), " (ramp %.2f s)", ramp_time);
  }
  update(now);
  return true;
}

void TaskGainHandler::update(double now) {
  for (auto& r : ramps_) {
    if (!r.active) continue;
    const double s = r.duration > 0.0 ? std::clamp((now - r.t0) / r.duration, 0.0, 1.0) : 1.0;
    auto v = scratch_.head(r.dim);
    for (int i = 0; i < r.dim; ++i) {
      const auto k = static_cast<std::size_t>(i);
      v[i] = r.from[k] + s * (r.to[k] - r.from[k]);
    }
    if (r.field == 0) r.task->set_kp(v);
    else if (r.field == 1) r.task->set_kd(v);
    else r.task->set_weight(v);
    if (s >= 1.0) r.active = false;
  }
}

int TaskGainHandler::active_ramps() const {
  return static_cast<int>(std::count_if(ramps_.begin(), ramps_.end(), [](const Ramp& r) { return r.active; }));
}

}  // namespace rpc::controller
