#include "rpc/controller/wbc_solver.hpp"

#include <stdexcept>

namespace rpc::controller {
namespace {

class IhwbcSolver : public WbcSolver {
 public:
  IhwbcSolver(const rpc::model::RobotSystem& r, const rpc::wbc::TCIContainer& t, const rpc::wbc::IhwbcConfig& c)
      : w_(r, t, c) {}
  bool solve(const rpc::model::RobotSystem& r, const rpc::wbc::TCIContainer& t, const rpc::wbc::VecRef& q,
             const rpc::wbc::VecRef& v) override {
    return w_.solve(r, t, q, v);
  }
  const rpc::wbc::JointCommand& command() const override { return w_.command(); }
  const Eigen::VectorXd& reaction_forces() const override { return w_.reaction_forces(); }
  rpc::qp::QpStatus status() const override { return w_.status(); }
  const rpc::wbc::Actuation& actuation() const override { return w_.actuation(); }
  const char* name() const override { return "ihwbc"; }

 private:
  rpc::wbc::Ihwbc w_;
};

class WbicSolver : public WbcSolver {
 public:
  WbicSolver(const rpc::model::RobotSystem& r, const rpc::wbc::TCIContainer& t, const rpc::wbc::WbicConfig& c)
      : w_(r, t, c) {}
  bool solve(const rpc::model::RobotSystem& r, const rpc::wbc::TCIContainer& t, const rpc::wbc::VecRef& q,
             const rpc::wbc::VecRef& v) override {
    return w_.solve(r, t, q, v);
  }
  const rpc::wbc::JointCommand& command() const override { return w_.command(); }
  const Eigen::VectorXd& reaction_forces() const override { return w_.reaction_forces(); }
  rpc::qp::QpStatus status() const override { return w_.status(); }
  const rpc::wbc::Actuation& actuation() const override { return w_.actuation(); }
  const char* name() const override { return "wbic"; }

 private:
  rpc::wbc::Wbic w_;
};

}  // namespace

std::unique_ptr<WbcSolver> make_wbc(const std::string& kind, const rpc::model::RobotSystem& robot,
                                    const rpc::wbc::TCIContainer& tci, const rpc::wbc::IhwbcConfig& ihwbc,
                                    const rpc::wbc::WbicConfig& wbic) {
  if (kind == "ihwbc") return std::make_unique<IhwbcSolver>(robot, tci, ihwbc);
  if (kind == "wbic") return std::make_unique<WbicSolver>(robot, tci, wbic);
  throw std::invalid_argument("unknown wbc '" + kind + "' (ihwbc or wbic)");
}

}  // namespace rpc::controller
