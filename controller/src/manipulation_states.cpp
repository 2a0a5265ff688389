#include "rpc/controller/manipulation_states.hpp"

#include "rpc/controller/control_architecture.hpp"
#include "rpc/wbc/link_pos_task.hpp"

namespace rpc::controller {

void hand_pose(const ControlArchitecture& arch, int index, Eigen::Vector3d& p, Eigen::Quaterniond& q) {
  auto& arch_nc = const_cast<ControlArchitecture&>(arch);
  HandTrajectoryManager& h = *arch_nc.hands()[static_cast<std::size_t>(index)];
  const auto* pos = dynamic_cast<const rpc::wbc::LinkPosTask*>(&h.pos_task());
  const auto& X_WH = arch.robot().frame_pose(pos->tracked_frame());
  p = X_WH.p;
  q = Eigen::Quaterniond(X_WH.R);
  if (h.torso_reference()) world_to_torso(arch, p, q);
}

void torso_to_world(const ControlArchitecture& arch, Eigen::Vector3d& p, Eigen::Quaterniond& q) {
  const Eigen::Quaterniond q_WT = arch.torso_orientation();
  p = arch.torso_position() + q_WT * p;
  q = q_WT * q;
}

void world_to_torso(const ControlArchitecture& arch, Eigen::Vector3d& p, Eigen::Quaterniond& q) {
  const Eigen::Quaterniond q_TW = arch.torso_orientation().conjugate();
  p = q_TW * (p - arch.torso_position());
  q = q_TW * q;
}

namespace {
/// Every hand's tasks from its curve at `now`, a torso-frame curve carried by the torso's pose and twist.
void update_hands(ControlArchitecture& arch, double now) {
  const Eigen::Matrix3d R = arch.torso_orientation().toRotationMatrix();
  const Eigen::Vector3d p = arch.torso_position();
  Eigen::Vector3d v, w;
  arch.torso_twist(v, w);
  for (auto& h : arch.hands()) h->update(now, R, p, v, w);
}
}  // namespace

bool reach_to(ControlArchitecture& arch, int index, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
              double duration, double now, const char** reason) {
  if (index < 0 || index >= static_cast<int>(arch.hands().size())) {
    if (reason != nullptr) *reason = "no such hand";
    return false;
  }
  if (!p.allFinite() || !q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-3 || !(duration > 0.0)) {
    if (reason != nullptr) *reason = "target must be finite, unit quaternion, duration > 0";
    return false;
  }
  HandTrajectoryManager& h = *arch.hands()[static_cast<std::size_t>(index)];
  if (!arch.manipulation().request(h.continues_stream(now) ? "Teleop" : "Reach", reason)) return false;
  h.retarget(now, duration, p, q.normalized());  // from where the reference is now: no jump
  return true;
}

HandHoldState::HandHoldState(ControlArchitecture& arch) : State("Hold"), arch_(arch) {}

void HandHoldState::first_visit(double now) {
  if (initialized_) return;  // after a Reach, hold its target
  for (int i = 0; i < static_cast<int>(arch_.hands().size()); ++i) {
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
    hand_pose(arch_, i, p, q);
    arch_.hands()[static_cast<std::size_t>(i)]->plan(now, 1e-3, p, q, p, q);
  }
  initialized_ = true;
}

void HandHoldState::one_step(double now) {
  update_hands(arch_, now);
}

PostureState::PostureState(ControlArchitecture& arch) : State("Posture"), arch_(arch) {}

void PostureState::first_visit(double) {
  for (auto& h : arch_.hands()) h->set_enabled(false);
}

// The hands' references follow the hands, so a hand target leaves from where the hand is.
void PostureState::one_step(double now) {
  for (int i = 0; i < static_cast<int>(arch_.hands().size()); ++i) {
    Eigen::Vector3d p;
    Eigen::Quaterniond q;
    hand_pose(arch_, i, p, q);
    arch_.hands()[static_cast<std::size_t>(i)]->plan(now, 1e-3, p, q, p, q);
  }
}

void PostureState::last_visit(double) {
  for (auto& h : arch_.hands()) h->set_enabled(true);
}

HandReachState::HandReachState(ControlArchitecture& arch, bool stream)
    : State(stream ? "Teleop" : "Reach"), arch_(arch), stream_(stream) {}

void HandReachState::one_step(double now) {
  update_hands(arch_, now);
}

bool HandReachState::end_of_state(double now) const {
  for (const auto& h : const_cast<ControlArchitecture&>(arch_).hands()) {
    if (!h->done(now)) return false;
    if (stream_ && now - h->last_target_time() <= HandTrajectoryManager::kStreamWindow) return false;
  }
  return true;
}

}  // namespace rpc::controller
