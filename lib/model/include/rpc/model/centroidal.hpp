// Centre of mass and centroidal momentum.
//
//   com_W = sum_i m_i c_i / m                    (world frame)
//   vcom_W = J_com v,   J_com = d com_W / d v    (3 x nv)
//   h_g = A_g v = [sum_i m_i cdot_i ;  sum_i (c_i - com) x m_i cdot_i + I_i w_i]
//     i.e. [linear momentum; angular momentum about the CoM], world-aligned axes.
//   I_g = blockdiag(m I3, I_c): composite inertia about the CoM, world axes, so
//     that h_g = I_g [vcom; w_avg] defines the average spatial velocity (Orin et al.).
// Real-time safety: no allocation.
#pragma once

#include <Eigen/Core>

#include "rpc/model/data.hpp"
#include "rpc/model/model.hpp"

namespace rpc::model {

/// data.com_W (also writes poses and Y_W). Returns data.com_W.
const Eigen::Vector3d& center_of_mass(const Model& model, Data& data,
                                      const Eigen::Ref<const Eigen::VectorXd>& q);

/// data.com_W and data.vcom_W (also writes kinematics with velocities).
void center_of_mass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v);

/// data.J_com and data.com_W (also writes poses, S_W, Y_W, Ycrb_W, F_W).
const Matrix3Xd& jacobian_center_of_mass(const Model& model, Data& data,
                                         const Eigen::Ref<const Eigen::VectorXd>& q);

/// data.A_g, data.h_g = A_g v, data.I_g, data.com_W, data.vcom_W and data.J_com.
void centroidal_momentum(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& v);

namespace detail {
/// The F_W columns (Ycrb_j S_j) for every dof. Precondition: composite_inertias.
void composite_momentum_columns(const Model& model, Data& data);
/// com, J_com, A_g, I_g (and with v: vcom, h_g) from Ycrb_W and F_W.
void centroidal_from_composite(const Model& model, Data& data,
                               const Eigen::Ref<const Eigen::VectorXd>& v);
}  // namespace detail

}  // namespace rpc::model
