// ContactStack: the contacts and internal constraints of a TCIContainer stacked
// into the fixed-size matrices the WBCs use (sized once at construction).
//
//   F_r = [F_1; ...; F_k] (nf = sum of contact dims, container order)
//   Jc (nf x nv), Jc_dot_v (nf): all contacts (active or not)
//   Jc_active, Jc_dot_v_active: the same with the rows of inactive contacts zeroed
//   U (nr x nf) block-diagonal cone rows, lower (nr):  U F_r >= lower;
//       inactive contacts get zero rows and lower = -1 (always satisfied)
//   active (nf): 1 for the force entries of active contacts, 0 otherwise
//   F_des (nf): desired reaction forces
//   J_int (ni x nv), J_int_dot_v (ni): internal constraints, container order.
// Precondition of assemble(): tci.update_all() this tick, and tci unchanged since
// construction (asserted). Real-time safety: assemble() never allocates.
#pragma once

#include <Eigen/Core>

#include "rpc/wbc/tci_container.hpp"

namespace rpc::wbc {

class ContactStack {
 public:
  ContactStack(const TCIContainer& tci, int nv);
  void assemble(const TCIContainer& tci);

  int nf() const { return nf_; }
  int num_cone_rows() const { return nr_; }
  int ni() const { return ni_; }
  int num_contacts() const { return nc_; }

  Eigen::MatrixXd Jc, Jc_active, U, J_int;
  Eigen::VectorXd Jc_dot_v, Jc_dot_v_active, lower, active, F_des, J_int_dot_v;

 private:
  int nc_, nf_, nr_, ni_;
};

}  // namespace rpc::wbc
