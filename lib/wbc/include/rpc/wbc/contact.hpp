// Contact: a rigid contact between a robot frame and the environment.
//
// A contact of dimension d (3: point force, 6: wrench) exposes after update(robot):
//   Jc       (d x nv)   contact Jacobian: the reaction force F enters the dynamics
//                       as  M qddot + nle = S^T tau + Jc^T F  (F in the frame that
//                       the concrete contact documents), and the contact point
//                       acceleration is  Jc qddot + Jc_dot_v
//   Jc_dot_v (d)
//   U (r x d), lower (r)  linearized friction/wrench cone:  U F >= lower.
//                       The last row is the normal-force upper bound
//                       -F_n >= -max_normal_force.
// Settable at run time (allocation-free): max normal force (the contact-transition
// ramp moves it between ~0 and full), friction coefficient, desired reaction force
// (e.g. from an MPC; used as regularization target by IHWBC and WBIC), and the
// active flag. An INACTIVE contact keeps its size in every WBC problem (no
// reallocation): its force is constrained to 0, its cone rows are disabled and it
// is removed from the WBIC contact constraint and the IHWBC contact-acceleration
// cost. Real-time safety: update() and setters never allocate.
#pragma once

#include <Eigen/Core>
#include <string>

#include "rpc/model/robot_system.hpp"

namespace rpc::wbc {

class Contact {
 public:
  /// frame must be tracked by robot (throws otherwise); mu > 0, max_fz >= 0.
  Contact(const rpc::model::RobotSystem& robot, std::string name, const std::string& frame, int dim,
          int num_rows, double mu, double max_fz);
  virtual ~Contact() = default;
  Contact(const Contact&) = delete;
  Contact& operator=(const Contact&) = delete;

  /// Recomputes Jc, Jc_dot_v, U, lower. Precondition: robot.update(q, v).
  void update(const rpc::model::RobotSystem& robot);

  const std::string& name() const { return name_; }
  int dim() const { return dim_; }
  int num_cone_rows() const { return static_cast<int>(U_.rows()); }
  int tracked_frame() const { return frame_; }

  const Eigen::MatrixXd& jacobian() const { return Jc_; }
  const Eigen::VectorXd& jdot_v() const { return Jc_dot_v_; }
  const Eigen::MatrixXd& cone_matrix() const { return U_; }
  const Eigen::VectorXd& cone_lower() const { return lower_; }

  void set_max_normal_force(double fz_max);
  double max_normal_force() const { return max_fz_; }
  void set_friction(double mu);
  double friction() const { return mu_; }
  bool active() const { return active_; }
  void set_active(bool on) { active_ = on; }
  /// Desired reaction force (size dim, false on a size mismatch).
  bool set_desired_force(const Eigen::Ref<const Eigen::VectorXd>& f);
  const Eigen::VectorXd& desired_force() const { return F_des_; }

 protected:
  /// Fills Jc_, Jc_dot_v_, U_ (uses mu_, the local cone) and lower_ (except its
  /// last entry, set by the base class to -max_fz_).
  virtual void compute(const rpc::model::RobotSystem& robot) = 0;

  Eigen::MatrixXd Jc_, U_;
  Eigen::VectorXd Jc_dot_v_, lower_;
  double mu_;

 private:
  std::string name_;
  int frame_;
  int dim_;
  double max_fz_;
  bool active_ = true;
  Eigen::VectorXd F_des_;
};

}  // namespace rpc::wbc
