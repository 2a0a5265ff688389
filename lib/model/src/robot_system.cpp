#include "rpc/model/robot_system.hpp"

#include <stdexcept>

#include "rpc/model/dynamics.hpp"

namespace rpc::model {

RobotSystem::RobotSystem(Model model, const std::vector<std::string>& tracked_frames)
    : model_(std::move(model)), data_(model_) {
  if (tracked_frames.empty()) {
    for (int f = 0; f < model_.num_frames(); ++f) frames_.push_back(f);
  } else {
    for (const auto& name : tracked_frames) frames_.push_back(model_.frame_index(name));
  }
  J_W_.assign(frames_.size(), Eigen::MatrixXd::Zero(6, model_.nv()));
  Jdot_v_W_.assign(frames_.size(), Vector6d::Zero());
}

int RobotSystem::tracked_index(const std::string& frame_name) const {
  const int f = model_.frame_index(frame_name);
  for (int k = 0; k < num_tracked(); ++k) {
    if (frames_[k] == f) return k;
  }
  throw std::runtime_error("rpc::model::RobotSystem: frame '" + frame_name +
                           "' is not tracked (add it to the tracked frames)");
}

void RobotSystem::update(const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& v) {
  compute_all_terms(model_, data_, q, v);
  for (int k = 0; k < num_tracked(); ++k) {
    rpc::model::frame_jacobian(model_, data_, frames_[k], ReferenceFrame::kLocalWorldAligned,
                               J_W_[k]);
    Jdot_v_W_[k] =
        rpc::model::frame_jdot_v(model_, data_, frames_[k], ReferenceFrame::kLocalWorldAligned);
  }
}

}  // namespace rpc::model
