// controller: STATE -> JOINT_COMMAND (rpc::controller::ControllerNode; options in controller_node.hpp).
#include "rpc/controller/controller_node.hpp"
#include "rpc/node/run_process.hpp"

int main(int argc, char** argv) {
  return rpc::node::run_process(
      argc, argv,
      {"controller", "controller --config config/controller/<robot>.yaml [--input state|ground_truth] [--wbc ihwbc|wbic] [--mpc-inertia nominal|predicted] [--mpc-process true|false] [--mpc-plan-timeout S]",
       &rpc::controller::ControllerNode::make});
}
