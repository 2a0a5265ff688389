// PhysicsBackend: what a bridge device needs from a physics engine (MuJoCo or ODE).
//
// A backend is built from a robot's URDF (the single source of truth) and a
// SimRobotSpec, and simulates it on a flat ground (plus optional static terrain boxes, see
// terrain.hpp) with friction. It knows
// nothing about LCM, commands or safety: the bridge core evaluates the joint
// impedance law at every physics step and hands the backend joint torques.
//
// Conventions
//  - Joints: every 1-DoF URDF joint, in rpc::model order (depth-first URDF
//    order, see lib/model/model.hpp); backends map them BY NAME. Passive joints
//    (effort limit 0, e.g. the rolling knee's proximal joint) are in the list;
//    the bridge sends them zero torque.
//  - Base (floating robots): pose of the URDF root link origin in world,
//    quaternion (w, x, y, z); linear and angular velocity in the WORLD frame.
//  - Feet: `spec.foot_frames[i]` is a sole frame (a URDF link); contact
//    between the ground and the body that carries it counts as that foot's
//    contact. The foot wrench is the ground's wrench ON the foot, expressed in
//    the sole frame, about the sole frame origin: (fx fy fz tx ty tz).
//  - IMU at `spec.imu_frame`: orientation in world, gyro in the IMU frame,
//    accelerometer = R_WI^T (a_W - g_W) (specific force; +9.81 up at rest).
//  - Coupled joints: q_slave = ratio q_master + offset (rpc::model::JointCoupling)
//    for every <mimic> of the URDF and every entry of `spec.coupled` (e.g. the
//    rolling knee, which URDF cannot state), merged by rpc::model::merge_couplings;
//    enforced by the engine (MuJoCo: joint equality with polycoef; ODE: see
//    ode_backend.hpp). Slaves are in the joint list; the bridge sends them zero torque.
// Real-time safety: step() and the read_*() functions do not allocate.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "rpc/model/joint_coupling.hpp"
#include "rpc/sim/terrain.hpp"

namespace rpc::sim {

struct SimRobotSpec {
  std::string urdf_path;
  bool floating_base = true;
  std::vector<std::string> foot_frames;  ///< sole frames, e.g. l_foot_contact
  std::string imu_frame = "imu";
  /// Couplings beyond the URDF's <mimic> ones: {slave (passive), master (driver),
  /// ratio, offset}; {"l_knee_proximal", "l_knee_distal"} is the 1:1 rolling knee.
  std::vector<rpc::model::JointCoupling> coupled;
  double timestep = 0.001;               ///< physics step [s]
  double ground_friction = 1.0;          ///< Coulomb coefficient foot/ground
  double joint_damping = 0.0;            ///< passive viscous damping on every joint [N m s/rad]
  double joint_armature = 0.0;           ///< reflected rotor inertia on every joint [kg m^2]
  std::vector<TerrainBox> terrain;       ///< static boxes on the ground (same friction)
};

struct BaseState {
  Eigen::Vector3d pos_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d lin_vel_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d ang_vel_W = Eigen::Vector3d::Zero();
};

struct ImuReading {
  Eigen::Quaterniond quat_WI = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_I = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_I = Eigen::Vector3d::Zero();
};

struct FootReading {
  bool contact = false;
  Eigen::Matrix<double, 6, 1> wrench_S = Eigen::Matrix<double, 6, 1>::Zero();  ///< sole frame
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();                           ///< world frame
};

class PhysicsBackend {
 public:
  virtual ~PhysicsBackend() = default;

  virtual const char* engine_name() const = 0;
  /// Joint names in SENSORS / JOINT_COMMAND order.
  virtual const std::vector<std::string>& joint_names() const = 0;
  int num_joints() const { return static_cast<int>(joint_names().size()); }
  virtual double timestep() const = 0;
  /// Simulated time since construction or the last set_state [s].
  virtual double time() const = 0;

  /// Resets the simulation to a state (base ignored for fixed-base robots).
  virtual void set_state(const BaseState& base, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) = 0;
  /// One physics step of timestep() with joint efforts `tau` (num_joints) held
  /// constant over the step, plus the external wrenches currently set.
  virtual void step(const Eigen::VectorXd& tau) = 0;

  virtual void joint_state(Eigen::VectorXd& q, Eigen::VectorXd& qd) const = 0;
  virtual void base_state(BaseState& out) const = 0;
  virtual void imu(ImuReading& out) const = 0;
  /// One reading per spec.foot_frames entry.
  virtual void feet(std::vector<FootReading>& out) const = 0;
  /// Number of ground contacts on bodies that are not feet (a fall).
  virtual int non_foot_ground_contacts() const = 0;
  /// Whole-body centre of mass in world [m] and its velocity.
  virtual void com(Eigen::Vector3d& com_W, Eigen::Vector3d& vcom_W) const = 0;

  /// Body index of a URDF link for external wrenches (throws naming the link).
  virtual int body_index(const std::string& link) const = 0;
  /// Sets (replaces) the external wrench on a body, world frame, applied at the
  /// body's link origin, until changed. Zero to clear.
  virtual void set_external_wrench(int body, const Eigen::Vector3d& force_W, const Eigen::Vector3d& torque_W) = 0;
};

}  // namespace rpc::sim
