// Raibert foot placement (Raibert, "Legged Robots That Balance", 1986; the form used with the
// MIT Cheetah convex MPC), with a capture-point velocity feedback:
//   p_xy = hip_xy + v T_stance / 2                              (neutral point)
//        + k_velocity (v - v_des)                               (Raibert feedback)
//        + k_capture sqrt(h / g) (v - v_des)                    (capture-point offset)
//        + k_centrifugal sqrt(h / g) (v x omega_des)            (turning, omega_des = yaw rate z)
//   then |p_xy - hip_xy| is clamped to max_reach;  p_z = ground_z.
// hip: the hip (or nominal foothold) position predicted at touchdown, world; v, v_des: CoM
// velocity measured / commanded, world; T_stance: the coming stance duration.
// Allocation-free.
#pragma once

#include <Eigen/Core>

namespace rpc::mpc {

struct FootPlacementConfig {
  double k_velocity = 0.03;    ///< [s]
  double k_capture = 0.0;      ///< dimensionless (1 puts the foot on the capture-point offset)
  double k_centrifugal = 0.5;  ///< dimensionless
  double height = 0.3;         ///< CoM height above the ground in sqrt(h / g) [m] (> 0)
  double gravity = 9.81;       ///< [m/s^2] (> 0)
  double max_reach = 0.15;     ///< clamp of the xy offset from the hip [m] (> 0)
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

Eigen::Vector3d raibert_foothold(const FootPlacementConfig& config, const Eigen::Vector3d& hip_W,
                                 const Eigen::Vector3d& v_W, const Eigen::Vector3d& v_des_W,
                                 double yaw_rate_des, double t_stance, double ground_z);

}  // namespace rpc::mpc
