// MpcNode (rpc_mpc): the convex MPC in its own process (mpc.process, docs/mpc.md). Answers every
// MPC_REQUEST with one MPC_PLAN (same request_id, utime and seq): it owns the LocomotionMpc
// (contact events, ground heights, warm start, the capture-point footholds' last plan), built by
// the same policy as the controller's (make_mpc_model) from the same controller config:
//   --config config/controller/<robot>.yaml [--mpc-inertia nominal|predicted]
// A request's reset runs LocomotionMpc::reset(time) first (mpc-start), its gait (0 stand, 1 the
// configured one) is set when it changes. Event-driven: the plan is computed in the handler.
// A request whose counts are not the config's or that is not finite is refused and counted
// (PROCESS_STATUS rejected / last_error), and not answered (the controller times out).
// Real-time: the handler does not allocate once warm (except at a gait change, as the controller's).
#pragma once

#include <memory>

#include "rpc/controller/controller_config.hpp"
#include "rpc/model/robot_system.hpp"
#include "rpc/mpc/inertia_predictor.hpp"
#include "rpc/mpc/locomotion_mpc.hpp"
#include "rpc/mpc_plan_t.hpp"
#include "rpc/mpc_request_t.hpp"
#include "rpc/node/node.hpp"

namespace rpc::controller {

class MpcNode final : public rpc::node::Node {
 public:
  MpcNode(rpc::node::NodeContext& ctx, const ControllerConfig& cfg);
  /// From the command line (see above). Throws ConfigError naming file and key.
  static std::unique_ptr<rpc::node::Node> make(rpc::node::NodeContext& ctx);

  void start() override;
  int64_t plans() const { return plans_; }
  const rpc::mpc::LocomotionMpc& mpc() const { return *loco_; }

 private:
  void on_request(const rpc::mpc_request_t& m);

  ControllerConfig cfg_;
  std::unique_ptr<rpc::model::RobotSystem> robot_;
  rpc::mpc::GaitTable stand_, gait_;
  std::unique_ptr<rpc::mpc::LocomotionMpc> loco_;
  std::unique_ptr<rpc::mpc::InertiaPredictor> predictor_;
  rpc::mpc::LocomotionInput in_;
  Eigen::MatrixXd joint_plan_;
  rpc::mpc_plan_t plan_msg_{};
  rpc::bus::ChannelStats* requests_;
  int nc_ = 0;
  int gait_in_use_ = 0;  // 0 stand, 1 the configured gait
  bool warned_joints_ = false;
  int64_t plans_ = 0;
};

}  // namespace rpc::controller
