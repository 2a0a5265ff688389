// The LocomotionMpc of a controller config's `mpc:` section: one policy, used by the controller's
// MpcCoordinator (the MPC in the control tick) and by rpc_mpc (the MPC in its own process,
// mpc.process), so both solve the identical problem.
//  - mass and body inertia: the model's composite rigid body in the nominal standing posture
//    (robot file's nominal_posture, base at the origin, level); gravity from the controller config;
//  - contacts: the controller contacts named by mpc.feet (type, mu, max_fz, sole size);
//  - nominal footholds hip_H: mpc.feet[].foothold, else the foot in that posture relative to the CoM;
//  - height: mpc.height, 0 = the robot file's com_height;
//  - gaits: stand and the configured gait (mpc.gait, gait_period, double_support).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rpc/controller/controller_config.hpp"
#include "rpc/model/robot_system.hpp"
#include "rpc/mpc/gait_table.hpp"
#include "rpc/mpc/locomotion_mpc.hpp"

namespace rpc::controller {

struct MpcModel {
  rpc::mpc::LocomotionMpcConfig config;
  double height = 0.0;             ///< CoM above the feet [m]
  std::vector<int> contact_index;  ///< MPC foot -> cc.contacts
  std::vector<int> frame_index;    ///< MPC foot -> robot.tracked_index(contact frame)
};

/// The configured gait (mpc.gait) and the standing one, one entry per MPC foot.
rpc::mpc::GaitTable make_mpc_gait(const MpcLocomotionConfig& cfg);
rpc::mpc::GaitTable make_stand_gait(const MpcLocomotionConfig& cfg);

/// `cfg`: cc.mpc (possibly overridden on the command line). Throws ConfigError naming cc.file and
/// the mpc key. `robot` must track the contacts' frames; it is left at the nominal standing posture.
MpcModel make_mpc_model(const ControllerConfig& cc, const MpcLocomotionConfig& cfg, rpc::model::RobotSystem& robot);

/// A RobotSystem of cc's model tracking the contacts' frames (for rpc_mpc; the controller has its own).
std::unique_ptr<rpc::model::RobotSystem> make_mpc_robot(const ControllerConfig& cc);

}  // namespace rpc::controller
