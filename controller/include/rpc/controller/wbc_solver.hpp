// WbcSolver: the one interface the controller uses for either whole-body
// controller (IHWBC or WBIC, chosen by config). Both produce a JointCommand
// for the actuated joints (Actuation order) from the same TCIContainer.
// Real-time safety: solve() never allocates.
#pragma once

#include <memory>
#include <string>

#include "rpc/wbc/ihwbc.hpp"
#include "rpc/wbc/wbic.hpp"

namespace rpc::controller {

class WbcSolver {
 public:
  virtual ~WbcSolver() = default;
  virtual bool solve(const rpc::model::RobotSystem& robot, const rpc::wbc::TCIContainer& tci,
                     const rpc::wbc::VecRef& q, const rpc::wbc::VecRef& v) = 0;
  virtual const rpc::wbc::JointCommand& command() const = 0;
  virtual const Eigen::VectorXd& reaction_forces() const = 0;
  virtual rpc::qp::QpStatus status() const = 0;
  virtual const rpc::wbc::Actuation& actuation() const = 0;
  virtual const char* name() const = 0;
  /// WBIC: the reaction-force QP weights (w_floating, w_rf); false (nothing changes) for IHWBC.
  /// Allocation-free.
  virtual bool set_wbic_weights(double /*w_floating*/, double /*w_rf*/) { return false; }
  /// IHWBC: the weight lambda_rf of ||F_r - F_r_des||^2; false (nothing changes) for WBIC.
  /// Allocation-free.
  virtual bool set_ihwbc_lambda_rf(double /*lambda_rf*/) { return false; }
};

/// "ihwbc" or "wbic"; the container must be complete.
std::unique_ptr<WbcSolver> make_wbc(const std::string& kind, const rpc::model::RobotSystem& robot,
                                    const rpc::wbc::TCIContainer& tci, const rpc::wbc::IhwbcConfig& ihwbc,
                                    const rpc::wbc::WbicConfig& wbic);

}  // namespace rpc::controller
