#include "rpc/model/limb_ik.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>

#include "rpc/model/kinematics.hpp"  // detail::body_pose, neutral_configuration

namespace rpc::model {

namespace {

int joint_named(const Model& model, const std::string& name) {
  for (std::size_t j = 0; j < model.joints().size(); ++j) {
    if (model.joints()[j].name == name) return static_cast<int>(j);
  }
  return -1;
}

}  // namespace

LimbIk::LimbIk(const Model& model, const std::string& frame, const std::vector<JointCoupling>& couplings,
               bool position_only, double damping)
    : model_(model), lambda2_(damping * damping), rows_(position_only ? 3 : 6) {
  if (!model.floating_base()) throw std::invalid_argument("LimbIk: the model has no floating base");
  for (int f = 0; f < model.num_frames(); ++f) {
    if (model.frames()[static_cast<std::size_t>(f)].name == frame) frame_ = f;
  }
  if (frame_ < 0) throw std::invalid_argument("LimbIk: no frame '" + frame + "' in " + model.urdf_path());
  std::vector<int> chain;  // every 1-DoF joint between the base and the frame's body
  for (int b = model.frames()[static_cast<std::size_t>(frame_)].body; b > 0; b = model.bodies()[static_cast<std::size_t>(b)].parent) {
    const Body& body = model.bodies()[static_cast<std::size_t>(b)];
    if (body.joint < 0 || body.nv != 1) throw std::invalid_argument("LimbIk: body " + body.name + " has no 1-DoF joint");
    chain.push_back(body.joint);
    chain_.push_back(b);
  }
  if (chain.empty()) throw std::invalid_argument("LimbIk: frame '" + frame + "' does not move relative to the base");
  std::reverse(chain.begin(), chain.end());
  std::reverse(chain_.begin(), chain_.end());
  std::vector<int> slave_of(chain.size(), -1);
  for (const JointCoupling& c : couplings) {
    const int s = joint_named(model, c.slave), m = joint_named(model, c.master);
    const bool s_in = std::find(chain.begin(), chain.end(), s) != chain.end();
    const bool m_in = std::find(chain.begin(), chain.end(), m) != chain.end();
    if (!s_in && !m_in) continue;
    if (s_in != m_in) {
      throw std::invalid_argument("LimbIk: coupling " + c.slave + " <- " + c.master + " leaves the limb of '" + frame + "'");
    }
    slave_of[static_cast<std::size_t>(std::find(chain.begin(), chain.end(), s) - chain.begin())] = m;
    slaves_.push_back({s, m, -1, c.ratio, c.offset});
  }
  for (std::size_t i = 0; i < chain.size(); ++i) {
    if (slave_of[i] < 0) joints_.push_back(chain[i]);
  }
  for (Slave& s : slaves_) {
    s.column = static_cast<int>(std::find(joints_.begin(), joints_.end(), s.master) - joints_.begin());
    if (s.column == static_cast<int>(joints_.size())) {
      throw std::invalid_argument("LimbIk: the master " + model.joints()[static_cast<std::size_t>(s.master)].name +
                                  " is itself a slave");
    }
  }
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const auto it = std::find(joints_.begin(), joints_.end(), chain[i]);
    if (it != joints_.end()) {
      column_of_chain_.push_back(static_cast<int>(it - joints_.begin()));
      ratio_of_chain_.push_back(1.0);
    } else {
      for (const Slave& sl : slaves_) {
        if (sl.joint == chain[i]) {
          column_of_chain_.push_back(sl.column);
          ratio_of_chain_.push_back(sl.ratio);
        }
      }
    }
  }
  const auto n = static_cast<Eigen::Index>(joints_.size());
  q_ = neutral_configuration(model);  // base at the origin, level: world = base frame
  X_.resize(chain_.size());
  S_.setZero(6, static_cast<Eigen::Index>(chain_.size()));
  J_.setZero(rows_, n);
  H_.setZero(n, n);
  e_.setZero(rows_);
  g_.setZero(n);
  dq_.setZero(n);
  ldlt_ = Eigen::LDLT<Eigen::MatrixXd>(n);
}

void LimbIk::pose_chain() {
  const SE3 base;  // identity: the base frame
  for (std::size_t i = 0; i < chain_.size(); ++i) {
    const Body& body = model_.bodies()[static_cast<std::size_t>(chain_[i])];
    detail::body_pose(body, i == 0 ? &base : &X_[i - 1], q_, X_[i], S_.col(static_cast<Eigen::Index>(i)).data());
  }
  X_F_ = X_.back() * model_.frames()[static_cast<std::size_t>(frame_)].X_BF;
}

double LimbIk::error(Eigen::Ref<Eigen::VectorXd> e, const Eigen::Matrix3d& R_target, const Eigen::Vector3d& p_target) {
  pose_chain();
  e.head<3>() = p_target - X_F_.p;
  if (rows_ == 6) {
    const Eigen::AngleAxisd d(Eigen::Matrix3d(R_target * X_F_.R.transpose()));
    e.tail<3>() = d.angle() * d.axis();
  }
  return e.norm();
}

double LimbIk::solve(Eigen::Ref<Eigen::VectorXd> joints, const Eigen::Matrix3d& R_target,
                     const Eigen::Vector3d& p_target, int iterations, double tolerance) {
  q_.tail(model_.nq() - 7) = joints;
  double err = error(e_, R_target, p_target);
  for (int it = 0; it < iterations && err > tolerance; ++it) {
    J_.setZero();  // column of chain joint i: [v_0 + w x p_F; w], a slave's times its ratio on its master's
    for (std::size_t i = 0; i < chain_.size(); ++i) {
      const auto S = S_.col(static_cast<Eigen::Index>(i));
      const Eigen::Vector3d w = S.tail<3>();
      const Eigen::Vector3d v = S.head<3>() + w.cross(X_F_.p);
      const double r = ratio_of_chain_[i];
      J_.col(column_of_chain_[i]).head<3>() += r * v;
      if (rows_ == 6) J_.col(column_of_chain_[i]).tail<3>() += r * w;
    }
    H_.noalias() = J_.transpose() * J_;
    H_.diagonal().array() += lambda2_;
    g_.noalias() = J_.transpose() * e_;
    ldlt_.compute(H_);
    dq_ = ldlt_.solve(g_);
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      const Joint& j = model_.joints()[static_cast<std::size_t>(joints_[i])];
      q_[j.idx_q] = std::clamp(q_[j.idx_q] + dq_[static_cast<Eigen::Index>(i)], j.lower, j.upper);
    }
    for (const Slave& s : slaves_) {
      q_[model_.joints()[static_cast<std::size_t>(s.joint)].idx_q] =
          s.ratio * q_[model_.joints()[static_cast<std::size_t>(s.master)].idx_q] + s.offset;
    }
    err = error(e_, R_target, p_target);
  }
  for (const int j : joints_) joints[model_.joints()[static_cast<std::size_t>(j)].idx_q - 7] = q_[model_.joints()[static_cast<std::size_t>(j)].idx_q];
  for (const Slave& s : slaves_) {
    const int i = model_.joints()[static_cast<std::size_t>(s.joint)].idx_q;
    joints[i - 7] = q_[i];
  }
  return err;
}

}  // namespace rpc::model
