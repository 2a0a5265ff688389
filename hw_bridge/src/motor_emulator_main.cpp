// motor_emulator: the robot's CAN motors on simulated physics (rpc::hw_bridge::MotorEmulatorNode).
#include "rpc/hw_bridge/motor_emulator_node.hpp"
#include "rpc/node/run_process.hpp"

int main(int argc, char** argv) {
  return rpc::node::run_process(argc, argv,
                                {"motor_emulator",
                                 "motor_emulator --config config/hw/<robot>_emulator.yaml [--udp-port-base N] "
                                 "[--silent-after S] [--report FILE] [--fingerprint-round N]",
                                 &rpc::hw_bridge::MotorEmulatorNode::make});
}
