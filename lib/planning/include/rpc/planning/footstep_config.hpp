// Parameters of FootstepGenerator (SI units: m, rad). Validated by FootstepGenerator.
#pragma once

namespace rpc::planning {

struct FootstepConfig {
  double step_length = 0.15;  ///< forward/backward advance of the body per footstep, m (> 0)
  double step_width = 0.20;   ///< nominal lateral distance between the two foot centres, m (> 0)
  double strafe_length =
      0.05;  ///< lateral advance of the body per footstep, m, in (0, step_width - min_separation]
  double turn_angle = 0.2618;    ///< heading change of the body per footstep, rad, in (0, pi/2]
  int num_steps = 4;             ///< body increments per plan (>= 1); see FootstepGenerator
  double min_separation = 0.10;  ///< the feet never come closer than this laterally, m (>= 0)
};

}  // namespace rpc::planning
