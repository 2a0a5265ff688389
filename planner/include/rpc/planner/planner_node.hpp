// PlannerNode: answers every PLAN_REQUEST with one LOCOMOTION_PLAN (same request_id): footsteps
// from the request's stance soles, the contact schedule, DCM and CoM Hermite pieces and the
// final pelvis pose (PlanBuilder). A request it cannot satisfy is answered with
// accepted = false and the reason, which also becomes PROCESS_STATUS.last_error. Plans are
// computed in the handler, as soon as the request arrives (event-driven: no wall-clock timing
// decides anything); the controller holds the tick at the plan's start until the plan is there,
// so lockstep runs are reproducible. Its compute times (PROCESS_STATUS) are the planning times.
//   --config config/planner/<robot>.yaml
#pragma once

#include <memory>

#include "rpc/locomotion_plan_t.hpp"
#include "rpc/node/node.hpp"
#include "rpc/plan_request_t.hpp"
#include "rpc/planner/plan_builder.hpp"

namespace rpc::planner {

class PlannerNode final : public rpc::node::Node {
 public:
  PlannerNode(rpc::node::NodeContext& ctx, const PlannerConfig& cfg);
  static std::unique_ptr<rpc::node::Node> make(rpc::node::NodeContext& ctx);
  void start() override;
  int64_t plans() const { return plans_; }

 private:
  void on_request(const rpc::plan_request_t& m);

  PlanBuilder builder_;
  rpc::planning::PlanRequest request_;
  rpc::planning::LocomotionPlan plan_;
  rpc::locomotion_plan_t plan_msg_{};
  rpc::bus::ChannelStats* requests_;
  int64_t plans_ = 0;
};

}  // namespace rpc::planner
