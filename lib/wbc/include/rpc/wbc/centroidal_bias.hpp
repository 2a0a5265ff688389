// Centroidal velocity-product terms that rpc::model::RobotSystem does not provide.
//
//   centroidal_momentum_bias:  Adot_g v  such that  hdot_g = A_g qddot + Adot_g v,
//     h_g = [linear momentum; angular momentum about the CoM], world-aligned axes
//     (the convention of Data::A_g). Computed as
//       hdot_O = sum_i Y_i A_i^bias + V_i x* (Y_i V_i)   (world frame, world origin)
//       bias   = [hdot_O.f ; hdot_O.n - com x hdot_O.f]   (d/dt com x p = com x pdot
//                                                          since comdot || p)
//     with V_i, A_i^bias the body twists / velocity-product accelerations of
//     Data (world frame, world origin) and Y_i = Data::Y_W.
//   centroidal_inertia_rate: dI_c/dt (3x3, world axes) of the rotational composite
//     inertia about the CoM, I_c = sum_i R_i I_i R_i^T + m_i (|r_i|^2 I - r_i r_i^T),
//     r_i = c_i - com.
// Precondition: robot.update(q, v). Units SI. Real-time safe (no allocation).
#pragma once

#include <Eigen/Core>

#include "rpc/model/robot_system.hpp"

namespace rpc::wbc {

rpc::model::Vector6d centroidal_momentum_bias(const rpc::model::RobotSystem& robot);

Eigen::Matrix3d centroidal_inertia_rate(const rpc::model::RobotSystem& robot);

}  // namespace rpc::wbc
