// PdHoldNode: the smallest controller. Answers every SENSORS (or STATE) tick with a
// JOINT_COMMAND holding the joint positions of the first tick it saw, with gains --kp/--kd,
// echoing the tick's seq and utime (which is what lockstep needs). Used by the lockstep tests
// and the real-time-factor benchmark.
//   rpc_pd_hold [--input SENSORS|STATE] [--kp 300] [--kd 5] [--exit-after-ticks N]
// With --exit-after-ticks it finishes after N ticks: exit 0 if it saw no seq gap, 3 otherwise
// (it prints the count of missing ticks either way).
#pragma once

#include <memory>

#include "rpc/auth/auth.hpp"
#include "rpc/joint_command_t.hpp"
#include "rpc/node/node.hpp"

namespace rpc::tools {

class PdHoldNode final : public rpc::node::Node {
 public:
  explicit PdHoldNode(rpc::node::NodeContext& ctx);
  static std::unique_ptr<rpc::node::Node> make(rpc::node::NodeContext& ctx) { return std::make_unique<PdHoldNode>(ctx); }
  void start() override { status().set_state(rpc::runtime::ProcessState::kRunning); }
  void stop() override;

 private:
  template <class Msg>
  void on_tick(const Msg& m);

  rpc::joint_command_t cmd_{};
  bool init_ = false;
  double kp_, kd_;
  int64_t exit_after_;
  int64_t last_seq_ = -1, gaps_ = 0, ticks_ = 0;
  std::unique_ptr<rpc::auth::Signer> signer_;  ///< --auth-key: JOINT_COMMAND signed
};

}  // namespace rpc::tools
