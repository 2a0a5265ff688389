// Configuration of the convex MPC (sizes, robot constants, contacts, default weights).
// Everything here is fixed for the lifetime of a ConvexMpc; validate() names the bad field.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rpc/mpc/block_row_qp.hpp"
#include "rpc/mpc/contact_cone.hpp"
#include "rpc/mpc/srbd.hpp"

namespace rpc::mpc {

struct MpcConfig {
  int horizon = 10;   ///< N steps (>= 1)
  double dt = 0.03;   ///< step duration [s] (> 0); the MPC normally runs once per step
  double mass = 1.0;  ///< total mass [kg] (> 0)
  /// Composite rigid-body inertia about the CoM in base axes [kg m^2] (SPD). Used by
  /// fill_fixed_inertia() (the fixed-inertia MPC); VI-MPC supplies per-step inertias instead.
  Eigen::Matrix3d body_inertia = Eigen::Matrix3d::Identity();
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  ///< world [m/s^2]
  std::vector<ContactSpec> contacts;                           ///< feet, in the robot's order
  /// Default state weights Q (diagonal, order [Theta, p, omega, v]) and the multiplier of the
  /// last step's weights (used by fill_default_weights()).
  Vector12d state_weight = Vector12d::Ones();
  double terminal_weight_scale = 1.0;
  /// Default input weights R (diagonal): [f (3); m (3)] per contact [1/N^2, 1/(N m)^2].
  Vector6d input_weight = Vector6d::Constant(1e-5);
  BlockRowQpOptions qp;
  bool warm_start = true;  ///< map the previous active set onto the next solve

  int num_contacts() const { return static_cast<int>(contacts.size()); }
  /// Largest decision vector (every contact in stance at every step).
  int max_variables() const;
  /// Largest number of cone rows.
  int max_rows() const;
  /// Throws std::invalid_argument naming the field ("MpcConfig.dt must be > 0", ...).
  void validate() const;
};

}  // namespace rpc::mpc
