// rpc_mpc: MPC_REQUEST -> MPC_PLAN, the convex MPC in its own process (rpc::controller::MpcNode;
// options in mpc_node.hpp).
#include "rpc/controller/mpc_node.hpp"
#include "rpc/node/run_process.hpp"

int main(int argc, char** argv) {
  return rpc::node::run_process(
      argc, argv,
      {"rpc_mpc", "rpc_mpc --config config/controller/<robot>.yaml [--mpc-inertia nominal|predicted]",
       &rpc::controller::MpcNode::make});
}
