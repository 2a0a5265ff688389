#include "rpc/controller/mpc_locomotion_state.hpp"

#include "rpc/controller/control_architecture.hpp"
#include "rpc/controller/mpc_coordinator.hpp"

namespace rpc::controller {

MpcLocomotionState::MpcLocomotionState(ControlArchitecture& arch, MpcCoordinator& mpc)
    : State("MPCLocomotion"), arch_(arch), mpc_(mpc) {}

void MpcLocomotionState::first_visit(double now) { mpc_.start(now); }

void MpcLocomotionState::one_step(double now) { mpc_.step(now); }

bool MpcLocomotionState::end_of_state(double now) const { return mpc_.stopped(now); }

void MpcLocomotionState::last_visit(double now) { mpc_.finish(now); }

}  // namespace rpc::controller
