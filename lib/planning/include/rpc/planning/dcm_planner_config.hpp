// Timing and LIPM parameters of DcmPlanner (SI units). Validated by DcmPlanner.
#pragma once

#include <cmath>

namespace rpc::planning {

struct DcmPlannerConfig {
  double t_transfer = 0.4;  ///< initial double-support transfer, s (> 0)
  double t_ds = 0.2;        ///< double support between steps, s (> 0)
  double t_ss = 0.6;        ///< single support (swing) per step, s (> 0)
  double alpha_ds = 0.5;    ///< fraction of t_ds before the VRP switch, [0, 1]
  double t_settle = 1.0;    ///< final settle after the last double support, s (>= 0)
  double z_vrp = 0.75;      ///< desired CoM height above the soles = VRP height, m (> 0)
  double gravity = 9.81;    ///< m/s^2 (> 0)

  /// LIPM natural frequency omega = sqrt(g / z_vrp), 1/s.
  double omega() const { return std::sqrt(gravity / z_vrp); }
};

}  // namespace rpc::planning
