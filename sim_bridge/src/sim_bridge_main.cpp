// sim_bridge: the robot in MuJoCo or ODE behind the bridge core (rpc::sim_bridge::SimBridgeNode).
#include "rpc/node/run_process.hpp"
#include "rpc/sim_bridge/sim_bridge_node.hpp"

int main(int argc, char** argv) {
  return rpc::node::run_process(argc, argv,
                                {"sim_bridge", "sim_bridge --config config/sim/<robot>_<engine>.yaml [--mode lockstep|realtime]",
                                 &rpc::sim_bridge::SimBridgeNode::make});
}
