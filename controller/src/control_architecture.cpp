#include "rpc/controller/control_architecture.hpp"

#include <algorithm>
#include <stdexcept>

#include "rpc/controller/locomotion_states.hpp"
#include "rpc/controller/manipulation_states.hpp"
#include "rpc/controller/mpc_locomotion_state.hpp"
#include "rpc/controller/walking_states.hpp"
#include "rpc/runtime/clock.hpp"
#include "rpc/config/config.hpp"
#include "rpc/wbc/actuation.hpp"
#include "rpc/wbc/cam_task.hpp"
#include "rpc/wbc/com_task.hpp"
#include "rpc/wbc/joint_task.hpp"
#include "rpc/wbc/link_ori_task.hpp"
#include "rpc/wbc/link_pos_task.hpp"
#include "rpc/wbc/point_contact.hpp"
#include "rpc/wbc/coupled_joint_constraint.hpp"
#include "rpc/wbc/selected_joint_task.hpp"
#include "rpc/wbc/surface_contact.hpp"
#include "rpc/wbc/wbo_task.hpp"

namespace rpc::controller {

using rpc::config::ConfigError;

namespace {

std::vector<std::string> tracked_frames(const ControllerConfig& cfg) {
  std::vector<std::string> f;
  auto add = [&](const std::string& n) {
    if (!n.empty() && std::find(f.begin(), f.end(), n) == f.end()) f.push_back(n);
  };
  for (const auto& t : cfg.tasks) add(t.frame);
  for (const auto& c : cfg.contacts) add(c.frame);
  add(cfg.torso_frame);
  return f;
}

void set_gains(rpc::wbc::Task& t, const TaskSpec& s, const std::string& file) {
  auto apply = [&](const Eigen::VectorXd& v, const char* what, auto setter) {
    if (v.size() == 1) {
      setter(Eigen::VectorXd::Constant(t.dim(), v[0]));
    } else if (!setter(v)) {
      throw ConfigError(file + ": tasks." + s.name + "." + what + ": expected 1 or " + std::to_string(t.dim()) +
                        " values, got " + std::to_string(v.size()));
    }
  };
  apply(s.kp, "kp", [&](const Eigen::VectorXd& v) { return t.set_kp(v); });
  apply(s.kd, "kd", [&](const Eigen::VectorXd& v) { return t.set_kd(v); });
  apply(s.weight, "weight", [&](const Eigen::VectorXd& v) { return t.set_weight(v); });
}

rpc::model::BaseType base_type(const ControllerConfig& cfg) {
  return cfg.floating_base ? rpc::model::BaseType::kFloating : rpc::model::BaseType::kFixed;
}

}  // namespace

ControlArchitecture::ControlArchitecture(const ControllerConfig& cfg) : cfg_(cfg) {
  robot_ = std::make_unique<rpc::model::RobotSystem>(
      cfg_.model ? rpc::model::Model(*cfg_.model) : rpc::model::Model::from_urdf(cfg_.urdf, base_type(cfg_)),
      tracked_frames(cfg_));
  const auto& model = robot_->model();
  q_ = rpc::model::neutral_configuration(model);
  v_ = Eigen::VectorXd::Zero(model.nv());
  build_tasks();
  build_contacts();
  for (const auto& c : cfg_.couplings) {
    tci_.emplace_internal_constraint<rpc::wbc::CoupledJointConstraint>(*robot_, c.slave + "_coupling", c);
  }
  robot_->update(q_, v_);
  tci_.update_all(*robot_, q_, v_);
  wbc_ = make_wbc(cfg_.wbc, *robot_, tci_, cfg_.ihwbc, cfg_.wbic);
  gains_ = std::make_unique<TaskGainHandler>(tci_);

  // Output arrays and the actuated -> joint map.
  const int nj = static_cast<int>(model.joints().size());
  for (auto* v : {&q_des_, &qd_des_, &kp_, &kd_, &tau_ff_, &kp_cfg_, &kd_cfg_}) v->setZero(nj);
  const auto& act = wbc_->actuation();
  for (int a = 0; a < act.num_actuated(); ++a) {
    const int j = act.actuated_joints()[static_cast<std::size_t>(a)];
    act_to_joint_.push_back(j);
    double kp = cfg_.joint_kp, kd = cfg_.joint_kd;
    auto it = cfg_.joint_gain_overrides.find(model.joints()[static_cast<std::size_t>(j)].name);
    if (it != cfg_.joint_gain_overrides.end()) std::tie(kp, kd) = it->second;
    kp_cfg_[j] = kp;
    kd_cfg_[j] = kd;
  }
  for (const auto& [name, value] : cfg_.joint_gain_overrides) model.joint_index(name);  // typo check
  build_states();
}

ControlArchitecture::~ControlArchitecture() = default;

void ControlArchitecture::build_tasks() {
  const auto& model = robot_->model();
  rpc::wbc::Task* com = nullptr;
  rpc::wbc::Task* torso = nullptr;
  for (const TaskSpec& s : cfg_.tasks) {
    rpc::wbc::Task* t = nullptr;
    if (s.type == "com") t = &tci_.emplace_task<rpc::wbc::CoMTask>(*robot_, s.name);
    else if (s.type == "com_xy") t = &tci_.emplace_task<rpc::wbc::CoMTask>(*robot_, s.name, rpc::wbc::CoMTask::Axes::kXY);
    else if (s.type == "link_pos") t = &tci_.emplace_task<rpc::wbc::LinkPosTask>(*robot_, s.name, s.frame);
    else if (s.type == "link_ori") t = &tci_.emplace_task<rpc::wbc::LinkOriTask>(*robot_, s.name, s.frame);
    else if (s.type == "joint") t = &tci_.emplace_task<rpc::wbc::JointTask>(*robot_, s.name);
    else if (s.type == "selected_joint") t = &tci_.emplace_task<rpc::wbc::SelectedJointTask>(*robot_, s.name, s.joints);
    else if (s.type == "cam") t = &tci_.emplace_task<rpc::wbc::CAMTask>(*robot_, s.name);
    else if (s.type == "wbo") t = &tci_.emplace_task<rpc::wbc::WBOTask>(*robot_, s.frame.empty() ? cfg_.torso_frame : s.frame, s.name);
    set_gains(*t, s, cfg_.file);
    if ((s.type == "com" || s.type == "com_xy") && com == nullptr) com = t;
    if (s.type == "link_ori" && s.frame == cfg_.torso_frame) torso = t;
    if (s.type == "joint") joint_task_ = t;
  }
  if (com != nullptr) floating_base_ = std::make_unique<FloatingBaseManager>(*com, torso);
  if (joint_task_ != nullptr) {
    posture_ = std::make_unique<JointPostureManager>(*joint_task_);
    const rpc::wbc::Actuation actuation(model);
    const auto& act_joints = actuation.actuated_joints();
    nominal_task_.setZero(static_cast<Eigen::Index>(act_joints.size()));
    for (const auto& [name, value] : cfg_.nominal_posture) {
      const int j = model.joint_index(name);
      auto it = std::find(act_joints.begin(), act_joints.end(), j);
      if (it == act_joints.end()) throw ConfigError(cfg_.file + ": nominal_posture." + name + ": not an actuated joint");
      nominal_task_[it - act_joints.begin()] = value;
      if (name == cfg_.gripper_joint) gripper_index_ = static_cast<int>(it - act_joints.begin());
    }
    for (const PostureSpec& ps : cfg_.postures) {  // joint names -> joint-task indices
      Posture r{ps.name, ps.duration, {}, {}};
      for (const auto& [name, value] : ps.joints) {
        int j = -1;
        try {
          j = model.joint_index(name);
        } catch (const std::runtime_error&) {
        }
        auto it = std::find(act_joints.begin(), act_joints.end(), j);
        if (it == act_joints.end()) {
          throw ConfigError(cfg_.file + ": manipulation.postures." + ps.name + ".joints." + name + ": not an actuated joint");
        }
        r.index.push_back(static_cast<int>(it - act_joints.begin()));
        r.value.push_back(value);
      }
      postures_.push_back(std::move(r));
    }
    if (!cfg_.gripper_joint.empty() && gripper_index_ < 0) {
      const int j = model.joint_index(cfg_.gripper_joint);
      auto it = std::find(act_joints.begin(), act_joints.end(), j);
      if (it == act_joints.end()) throw ConfigError(cfg_.file + ": manipulation.gripper_joint: not actuated");
      gripper_index_ = static_cast<int>(it - act_joints.begin());
    }
  }
  if (!cfg_.torso_frame.empty()) torso_frame_ = robot_->tracked_index(cfg_.torso_frame);
  for (const HandSpec& h : cfg_.hands) {
    rpc::wbc::Task* p = tci_.find_task(h.pos_task);
    rpc::wbc::Task* o = tci_.find_task(h.ori_task);
    if (p == nullptr || o == nullptr) {
      throw ConfigError(cfg_.file + ": manipulation.hands." + h.name + ": pos_task/ori_task not among the tasks");
    }
    if (h.reference == "torso" && torso_frame_ < 0) {
      throw ConfigError(cfg_.file + ": manipulation.hands." + h.name + ".reference: torso needs torso_frame");
    }
    hands_.push_back(std::make_unique<HandTrajectoryManager>(*p, *o, h.reference == "torso"));
    hands_.back()->set_integral(h.ki, h.ki_max_acc);
    std::string frame;
    for (const TaskSpec& s : cfg_.tasks) {
      if (s.name == h.pos_task) frame = s.frame;
    }
    hand_frames_.push_back(frame);
  }
}

void ControlArchitecture::build_contacts() {
  for (const ContactSpec& c : cfg_.contacts) {
    rpc::wbc::Contact* k = nullptr;
    if (c.type == "surface") {
      k = &tci_.emplace_contact<rpc::wbc::SurfaceContact>(*robot_, c.name, c.frame, c.mu, c.half_length,
                                                            c.half_width, c.max_fz);
    } else {
      k = &tci_.emplace_contact<rpc::wbc::PointContact>(*robot_, c.name, c.frame, c.mu, c.max_fz);
    }
    force_.push_back(std::make_unique<MaxNormalForceManager>(*k, c.max_fz));
    contact_frames_.push_back(robot_->tracked_index(c.frame));
  }
}

void ControlArchitecture::build_states() {
  if (floating_base_ != nullptr && posture_ != nullptr) {
    locomotion_.add(std::make_unique<InitializeState>(*this));
    locomotion_.add(std::make_unique<StandUpState>(*this));
    locomotion_.add(std::make_unique<BalanceState>(*this));
    locomotion_.add(std::make_unique<SwayingState>(*this));
    if (cfg_.walking.enabled()) {
      walking_ = std::make_unique<WalkingCoordinator>(*this, cfg_.walking);
      for (bool left : {true, false}) {
        locomotion_.add(std::make_unique<ContactTransitionStartState>(*this, *walking_, left));
        locomotion_.add(std::make_unique<SingleSupportSwingState>(*this, *walking_, left));
        locomotion_.add(std::make_unique<ContactTransitionEndState>(*this, *walking_, left));
      }
    }
    if (cfg_.mpc.enabled()) {
      mpc_ = std::make_unique<MpcCoordinator>(*this, cfg_.mpc);
      locomotion_.add(std::make_unique<MpcLocomotionState>(*this, *mpc_));
    }
    locomotion_.set_initial("Initialize");
  } else if (posture_ != nullptr) {  // fixed base: posture only
    auto init = std::make_unique<InitializeState>(*this);
    locomotion_.add(std::move(init));
    locomotion_.set_initial("Initialize");
  }
  manipulation_.add(std::make_unique<HandHoldState>(*this));
  manipulation_.add(std::make_unique<HandReachState>(*this));
  manipulation_.add(std::make_unique<HandReachState>(*this, /*stream=*/true));  // Teleop
  manipulation_.add(std::make_unique<PostureState>(*this));
  manipulation_.set_initial("Hold");
}

int ControlArchitecture::hand_index(const std::string& frame_or_name) const {
  for (std::size_t i = 0; i < cfg_.hands.size(); ++i) {
    if (cfg_.hands[i].name == frame_or_name || hand_frames_[i] == frame_or_name) return static_cast<int>(i);
  }
  return -1;
}

Eigen::VectorXd ControlArchitecture::current_posture() const {
  const auto& act = wbc_->actuation();
  Eigen::VectorXd p(act.num_actuated());
  for (int a = 0; a < act.num_actuated(); ++a) p[a] = q_[act.actuated_q()[static_cast<std::size_t>(a)]];
  return p;
}

Eigen::Vector3d ControlArchitecture::support_center() const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  if (contact_frames_.empty()) return robot_->com();
  for (int f : contact_frames_) c += robot_->frame_pose(f).p;
  return c / static_cast<double>(contact_frames_.size());
}

Eigen::Quaterniond ControlArchitecture::torso_orientation() const {
  if (torso_frame_ < 0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(robot_->frame_pose(torso_frame_).R);
}

Eigen::Vector3d ControlArchitecture::torso_position() const {
  if (torso_frame_ < 0) return Eigen::Vector3d::Zero();
  return robot_->frame_pose(torso_frame_).p;
}

void ControlArchitecture::torso_twist(Eigen::Vector3d& v_WT, Eigen::Vector3d& w_WT) const {
  v_WT.setZero();
  w_WT.setZero();
  if (torso_frame_ < 0) return;
  Eigen::Matrix<double, 6, 1> tw;
  tw.noalias() = robot_->frame_jacobian(torso_frame_) * v_;
  v_WT = tw.head<3>();
  w_WT = tw.tail<3>();
}

Eigen::Quaterniond ControlArchitecture::level_heading() const {
  const Eigen::Matrix3d R = torso_orientation().toRotationMatrix();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

bool ControlArchitecture::set_gripper(bool closed, double t) {
  if (gripper_index_ < 0 || posture_ == nullptr) return false;
  const double from = joint_task_->desired_pos()[gripper_index_];
  posture_->set_target(t, 0.5, gripper_index_, from, closed ? cfg_.gripper_closed : cfg_.gripper_open);
  return true;
}

bool ControlArchitecture::request_posture(const std::string& command, std::size_t name_at, double t,
                                          const char** reason) {
  const Posture* p = nullptr;
  for (const Posture& k : postures_) {
    if (command.size() == name_at + k.name.size() && command.compare(name_at, std::string::npos, k.name) == 0) p = &k;
  }
  if (p == nullptr || posture_ == nullptr) {
    *reason = "no such posture (manipulation.postures of the controller config)";
    return false;
  }
  if (!manipulation_.request("Posture", reason)) return false;
  for (std::size_t i = 0; i < p->index.size(); ++i) {
    posture_->set_target(t, p->duration, p->index[i], posture_->position(p->index[i], t), p->value[i]);
  }
  return true;
}

bool ControlArchitecture::update(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  q_ = q;
  v_ = v;
  robot_->update(q_, v_);
  if (walking_ != nullptr) walking_->pre_step(t);
  locomotion_.step(t);
  manipulation_.step(t);
  if (posture_ != nullptr) posture_->update(t);
  for (auto& f : force_) f->update(t);
  gains_->update(t);
  tci_.update_all(*robot_, q_, v_);
  const int64_t t0 = rpc::runtime::mono_ns();
  const bool ok = wbc_->solve(*robot_, tci_, q_, v_);
  last_solve_us_ = static_cast<double>(rpc::runtime::mono_ns() - t0) * 1e-3;
  if (!ok) {
    ++wbc_failures_;
    return false;
  }
  write_command();
  has_command_ = true;
  return true;
}

void ControlArchitecture::write_command() {
  const auto& cmd = wbc_->command();
  for (std::size_t a = 0; a < act_to_joint_.size(); ++a) {
    const int j = act_to_joint_[a];
    const auto i = static_cast<Eigen::Index>(a);
    q_des_[j] = cmd.q_des[i];
    qd_des_[j] = cmd.qd_des[i];
    tau_ff_[j] = cmd.tau_ff[i];
    kp_[j] = kp_cfg_[j];
    kd_[j] = kd_cfg_[j];
  }
}

}  // namespace rpc::controller
