// MuJoCo 2.2 physics backend.
//
// Model: the URDF is loaded with rpc::sim::load_mujoco_model (free joint for a
// floating base, frame links kept as bodies, ground box with its top at z = 0),
// saved as MJCF with mj_saveLastXML, and extended with what URDF cannot say:
//   * a site "rpc_imu" in the IMU frame body, with accelerometer, gyro and
//     framequat sensors on it;
//   * one <motor> per actuated joint (gear 1, ctrlrange = URDF effort limit);
//     passive joints (effort limit 0) and coupling slaves get none;
//   * one joint equality per coupling (URDF <mimic> and spec.coupled):
//     q_slave = ratio q_master + offset (polycoef), solref 2 timesteps.
// MJCF stores 6 significant digits; rpc::sim::restore_precision copies the
// exact URDF numbers back into the reloaded model by name.
// Contacts: only robot/ground pairs collide (no self-collision); friction on
// every geom = spec.ground_friction; MuJoCo's default soft contacts.
//
// Stepping: after construction, set_state() and step(), mj_step1 has run on
// the current state, so joint, base, IMU orientation and gyro readings are of
// the current state. Contact wrenches and the accelerometer come from the last
// completed mj_step2 (forces that produced the current state).
#pragma once

#include <memory>

#include "rpc/model/model.hpp"
#include "rpc/sim/mujoco_model.hpp"
#include "rpc/sim/physics_backend.hpp"

namespace rpc::sim {

class MujocoBackend : public PhysicsBackend {
 public:
  explicit MujocoBackend(const SimRobotSpec& spec);
  ~MujocoBackend() override;

  const char* engine_name() const override { return "mujoco"; }
  const std::vector<std::string>& joint_names() const override { return joint_names_; }
  double timestep() const override { return m_->opt.timestep; }
  double time() const override { return d_->time; }

  void set_state(const BaseState& base, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) override;
  void step(const Eigen::VectorXd& tau) override;

  void joint_state(Eigen::VectorXd& q, Eigen::VectorXd& qd) const override;
  void base_state(BaseState& out) const override;
  void imu(ImuReading& out) const override;
  void feet(std::vector<FootReading>& out) const override;
  int non_foot_ground_contacts() const override { return non_foot_contacts_; }
  void com(Eigen::Vector3d& com_W, Eigen::Vector3d& vcom_W) const override;

  int body_index(const std::string& link) const override;
  void set_external_wrench(int body, const Eigen::Vector3d& force_W, const Eigen::Vector3d& torque_W) override;

  const mjModel* mj_model() const { return m_.get(); }
  const mjData* mj_data() const { return d_.get(); }

 private:
  void build_model();
  void map_indices();
  /// Foot wrenches, non-foot contacts: from the contacts of the last mj_step2.
  void collect_contacts();

  SimRobotSpec spec_;
  rpc::model::Model model_;
  rpc::sim::MjModelPtr m_;
  rpc::sim::MjDataPtr d_;
  std::vector<std::string> joint_names_;
  std::vector<int> jnt_qposadr_, jnt_dofadr_, jnt_actuator_;
  int free_qposadr_ = -1, free_dofadr_ = -1;
  int root_body_ = 1;
  int imu_site_ = -1, accel_adr_ = -1, gyro_adr_ = -1, quat_adr_ = -1;
  std::vector<int> foot_body_;       ///< MuJoCo body that carries each foot's collision geoms
  std::vector<int> sole_body_;       ///< MuJoCo body of each sole frame
  std::vector<char> body_is_foot_;   ///< per MuJoCo body: index of the foot + 1, or 0
  std::vector<FootReading> feet_;
  int non_foot_contacts_ = 0;
};

}  // namespace rpc::sim
