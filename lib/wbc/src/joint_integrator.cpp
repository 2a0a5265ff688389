#include "rpc/wbc/joint_integrator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rpc::wbc {

JointIntegrator::JointIntegrator(int n, const JointIntegratorConfig& config,
                                 const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                 const Eigen::VectorXd& vel_limit)
    : config_(config) {
  const double inf = std::numeric_limits<double>::infinity();
  if (n < 0 || !(config.dt > 0.0) || config.vel_cutoff_hz < 0.0 || config.pos_cutoff_hz < 0.0 ||
      !(config.max_pos_err > 0.0)) {
    throw std::invalid_argument(
        "rpc::wbc::JointIntegrator: need n >= 0, dt > 0, cutoffs >= 0, max_pos_err > 0");
  }
  if ((lower.size() != 0 && lower.size() != n) || (upper.size() != 0 && upper.size() != n) ||
      (vel_limit.size() != 0 && vel_limit.size() != n)) {
    throw std::invalid_argument(
        "rpc::wbc::JointIntegrator: limit vectors must be empty or of size n");
  }
  constexpr double kTwoPi = 6.283185307179586;
  alpha_v_ = 1.0 - std::exp(-kTwoPi * config.vel_cutoff_hz * config.dt);
  alpha_p_ = 1.0 - std::exp(-kTwoPi * config.pos_cutoff_hz * config.dt);
  lower_ = lower.size() ? lower : Eigen::VectorXd::Constant(n, -inf);
  upper_ = upper.size() ? upper : Eigen::VectorXd::Constant(n, inf);
  for (int i = 0; i < n; ++i) {
    if (!(lower_(i) < upper_(i))) {  // no (or degenerate) URDF limits: unbounded
      lower_(i) = -inf;
      upper_(i) = inf;
    }
  }
  vel_limit_ = Eigen::VectorXd::Constant(n, inf);
  for (int i = 0; i < static_cast<int>(vel_limit.size()); ++i) {
    if (vel_limit(i) > 0.0) vel_limit_(i) = vel_limit(i);
  }
  q_cmd_ = Eigen::VectorXd::Zero(n);
  qd_cmd_ = Eigen::VectorXd::Zero(n);
}

void JointIntegrator::initialize(const Eigen::Ref<const Eigen::VectorXd>& q_meas,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd_meas) {
  q_cmd_ = q_meas;
  qd_cmd_ = qd_meas;
  initialized_ = true;
}

void JointIntegrator::integrate(const Eigen::Ref<const Eigen::VectorXd>& qddot,
                                const Eigen::Ref<const Eigen::VectorXd>& q_meas,
                                const Eigen::Ref<const Eigen::VectorXd>& qd_meas) {
  if (!initialized_) initialize(q_meas, qd_meas);
  const double dt = config_.dt;
  for (int i = 0; i < static_cast<int>(q_cmd_.size()); ++i) {
    double qd = (1.0 - alpha_v_) * qd_cmd_(i) + alpha_v_ * qd_meas(i) + qddot(i) * dt;
    qd = std::min(std::max(qd, -vel_limit_(i)), vel_limit_(i));
    double q = (1.0 - alpha_p_) * q_cmd_(i) + alpha_p_ * q_meas(i) + qd * dt;
    q = std::min(std::max(q, q_meas(i) - config_.max_pos_err), q_meas(i) + config_.max_pos_err);
    q = std::min(std::max(q, lower_(i)), upper_(i));
    qd_cmd_(i) = qd;
    q_cmd_(i) = q;
  }
}

}  // namespace rpc::wbc
