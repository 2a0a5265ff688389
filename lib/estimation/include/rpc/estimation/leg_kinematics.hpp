// Per-tick kinematic measurements of the estimators: base orientation from the
// IMU, and each foot's position / velocity relative to the base origin from the
// joint encoders, plus the CoM relative to the base.
//
// Frames: W world, B base link (URDF root), I IMU frame (rigid on B, constant
// placement X_BI from the model), F_i foot frame i (sole centre or sphere centre).
//   R_WB    = R_WI R_BI^T                       (IMU orientation composed with X_BI^-1)
//   w_B     = R_BI w_I,   w_W = R_WB w_B         (gyro, rigid IMU)
//   a_W     = R_WI f_I + g_W,  g_W = (0, 0, -g)  (specific force -> acceleration,
//             the IMU lever arm w x (w x r) + dw x r is neglected: docs/estimator.md)
// With the base at the origin, orientation R_WB and v = [0, w_B, qd]:
//   r_i     = p_WF_i - p_WB = R_WB fk_i(q)       (world axes)
//   rdot_i  = d/dt r_i = w_W x r_i + R_WB J_i(q) qd
//             point feet (spheres of radius rho rigid on the shank, set_rolling_radius): the
//             velocity of the foot's material point at the ground, rdot_i - rho (w_F x e_z),
//             which is zero in stance when the sphere rolls (its centre moves with the shank's
//             rotation: rho w_F, ~8 % of the speed of a trot at 0.5 m/s otherwise)
//   fn_i    = e_z . (R_WF_i f_S,i)              (world-vertical ground force, from the
//             sole-frame foot wrench of SENSORS)
//   c_rel   = com_W - p_WB,  cdot_rel = vcom_W - v_WB    (CoM from the model)
// A translation of the base adds the same offset / velocity to every point, so the
// estimators obtain p_WF_i = p_WB + r_i, com_W = p_WB + c_rel, vcom_W = v_WB + cdot_rel.
//
// Sizes: sensors.q/qd have model joint count entries (rpc::model order), foot_wrench_S
// one column per foot frame; checked by InputValidator before compute().
// Real-time safety: update()/compute() do not allocate (one forward-kinematics
// pass with velocities into a Data sized at construction).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "rpc/estimation/estimator_config.hpp"
#include "rpc/model/data.hpp"
#include "rpc/model/model.hpp"
#include "rpc/interface/sensor_data.hpp"

namespace rpc::estimation {

/// Output of one LegKinematics::compute(): everything in world axes.
struct LegMeasurement {
  Eigen::Quaterniond quat_WB = Eigen::Quaterniond::Identity();
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d omega_W = Eigen::Vector3d::Zero();  ///< base angular velocity, world [rad/s]
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();  ///< same, base axes
  Eigen::Vector3d accel_W = Eigen::Vector3d::Zero();  ///< IMU acceleration, world, gravity removed
  int num_feet = 0;
  std::array<Eigen::Vector3d, kMaxFeet> r_W{};           ///< foot minus base origin [m]
  std::array<Eigen::Vector3d, kMaxFeet> rdot_W{};        ///< its time derivative [m/s]
  std::array<double, kMaxFeet> normal_force{};           ///< world-vertical ground force [N]
  Eigen::Vector3d com_rel_W = Eigen::Vector3d::Zero();   ///< com_W - p_WB
  Eigen::Vector3d vcom_rel_W = Eigen::Vector3d::Zero();  ///< vcom_W - v_WB
};

class LegKinematics {
 public:
  /// Throws std::runtime_error for a fixed-base model or unknown frames, or if
  /// the IMU frame is not rigidly attached to the base body.
  LegKinematics(const rpc::model::Model& model, const std::string& imu_frame,
                const std::vector<std::string>& foot_frames, double gravity);

  /// Orientation and angular velocity of the base from the IMU of `s`.
  void orientation_from_imu(const rpc::interface::SensorData& s, Eigen::Quaterniond& quat_WB,
                            Eigen::Vector3d& omega_W) const;
  /// Everything, orientation from the IMU.
  const LegMeasurement& update(const rpc::interface::SensorData& s);
  /// Everything, with a given base orientation and world angular velocity
  /// (cheater mode: ground truth).
  const LegMeasurement& compute(const rpc::interface::SensorData& s, const Eigen::Quaterniond& quat_WB,
                                const Eigen::Vector3d& omega_W);

  const LegMeasurement& measurement() const { return m_; }
  /// Sphere radius of point feet (0: the foot frame's own velocity, surface feet).
  void set_rolling_radius(double rho) { rolling_radius_ = rho; }
  double rolling_radius() const { return rolling_radius_; }
  const rpc::model::Model& model() const { return model_; }
  int num_joints() const { return static_cast<int>(model_.joints().size()); }
  /// Constant placement of the IMU in the base frame.
  const rpc::model::SE3& X_BI() const { return X_BI_; }

 private:
  const rpc::model::Model& model_;
  rpc::model::Data data_;
  rpc::model::SE3 X_BI_;
  double rolling_radius_ = 0.0;
  std::vector<int> foot_frame_;
  Eigen::VectorXd q0_;
  Eigen::VectorXd v0_;
  Eigen::Vector3d g_W_;
  LegMeasurement m_;
};

}  // namespace rpc::estimation

namespace rpc::estimation {

class ContactDetector;

/// Base position at the first sample: x, y = `base_xy`, z such that the feet in
/// contact (all feet when none is) sit at `foot_ground_height` on flat ground:
///   z = foot_ground_height - mean_i r_i.z
Eigen::Vector3d initial_base_position(const LegMeasurement& m, const ContactDetector& contacts,
                                      const Eigen::Vector2d& base_xy, double foot_ground_height);

}  // namespace rpc::estimation
