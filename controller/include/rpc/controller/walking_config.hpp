// WalkingConfig: the `walking:` section of config/controller/<robot>.yaml
// (validated at start-up; errors name the file and key path).
//
//   walking:
//     feet:                         # one entry per foot that can swing
//       - {side: left, contact: l_foot, pos_task: l_foot_pos, ori_task: l_foot_ori}
//       - {side: right, contact: r_foot, pos_task: r_foot_pos, ori_task: r_foot_ori}
//     swing_height: 0.05            # apex of the swing above the straight line, m (> 0)
//     plan_margin: 0.05             # plan start = request time + margin, s (> 0)
//     plan_timeout: 1.0             # wall time the process waits for a due plan, s (> 0)
//     touchdown_height: 0.01        # kinematic touchdown: sole below footstep z + this, m
//     touchdown_min_phase: 0.5      # touchdown is only detected after this swing fraction
//     search_speed: 0.2             # late contact: the swing foot keeps descending at this speed,
//     max_search_depth: 0.04        #   down to this far below the footstep, m/s and m (>= 0)
//     slope_tolerance: 0.035        # rad: a stance sole tilted less is flat ground (estimation noise)
//     plane_tolerance: 0.01         # m: ... and its plane must pass this close to the landed sole
//     max_steps: 32                 # capacity reserved for plans (footsteps), > 0
//     dcm_feedback: 0.0             # k_xi of the CoM acceleration feedback (>= 0)
//     weight_ramp: 0.05             # foot task weights ramp at lift-off / touchdown, s (0: switch)
//     max_velocity: [0.25, 0.1, 0.35]   # walk-velocity limits |vx|, |vy| [m/s], |yaw rate| [rad/s]
//     velocity_ramp: [0.3, 0.2, 0.6]    # per-step change of the walk velocity, per second
//
// walk-velocity: the commanded velocity is clamped to max_velocity; each footstep's velocity
// moves towards it by at most velocity_ramp * T (T: the plan's step period).
//
// Terrain (the contacts are the only terrain sensor): with measured contacts (STATE) a swing ends
// on contact, early or late (a late one searches down); a foot that landed more than
// touchdown_height from its footstep's height re-bases the next plan at the measured height, and
// the stance sole's tilt (beyond slope_tolerance) is the ground plane the next footsteps lie on, if
// that plane passes within plane_tolerance of the landed sole (else the ground is taken as flat).
//
// The tasks named here must be link_pos / link_ori tasks of the `tasks:` list;
// the walking managers keep them disabled except while their foot swings.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace rpc::robot {
struct RobotDescription;
}

namespace rpc::config {
class Config;
}

namespace rpc::controller {

struct WalkingFootSpec {
  bool left = true;
  std::string contact, pos_task, ori_task;
};

struct WalkingConfig {
  std::vector<WalkingFootSpec> feet;  ///< empty: this robot does not walk
  double swing_height = 0.05;
  double plan_margin = 0.05;
  double plan_timeout = 1.0;
  double touchdown_height = 0.01;
  double touchdown_min_phase = 0.5;
  double search_speed = 0.2;
  double max_search_depth = 0.04;
  double slope_tolerance = 0.035;
  double plane_tolerance = 0.01;
  int max_steps = 32;
  double dcm_feedback = 0.0;
  double weight_ramp = 0.0;
  Eigen::Vector3d max_velocity{0.25, 0.1, 0.35};
  Eigen::Vector3d velocity_ramp{0.3, 0.2, 0.6};
  bool enabled() const { return feet.size() == 2; }
};

/// Reads `walking:` (node `w`) into cfg; throws ConfigError naming the key.
void load_walking_config(const rpc::config::Config& w, const rpc::robot::RobotDescription& robot, WalkingConfig& cfg);

}  // namespace rpc::controller
