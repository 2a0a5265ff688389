#include "rpc/wbc/contact_stack.hpp"

#include <cassert>

namespace rpc::wbc {

ContactStack::ContactStack(const TCIContainer& tci, int nv)
    : nc_(static_cast<int>(tci.contacts().size())),
      nf_(tci.total_contact_dim()),
      nr_(tci.total_cone_rows()),
      ni_(tci.total_internal_dim()) {
  Jc = Eigen::MatrixXd::Zero(nf_, nv);
  Jc_active = Eigen::MatrixXd::Zero(nf_, nv);
  U = Eigen::MatrixXd::Zero(nr_, nf_);
  J_int = Eigen::MatrixXd::Zero(ni_, nv);
  Jc_dot_v = Eigen::VectorXd::Zero(nf_);
  Jc_dot_v_active = Eigen::VectorXd::Zero(nf_);
  lower = Eigen::VectorXd::Zero(nr_);
  active = Eigen::VectorXd::Zero(nf_);
  F_des = Eigen::VectorXd::Zero(nf_);
  J_int_dot_v = Eigen::VectorXd::Zero(ni_);
}

void ContactStack::assemble(const TCIContainer& tci) {
  assert(static_cast<int>(tci.contacts().size()) == nc_ && tci.total_contact_dim() == nf_ &&
         tci.total_internal_dim() == ni_);
  int f = 0, r = 0;
  for (const auto& c : tci.contacts()) {
    const int d = c->dim(), m = c->num_cone_rows();
    Jc.middleRows(f, d) = c->jacobian();
    Jc_dot_v.segment(f, d) = c->jdot_v();
    F_des.segment(f, d) = c->desired_force();
    if (c->active()) {
      Jc_active.middleRows(f, d) = c->jacobian();
      Jc_dot_v_active.segment(f, d) = c->jdot_v();
      U.block(r, f, m, d) = c->cone_matrix();
      lower.segment(r, m) = c->cone_lower();
      active.segment(f, d).setOnes();
    } else {
      Jc_active.middleRows(f, d).setZero();
      Jc_dot_v_active.segment(f, d).setZero();
      U.block(r, f, m, d).setZero();
      lower.segment(r, m).setConstant(-1.0);
      active.segment(f, d).setZero();
    }
    f += d;
    r += m;
  }
  int i = 0;
  for (const auto& c : tci.internal_constraints()) {
    J_int.middleRows(i, c->dim()) = c->jacobian();
    J_int_dot_v.segment(i, c->dim()) = c->jdot_v();
    i += c->dim();
  }
}

}  // namespace rpc::wbc
