// rpc_pd_hold: a PD hold of the first posture seen (rpc::tools::PdHoldNode, see pd_hold_node.hpp).
#include "pd_hold_node.hpp"
#include "rpc/node/run_process.hpp"

int main(int argc, char** argv) {
  return rpc::node::run_process(argc, argv,
                                {"pd_hold", "rpc_pd_hold [--input SENSORS|STATE] [--kp 300] [--kd 5] [--exit-after-ticks N]",
                                 &rpc::tools::PdHoldNode::make, false});
}
