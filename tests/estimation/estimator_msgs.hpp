// Test helpers: drive a StateEstimator with LCM messages (SENSORS / GROUND_TRUTH in, STATE out)
// through rpc::codec, as the EstimatorNode does. A message whose counts are not the robot's is
// refused by the codec and counted by the estimator, like the node does.
#pragma once

#include <map>

#include "rpc/codec/codec.hpp"
#include "rpc/estimation/state_estimator.hpp"

namespace rpc::test {

struct EstimatorBuffers {
  rpc::interface::SensorData s;
  rpc::interface::GroundTruth gt;
  rpc::interface::RobotState st;
};

inline EstimatorBuffers& buffers_of(const rpc::estimation::StateEstimator& est) {
  static std::map<const void*, EstimatorBuffers> all;  // test helper: one set per estimator
  EstimatorBuffers& b = all[&est];
  if (b.s.num_joints() != est.num_joints() || b.s.num_feet() != est.num_feet()) {
    est.init_sensors(b.s);
    est.init_ground_truth(b.gt);
    est.init_state(b.st);
  }
  return b;
}

inline void init_state(const rpc::estimation::StateEstimator& est, rpc::state_t& out) {
  rpc::codec::to_msg(buffers_of(est).st, out);
}

inline rpc::estimation::UpdateResult update(rpc::estimation::StateEstimator& est, const rpc::sensors_t& m,
                                            rpc::state_t& out) {
  EstimatorBuffers& b = buffers_of(est);
  if (!rpc::codec::from_msg(m, b.s)) {
    est.count_rejected("SENSORS rejected: joint/foot count or array size mismatch");
    return rpc::estimation::UpdateResult::kRejected;
  }
  const auto r = est.update(b.s, b.st);
  if (r == rpc::estimation::UpdateResult::kPublished) rpc::codec::to_msg(b.st, out);
  return r;
}

inline rpc::estimation::UpdateResult update_cheater(rpc::estimation::StateEstimator& est, const rpc::sensors_t& m,
                                                    const rpc::ground_truth_t& g, rpc::state_t& out) {
  EstimatorBuffers& b = buffers_of(est);
  if (!rpc::codec::from_msg(m, b.s) || !rpc::codec::from_msg(g, b.gt)) {
    est.count_rejected("SENSORS / GROUND_TRUTH rejected: count mismatch");
    return rpc::estimation::UpdateResult::kRejected;
  }
  const auto r = est.update_cheater(b.s, b.gt, b.st);
  if (r == rpc::estimation::UpdateResult::kPublished) rpc::codec::to_msg(b.st, out);
  return r;
}

}  // namespace rpc::test
