// rpc_scenario --script FILE.yaml: a scripted operator (rpc::tools::ScenarioNode, see its header).
#include "rpc/node/run_process.hpp"
#include "scenario_node.hpp"

int main(int argc, char** argv) {
  return rpc::node::run_process(argc, argv, {"scenario", "rpc_scenario --script FILE.yaml", &rpc::tools::ScenarioNode::make, false});
}
