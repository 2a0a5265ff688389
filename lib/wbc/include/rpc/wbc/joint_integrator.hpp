// JointIntegrator: leaky integration of joint accelerations into joint velocity and
// position commands (the IHMC / DRACO approach used with IHWBC, so that a low-gain
// joint impedance tracks what the QP planned while staying near the measurement).
//
// Per tick (element-wise, n joints), with leak factors
//   alpha_v = 1 - exp(-2 pi f_v dt),  alpha_p = 1 - exp(-2 pi f_p dt):
//   qd_cmd <- (1 - alpha_v) qd_cmd + alpha_v qd_meas + qddot dt,
//             then clamped to [-vel_limit, vel_limit] when vel_limit > 0;
//   q_cmd  <- (1 - alpha_p) q_cmd  + alpha_p q_meas  + qd_cmd dt   (new qd_cmd),
//             then clamped to q_meas +- max_pos_err and into [lower, upper].
// Closed form (qd_meas = 0, constant qddot, start qd0):
//   qd_N = (1-alpha_v)^N qd0 + qddot dt (1 - (1-alpha_v)^N) / alpha_v.
// f_v = f_p = 0 gives pure (non-leaky) Euler integration.
// initialize() (or the first integrate() after reset()) sets q_cmd = q_meas,
// qd_cmd = qd_meas. Real-time safety: integrate() never allocates.
#pragma once

#include <Eigen/Core>

namespace rpc::wbc {

struct JointIntegratorConfig {
  double dt = 0.001;           ///< control period [s]
  double vel_cutoff_hz = 2.0;  ///< f_v: velocity leak towards the measurement [Hz]
  double pos_cutoff_hz = 1.0;  ///< f_p: position leak towards the measurement [Hz]
  double max_pos_err = 0.2;    ///< |q_cmd - q_meas| bound [rad or m]
};

class JointIntegrator {
 public:
  /// n joints. lower/upper: position limits (size n) or empty (no limits);
  /// vel_limit: size n (entries <= 0: unlimited) or empty. Throws on bad sizes / config.
  JointIntegrator(int n, const JointIntegratorConfig& config, const Eigen::VectorXd& lower = {},
                  const Eigen::VectorXd& upper = {}, const Eigen::VectorXd& vel_limit = {});

  void initialize(const Eigen::Ref<const Eigen::VectorXd>& q_meas,
                  const Eigen::Ref<const Eigen::VectorXd>& qd_meas);
  void reset() { initialized_ = false; }
  bool initialized() const { return initialized_; }

  /// One tick; all inputs size n. Results in q_cmd() / qd_cmd().
  void integrate(const Eigen::Ref<const Eigen::VectorXd>& qddot,
                 const Eigen::Ref<const Eigen::VectorXd>& q_meas,
                 const Eigen::Ref<const Eigen::VectorXd>& qd_meas);

  const Eigen::VectorXd& q_cmd() const { return q_cmd_; }
  const Eigen::VectorXd& qd_cmd() const { return qd_cmd_; }
  double alpha_v() const { return alpha_v_; }
  double alpha_p() const { return alpha_p_; }
  const JointIntegratorConfig& config() const { return config_; }

 private:
  JointIntegratorConfig config_;
  double alpha_v_ = 0.0, alpha_p_ = 0.0;
  bool initialized_ = false;
  Eigen::VectorXd lower_, upper_, vel_limit_, q_cmd_, qd_cmd_;
};

}  // namespace rpc::wbc
