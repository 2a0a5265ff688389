// MpcLocomotionConfig: the `mpc:` section of config/controller/<robot>.yaml (convex-MPC
// locomotion, issue 15; the MPCLocomotion state and the MpcCoordinator). Validated at start-up;
// every error names the file and the key path (lib/config).
//
//   mpc:
//     feet:                          # MPC contacts in the gait table's order (quadruped: fl, fr, hl, hr)
//       - {contact: fl_foot, pos_task: fl_foot_pos}   # a contact of `contacts:` and its swing task
//                                    # (surface feet: also ori_task, a link_ori task: flat sole,
//                                    #  yaw to the heading at touchdown) and foothold: [x, y],
//                                    # the nominal foothold in the heading frame relative to the
//                                    # CoM [m] (default: the foot in the nominal standing posture)
//     horizon: 10                    # N steps
//     dt: 0.03                       # [s] MPC step = MPC rate (the MPC runs every dt of robot time)
//     gait: trot                     # stand | trot | walk | bound (4 feet) | biped_walk (2 feet)
//     gait_period: 0.3               # [s] (biped_walk: 2 (t_ss + t_ds))
//     double_support: 0.1            # [s] biped_walk only: t_ds
//     body_reference: command        # command: the CoM / heading targets integrate the command;
//                                    # mpc: they follow the MPC's predicted CoM and heading
//     inertia: nominal               # nominal: the composite inertia of the standing posture
//                                    # (fixed-inertia MPC); predicted: VI-MPC, the inertia of every
//                                    # step at the predicted joints (measured + the joint task's
//                                    # planned motion) (controller --mpc-inertia overrides it)
//     angular_velocity: base         # x0's omega: base (the base link's, Di Carlo) or average
//                                    # (the whole body's, I_g^-1 k_G: the single body's omega
//                                    # when the limbs carry angular momentum)
//     height: 0.0                    # [m] CoM above the feet; 0 = the robot file's com_height
//     start_delay: 0.1               # [s] standing MPC before the first lift-off
//     state_weight: [12 values]      # Q: [rpy, CoM, omega, v]
//     terminal_weight_scale: 1.0
//     input_weight: 1.0e-5           # R [1/N^2]
//     wbic: {w_floating: 0.1, w_rf: 1.0}    # reaction-force QP weights while the MPC runs
//     ihwbc: {lambda_rf: 1.0e-3}     # IHWBC's weight of F - F_mpc while the MPC runs (0: unchanged)
//     force_ramp: 0.01               # [s] max-normal-force ramp after touchdown / before lift-off
//     swing: {apex_height: 0.06, liftoff_speed: 0, touchdown_speed: 0.2, search_speed: 0.3,
//             max_search_depth: 0.04, touchdown_depth: 0.01, touchdown_height: 0.002}
//     foot_placement: {rule: raibert, k_velocity: 0.03, k_capture: 0.0, k_centrifugal: 0.5, max_reach: 0.15}
//                                    # rule: raibert (hip + v T_stance / 2 + gains, the k_ keys)
//                                    # | capture_point (biped_walk only: the capture point of the
//                                    # CoM state the last plan predicts at touchdown + the nominal
//                                    # foothold - T / (e^(omega T) - 1) v_des, T = gait_period / 2;
//                                    # the k_ keys unused); lib/mpc/include/rpc/mpc/foot_placement.hpp
//     contact_events: {early_min_progress: 0.5, late_timeout: 0.1}
//     velocity: {max: [1.0, 0.5, 1.0], accel: [1.0, 1.0, 2.0]}   # limits and ramps of the
//                                    # operator's (vx m/s, vy m/s, yaw rate rad/s) [and per s]
//     position_error_max: 0.05       # [m] CoM task target kept this close to the measured CoM (xy)
//     yaw_error_max: 0.2             # [rad] likewise for the heading
//     stop: {speed: 0.05, settle_time: 0.3}   # mpc-stop: feet down once |command| < speed, then
//                                    # stand this long before Balance
//     process: {enabled: false, plan_timeout: 0.2, max_misses: 3}
//                                    # enabled: the MPC runs in rpc_mpc (MPC_REQUEST -> MPC_PLAN,
//                                    # the MPC tick parked until the plan; controller --mpc-process
//                                    # true|false overrides it); plan_timeout [s] of wall time a parked tick waits
//                                    # (then the previous forces, counted); after max_misses
//                                    # consecutive misses: mpc-stop (feet down, Balance)
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rpc/mpc/contact_event.hpp"
#include "rpc/mpc/foot_placement.hpp"
#include "rpc/mpc/srbd.hpp"
#include "rpc/mpc/swing_trajectory.hpp"

namespace rpc::config {
class Config;
}
namespace rpc::robot {
struct RobotDescription;
}

namespace rpc::controller {

struct MpcFootSpec {
  std::string contact;   ///< foot name (= the controller contact's name)
  std::string pos_task;  ///< its swing task (link_pos)
  std::string ori_task;  ///< its swing orientation task (link_ori), or empty
  bool has_foothold = false;
  Eigen::Vector2d foothold = Eigen::Vector2d::Zero();  ///< nominal foothold (heading frame, from the CoM)
  int state_index = -1;  ///< index of the foot in STATE.foot_contact (robot file order)
};

struct MpcLocomotionConfig {
  std::vector<MpcFootSpec> feet;
  int horizon = 10;
  double dt = 0.03;
  std::string gait = "trot";
  double gait_period = 0.3;
  double double_support = 0.1;  ///< biped_walk: t_ds [s]
  bool body_from_mpc = false;   ///< body_reference: mpc
  bool predicted_inertia = false;  ///< inertia: predicted (VI-MPC)
  bool average_omega = false;      ///< angular_velocity: average (I_g^-1 k_G)
  double lambda_rf = 0.0;       ///< IHWBC lambda_rf while the MPC runs (0: unchanged)
  double height = 0.0;
  double start_delay = 0.1;
  rpc::mpc::Vector12d state_weight = (rpc::mpc::Vector12d() << 2.5, 2.5, 10, 2, 2, 50, 0.1, 0.1, 0.3, 2, 2, 1).finished();
  double terminal_weight_scale = 1.0;
  double input_weight = 1e-5;
  double w_floating = 0.1, w_rf = 1.0;
  double force_ramp = 0.01;
  rpc::mpc::SwingConfig swing;
  double touchdown_depth = 0.01;   ///< swing target below the last contact height [m]
  double touchdown_height = 0.002; ///< a swing foot this close above its ground has landed [m]
  rpc::mpc::FootPlacementConfig foot_placement;
  rpc::mpc::ContactEventConfig contact_events;
  Eigen::Vector3d max_velocity = Eigen::Vector3d(1.0, 0.5, 1.0);
  Eigen::Vector3d max_accel = Eigen::Vector3d(1.0, 1.0, 2.0);
  double position_error_max = 0.05;
  double yaw_error_max = 0.2;
  double stop_speed = 0.05;
  double settle_time = 0.3;
  bool process = false;           ///< process.enabled: the MPC in rpc_mpc
  double process_timeout = 0.2;   ///< process.plan_timeout [s] (wall time)
  int process_max_misses = 3;     ///< process.max_misses

  bool enabled() const { return !feet.empty(); }
};

/// Loads `mpc:` (`m`); contact names are checked against the robot file here, task names and
/// the contacts list by the ControlArchitecture.
void load_mpc_locomotion_config(const rpc::config::Config& m, const rpc::robot::RobotDescription& robot,
                                MpcLocomotionConfig& cfg);

}  // namespace rpc::controller
