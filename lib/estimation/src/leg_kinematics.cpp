#include "rpc/estimation/leg_kinematics.hpp"

#include <stdexcept>

#include "rpc/model/centroidal.hpp"
#include "rpc/model/kinematics.hpp"

namespace rpc::estimation {

namespace rm = rpc::model;

LegKinematics::LegKinematics(const rm::Model& model, const std::string& imu_frame,
                             const std::vector<std::string>& foot_frames, double gravity)
    : model_(model), data_(model), g_W_(0.0, 0.0, -gravity) {
  if (!model.floating_base())
    throw std::runtime_error("LegKinematics: " + model.urdf_path() + " is fixed-base");
  if (foot_frames.empty() || static_cast<int>(foot_frames.size()) > kMaxFeet) {
    throw std::runtime_error("LegKinematics: need 1 to 4 foot frames");
  }
  const rm::Frame& imu = model.frames()[static_cast<std::size_t>(model.frame_index(imu_frame))];
  if (imu.body != 0) {
    throw std::runtime_error("LegKinematics: IMU frame '" + imu_frame +
                             "' is not on the base link '" + model.bodies()[0].name + "' of " +
                             model.urdf_path());
  }
  X_BI_ = imu.X_BF;
  for (const auto& f : foot_frames) foot_frame_.push_back(model.frame_index(f));
  q0_ = rm::neutral_configuration(model);
  v0_ = Eigen::VectorXd::Zero(model.nv());
  m_.num_feet = static_cast<int>(foot_frames.size());
}

void LegKinematics::orientation_from_imu(const rpc::interface::SensorData& s, Eigen::Quaterniond& quat_WB,
                                         Eigen::Vector3d& omega_W) const {
  const Eigen::Quaterniond q_WI = s.imu_quat_WI.normalized();
  const Eigen::Quaterniond q_BI(X_BI_.R);
  quat_WB = (q_WI * q_BI.conjugate()).normalized();
  omega_W = q_WI * s.imu_gyro_I;
}

const LegMeasurement& LegKinematics::update(const rpc::interface::SensorData& s) {
  Eigen::Quaterniond quat_WB;
  Eigen::Vector3d omega_W;
  orientation_from_imu(s, quat_WB, omega_W);
  return compute(s, quat_WB, omega_W);
}

const LegMeasurement& LegKinematics::compute(const rpc::interface::SensorData& s,
                                             const Eigen::Quaterniond& quat_WB,
                                             const Eigen::Vector3d& omega_W) {
  m_.quat_WB = quat_WB.normalized();
  m_.R_WB = m_.quat_WB.toRotationMatrix();
  m_.omega_W = omega_W;
  m_.omega_B = m_.R_WB.transpose() * omega_W;
  m_.accel_W = s.imu_quat_WI.normalized() * s.imu_accel_I + g_W_;

  q0_.head<3>().setZero();
  q0_.segment<4>(3) << m_.quat_WB.w(), m_.quat_WB.x(), m_.quat_WB.y(), m_.quat_WB.z();
  v0_.head<3>().setZero();
  v0_.segment<3>(3) = m_.omega_B;
  const auto& joints = model_.joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    q0_[joints[j].idx_q] = s.q[static_cast<Eigen::Index>(j)];
    v0_[joints[j].idx_v] = s.qd[static_cast<Eigen::Index>(j)];
  }
  rm::center_of_mass(model_, data_, q0_, v0_);  // also forward kinematics with velocities
  m_.com_rel_W = data_.com_W;
  m_.vcom_rel_W = data_.vcom_W;
  for (int i = 0; i < m_.num_feet; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const rm::SE3& X_WF = data_.X_WF[static_cast<std::size_t>(foot_frame_[k])];
    m_.r_W[k] = X_WF.p;
    const auto vel = rm::frame_velocity(model_, data_, foot_frame_[k], rm::ReferenceFrame::kLocalWorldAligned);
    m_.rdot_W[k] = vel.head<3>();
    if (rolling_radius_ > 0.0) m_.rdot_W[k] -= rolling_radius_ * vel.tail<3>().cross(Eigen::Vector3d::UnitZ());
    m_.normal_force[k] = X_WF.R.row(2).dot(s.foot_wrench_S.col(i).head<3>());
  }
  return m_;
}

}  // namespace rpc::estimation

#include "rpc/estimation/contact_detector.hpp"

namespace rpc::estimation {

Eigen::Vector3d initial_base_position(const LegMeasurement& m, const ContactDetector& contacts,
                                      const Eigen::Vector2d& base_xy, double foot_ground_height) {
  const bool any = contacts.num_contacts() > 0;
  double z_sum = 0.0;
  int n = 0;
  for (int i = 0; i < m.num_feet; ++i) {
    if (any && !contacts.contact(i)) continue;
    z_sum += m.r_W[static_cast<std::size_t>(i)].z();
    ++n;
  }
  return {base_xy.x(), base_xy.y(), foot_ground_height - z_sum / n};
}

}  // namespace rpc::estimation
