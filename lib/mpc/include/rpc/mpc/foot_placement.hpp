// Foot placement rules. Allocation-free.
//
// Raibert (Raibert, "Legged Robots That Balance", 1986; the form used with the MIT Cheetah
// convex MPC), with a capture-point velocity feedback:
//   p_xy = hip_xy + v T_stance / 2                              (neutral point)
//        + k_velocity (v - v_des)                               (Raibert feedback)
//        + k_capture sqrt(h / g) (v - v_des)                    (capture-point offset)
//        + k_centrifugal sqrt(h / g) (v x omega_des)            (turning, omega_des = yaw rate z)
//   then |p_xy - hip_xy| is clamped to max_reach;  p_z = ground_z.
// hip: the hip (or nominal foothold) position predicted at touchdown, world; v, v_des: CoM
// velocity measured / commanded, world; T_stance: the coming stance duration.
//
// Capture point (rule kCapturePoint, two alternating feet): the foot goes to the capture point
// (divergent component of motion) xi = c + v / omega, omega = sqrt(g / h), of the CoM state
// (c, v) predicted for the touchdown, plus the nominal offset, minus the step term of the
// commanded velocity:
//   p_xy = xi_td + offset - T / (E - 1) v_des + (v_des x omega_des) / omega^2,   E = exp(omega T)
//        = c_td + offset + (v_td - v_des) / omega + (1 / omega - T / (E - 1)) v_des
//   then |p_xy - (c_td + offset)| is clamped to max_reach;  p_z = ground_z.
// offset: the nominal foothold relative to the CoM, v_des: commanded velocity, both world at
// the touchdown heading; T: the step duration (touchdown to touchdown). On the linear inverted
// pendulum with the centre of pressure on the stance foot, (xi - p) grows by E over a step, so
// the step term makes the next step v_des T long whatever xi_td was (deadbeat: a velocity
// error is removed in one step, not carried over). The offset is taken from the capture
// point (not 2 offset / (1 + E) as on the LIPM's periodic walk) because the MPC's reference is
// the straight line at v_des: the walk it is asked for has no sway, the DCM stays on the line
// and the feet +-offset beside it. LocomotionMpc predicts (c_td, v_td) with its last plan.
#pragma once

#include <Eigen/Core>

namespace rpc::mpc {

enum class FootholdRule { kRaibert, kCapturePoint };

struct FootPlacementConfig {
  FootholdRule rule = FootholdRule::kRaibert;
  double k_velocity = 0.03;    ///< [s] (Raibert)
  double k_capture = 0.0;      ///< dimensionless (Raibert; 1 puts the foot on the capture-point offset)
  double k_centrifugal = 0.5;  ///< dimensionless (Raibert)
  double height = 0.3;         ///< CoM height above the ground in sqrt(h / g) [m] (> 0)
  double gravity = 9.81;       ///< [m/s^2] (> 0)
  double max_reach = 0.15;     ///< clamp of the xy offset from the hip [m] (> 0)
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

Eigen::Vector3d raibert_foothold(const FootPlacementConfig& config, const Eigen::Vector3d& hip_W,
                                 const Eigen::Vector3d& v_W, const Eigen::Vector3d& v_des_W,
                                 double yaw_rate_des, double t_stance, double ground_z);

/// The capture-point foothold (above). com_td, vel_td: CoM position and velocity predicted at
/// touchdown (world xy); offset_W, v_des_W: world xy at the touchdown heading; t_step > 0.
Eigen::Vector3d capture_point_foothold(const FootPlacementConfig& config, const Eigen::Vector2d& com_td,
                                       const Eigen::Vector2d& vel_td, const Eigen::Vector2d& offset_W,
                                       const Eigen::Vector2d& v_des_W, double t_step, double ground_z,
                                       double yaw_rate_des = 0.0);

}  // namespace rpc::mpc
