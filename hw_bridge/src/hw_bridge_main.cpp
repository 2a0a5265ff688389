// hw_bridge: the motors behind the bridge core (rpc::hw_bridge::HwBridgeNode, see its header).
#include "rpc/hw_bridge/hw_bridge_node.hpp"
#include "rpc/node/run_process.hpp"

int main(int argc, char** argv) {
  return rpc::node::run_process(
      argc, argv,
      {"hw_bridge", "hw_bridge --config config/hw/<robot>.yaml [--mode lockstep|realtime] [--udp-port-base N]",
       &rpc::hw_bridge::HwBridgeNode::make});
}
