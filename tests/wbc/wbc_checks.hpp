// Physical-consistency checks shared by the IHWBC and WBIC tests.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "rpc/model/robot_system.hpp"
#include "rpc/wbc/actuation.hpp"
#include "rpc/wbc/contact_stack.hpp"
#include "rpc/wbc/tci_container.hpp"

namespace rpc::wbc::test {

/// Residual of the full dynamics  M qddot + nle - S_a^T tau_a - Jc^T F - J_int^T lambda  (nv).
inline Eigen::VectorXd dynamics_residual(const rpc::model::RobotSystem& rs, const TCIContainer& tci,
                                         const Actuation& act, const Eigen::VectorXd& qddot,
                                         const Eigen::VectorXd& F, const Eigen::VectorXd& lambda,
                                         const Eigen::VectorXd& tau_a) {
  ContactStack cs(tci, rs.nv());
  cs.assemble(tci);
  Eigen::VectorXd r = rs.mass_matrix() * qddot + rs.nonlinear_effects() - cs.Jc.transpose() * F -
                      cs.J_int.transpose() * lambda;
  for (int k = 0; k < act.num_actuated(); ++k) r(act.actuated_v()[k]) -= tau_a(k);
  return r;
}

/// Minimum of U_k F_k - lower_k over the active contacts (>= 0: inside every cone).
inline double min_cone_margin(const TCIContainer& tci, const Eigen::VectorXd& F) {
  double m = 1e300;
  int f = 0;
  for (const auto& c : tci.contacts()) {
    if (c->active()) {
      m = std::min(m, (c->cone_matrix() * F.segment(f, c->dim()) - c->cone_lower()).minCoeff());
    }
    f += c->dim();
  }
  return m;
}

/// Sum of the world z components of the contact forces (point: F_z; surface: f_z of [f; tau]).
inline double total_vertical_force(const TCIContainer& tci, const Eigen::VectorXd& F) {
  double s = 0.0;
  int f = 0;
  for (const auto& c : tci.contacts()) {
    s += F(f + 2);
    f += c->dim();
  }
  return s;
}

}  // namespace rpc::wbc::test
