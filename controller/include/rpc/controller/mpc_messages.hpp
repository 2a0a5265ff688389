// MPC_REQUEST / MPC_PLAN <-> the MPC's data (the MPC in its own process, mpc.process; the
// controller's own MPC_PLAN). Sized once, then filled without allocating. Decoders check every
// count against the robot's (LCM's generated decode trusts them; the bus has already checked that
// the encoding is consistent with its counts) and refuse non-finite values.
#pragma once

#include <Eigen/Core>

#include "rpc/controller/mpc_coordinator.hpp"
#include "rpc/mpc/locomotion_mpc.hpp"
#include "rpc/mpc_plan_t.hpp"
#include "rpc/mpc_request_t.hpp"

namespace rpc::controller {

/// Sizes MPC_PLAN for `horizon` steps of dt and nc contacts.
void size_mpc_plan(rpc::mpc_plan_t& m, int horizon, double dt, int nc);
/// MPC_PLAN of `loco`'s last update (forces and moments, schedule, predicted CoM position /
/// velocity / rpy after every step, foot targets, status, build / solve times); m sized for it.
void fill_mpc_plan(const rpc::mpc::LocomotionMpc& loco, const Eigen::Vector3d& command, rpc::mpc_plan_t& m);
/// What the coordinator applies of an MPC_PLAN. nullptr when taken, else why it was refused
/// (horizon, contacts not the configured ones, non-finite).
const char* plan_from_msg(const rpc::mpc_plan_t& m, int horizon, int nc, MpcPlanView& out);

/// Sizes MPC_REQUEST for nc contacts and the VI-MPC's joint plan (0 x 0: none).
void size_mpc_request(rpc::mpc_request_t& m, int nc, int num_joints, int num_samples);
/// The coordinator's pending request (request_due()) as MPC_REQUEST; m sized for it.
void request_to_msg(const MpcCoordinator& mpc, rpc::mpc_request_t& m);
/// LocomotionInput (in, its joint plan into `joint_plan`, sized (num_joints, horizon + 1) when
/// num_joints > 0) of an MPC_REQUEST. nullptr when taken, else the reason it was refused.
/// `num_joints`: the predictor's (0: fixed inertia, a request carrying joints is still taken,
/// the joints are ignored).
const char* request_from_msg(const rpc::mpc_request_t& m, int nc, int num_joints, int horizon,
                             rpc::mpc::LocomotionInput& in, Eigen::MatrixXd& joint_plan, bool* has_joints);

}  // namespace rpc::controller
