// planner: PLAN_REQUEST -> LOCOMOTION_PLAN (rpc::planner::PlannerNode, see planner_node.hpp).
#include "rpc/node/run_process.hpp"
#include "rpc/planner/planner_node.hpp"

int main(int argc, char** argv) {
  return rpc::node::run_process(argc, argv,
                                {"planner", "planner --config config/planner/<robot>.yaml", &rpc::planner::PlannerNode::make});
}
