// SensorData: one servo tick of the robot's sensors, as a bridge (simulator or hardware) reads
// them (the paper's Interface "SensorData"; on the wire: SENSORS, rpc::sensors_t).
// Frames and units: joints in rpc::model order (every 1-DoF URDF joint, passive ones included)
// [rad, rad/s, N m]; IMU orientation R_WI as a quaternion, gyro in the IMU frame [rad/s],
// accelerometer = specific force in the IMU frame (+g up at rest) [m/s^2]; foot wrenches are the
// ground's wrench on each foot in its sole frame about the sole origin, one column per foot in
// the robot file's foot order: (fx fy fz tx ty tz) [N, N m].
// Real-time: resize() once; copying between equally sized objects does not allocate.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "rpc/interface/bridge_mode.hpp"

namespace rpc::interface {

struct SensorData {
  int64_t utime = 0;  ///< robot time of the sample [us]
  int64_t seq = 0;    ///< servo tick counter; everything derived from this tick echoes it
  Eigen::VectorXd q, qd, tau;
  Eigen::Quaterniond imu_quat_WI = Eigen::Quaterniond::Identity();
  Eigen::Vector3d imu_gyro_I = Eigen::Vector3d::Zero();
  Eigen::Vector3d imu_accel_I = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, Eigen::Dynamic> foot_wrench_S;
  BridgeMode bridge_mode = BridgeMode::kNormal;

  void resize(int num_joints, int num_feet) {
    q.setZero(num_joints);
    qd.setZero(num_joints);
    tau.setZero(num_joints);
    foot_wrench_S.setZero(6, num_feet);
  }
  int num_joints() const { return static_cast<int>(q.size()); }
  int num_feet() const { return static_cast<int>(foot_wrench_S.cols()); }
};

}  // namespace rpc::interface
