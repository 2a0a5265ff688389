#include "rpc/mpc/inertia_predictor.hpp"

#include <stdexcept>

#include "rpc/model/centroidal.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/spatial.hpp"

namespace rpc::mpc {

InertiaPredictor::InertiaPredictor(const rpc::model::Model& model)
    : model_(model), data_(model), q_(rpc::model::neutral_configuration(model)) {
  if (!model.floating_base()) {
    throw std::invalid_argument("rpc::mpc::InertiaPredictor: the model '" + model.name() +
                                "' must have a floating base");
  }
}

const Eigen::Matrix3d& InertiaPredictor::compute(
    const Eigen::Vector3d& rpy, const Eigen::Ref<const Eigen::VectorXd>& q_joints) {
  const Eigen::Quaterniond quat(rotation_from_rpy(rpy));
  q_.head<3>().setZero();
  q_.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
  q_.tail(model_.nq() - 7) = q_joints;
  rpc::model::center_of_mass(model_, data_, q_);  // poses and world inertias Y_W
  rpc::model::Inertia total;
  for (const rpc::model::Inertia& Y : data_.Y_W) total += Y;
  I_W_ = total.inertia_about_com();
  com_ = total.com();
  return I_W_;
}

bool InertiaPredictor::fill(const Eigen::Ref<const Eigen::MatrixXd>& q_joints,
                            MpcProblem& problem) {
  if (q_joints.rows() != num_joints() || q_joints.cols() != problem.horizon() + 1) return false;
  for (int k = 0; k <= problem.horizon(); ++k) {
    const Eigen::Vector3d rpy = k == 0
                                    ? Eigen::Vector3d(problem.x0.segment<3>(kTheta))
                                    : Eigen::Vector3d(problem.x_ref.col(k - 1).segment<3>(kTheta));
    problem.inertia[static_cast<std::size_t>(k)] = compute(rpy, q_joints.col(k));
  }
  return true;
}

}  // namespace rpc::mpc
