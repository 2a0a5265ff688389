// Initial state handed to DcmPlanner::plan (world frame, m, m/s).
#pragma once

#include <Eigen/Core>

namespace rpc::planning {

struct DcmState {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d dcm = Eigen::Vector3d::Zero();      ///< xi = com + com_vel / omega
  Eigen::Vector3d dcm_vel = Eigen::Vector3d::Zero();  ///< 0 when standing still

  /// State of a robot with CoM position/velocity `com`, `com_vel` and DCM velocity 0.
  static DcmState from_com(const Eigen::Vector3d& com, const Eigen::Vector3d& com_vel,
                           double omega) {
    DcmState s;
    s.com = com;
    s.dcm = com + com_vel / omega;
    return s;
  }
};

}  // namespace rpc::planning
