// Actuation: which generalized velocities are driven by motors.
//
// Built from a Model: the 6 floating-base velocities (floating models only) are
// unactuated; a joint with effort limit 0 in the URDF is passive (e.g. the
// proximal rolling-knee joint of the humanoid), and so is the slave of every
// coupling of the model (a URDF <mimic> joint: its master's motor drives it);
// every other joint is actuated.
// Actuated joints keep model joint order (Model::joints(), depth-first URDF
// order), which is the order of every per-actuated-joint vector the WBCs output
// (q_des, qd_des, tau_ff).
// Immutable after construction; real-time safe getters.
#pragma once

#include <string>
#include <vector>

#include "rpc/model/model.hpp"

namespace rpc::wbc {

class Actuation {
 public:
  explicit Actuation(const rpc::model::Model& model);

  int nv() const { return nv_; }
  int num_floating() const { return num_floating_; }  ///< 6 or 0
  int num_actuated() const { return static_cast<int>(act_v_.size()); }
  int num_passive() const { return static_cast<int>(passive_v_.size()); }
  /// v index (and q index) of each actuated joint, model joint order.
  const std::vector<int>& actuated_v() const { return act_v_; }
  const std::vector<int>& actuated_q() const { return act_q_; }
  /// Model::joints() index of each actuated joint.
  const std::vector<int>& actuated_joints() const { return act_joint_; }
  const std::vector<std::string>& actuated_names() const { return act_names_; }
  const std::vector<double>& effort_limits() const { return effort_; }
  /// v index of each passive joint.
  const std::vector<int>& passive_v() const { return passive_v_; }

 private:
  int nv_ = 0;
  int num_floating_ = 0;
  std::vector<int> act_v_, act_q_, act_joint_, passive_v_;
  std::vector<std::string> act_names_;
  std::vector<double> effort_;
};

}  // namespace rpc::wbc
