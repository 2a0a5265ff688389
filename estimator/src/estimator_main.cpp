// estimator: SENSORS -> STATE (rpc::estimator::EstimatorNode; options in estimator_node.hpp).
#include "rpc/estimator/estimator_node.hpp"
#include "rpc/node/run_process.hpp"

int main(int argc, char** argv) {
  return rpc::node::run_process(
      argc, argv,
      {"estimator", "estimator --config config/estimator/<robot>.yaml [--mode kf|simple|cheater] [--state-channel STATE]",
       &rpc::estimator::EstimatorNode::make});
}
