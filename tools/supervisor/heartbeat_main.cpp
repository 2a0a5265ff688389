// rpc_heartbeat --name NAME [--exit-after S] [--exit-code C]
// The smallest node: PROCESS_STATUS at 20 Hz until SIGINT/SIGTERM (or --exit-after S of wall time,
// then exit C). Used by the supervisor tests.
#include <cstdlib>

#include "rpc/node/run_process.hpp"
#include "rpc/runtime/clock.hpp"

namespace {

class HeartbeatNode final : public rpc::node::Node {
 public:
  explicit HeartbeatNode(rpc::node::NodeContext& ctx)
      : Node(ctx, "heartbeat", 100),
        exit_after_us_(static_cast<int64_t>(std::atof(ctx.args.get("exit-after", "0").c_str()) * 1e6)),
        exit_code_(std::atoi(ctx.args.get("exit-code", "0").c_str())) {}
  void start() override {
    status().set_state(rpc::runtime::ProcessState::kRunning);
    t0_ = rpc::runtime::mono_us();
  }
  void poll(int64_t now) override {
    status().stats().tick_begin();
    status().stats().tick_end();
    if (exit_after_us_ > 0 && now - t0_ >= exit_after_us_) finish(exit_code_);
    Node::poll(now);
  }
  int64_t wakeup_us() const override {
    return exit_after_us_ > 0 ? std::min(Node::wakeup_us(), t0_ + exit_after_us_) : Node::wakeup_us();
  }

 private:
  int64_t exit_after_us_;
  int exit_code_;
  int64_t t0_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  return rpc::node::run_process(argc, argv,
                                {"heartbeat", "rpc_heartbeat --name NAME [--exit-after S] [--exit-code C]",
                                 [](rpc::node::NodeContext& ctx) { return std::make_unique<HeartbeatNode>(ctx); },
                                 false});
}
