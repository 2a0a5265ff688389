#include "rpc/controller/wbc_solver.hpp"

#include <stdexcept>
#include <type_traits>

namespace rpc::controller {
namespace {

// One adapter for both controllers: they share the solve/command/forces API.
template <class Wbc, class Config>
class WbcAdapter : public WbcSolver {
 public:
  WbcAdapter(const rpc::model::RobotSystem& r, const rpc::wbc::TCIContainer& t, const Config& c, const char* name)
      : w_(r, t, c), name_(name) {}
  bool solve(const rpc::model::RobotSystem& r, const rpc::wbc::TCIContainer& t, const rpc::wbc::VecRef& q,
             const rpc::wbc::VecRef& v) override {
    return w_.solve(r, t, q, v);
  }
  const rpc::wbc::JointCommand& command() const override { return w_.command(); }
  const Eigen::VectorXd& reaction_forces() const override { return w_.reaction_forces(); }
  rpc::qp::QpStatus status() const override { return w_.status(); }
  const rpc::wbc::Actuation& actuation() const override { return w_.actuation(); }
  const char* name() const override { return name_; }
  bool set_wbic_weights(double w_floating, double w_rf) override {
    if constexpr (std::is_same_v<Wbc, rpc::wbc::Wbic>) {
      w_.set_weights(w_floating, w_rf);
      return true;
    } else {
      (void)w_floating;
      (void)w_rf;
      return false;
    }
  }
  bool set_ihwbc_lambda_rf(double lambda_rf) override {
    if constexpr (std::is_same_v<Wbc, rpc::wbc::Ihwbc>) {
      w_.set_lambda_rf(lambda_rf);
      return true;
    } else {
      (void)lambda_rf;
      return false;
    }
  }

 private:
  Wbc w_;
  const char* name_;
};

}  // namespace

std::unique_ptr<WbcSolver> make_wbc(const std::string& kind, const rpc::model::RobotSystem& robot,
                                    const rpc::wbc::TCIContainer& tci, const rpc::wbc::IhwbcConfig& ihwbc,
                                    const rpc::wbc::WbicConfig& wbic) {
  if (kind == "ihwbc") return std::make_unique<WbcAdapter<rpc::wbc::Ihwbc, rpc::wbc::IhwbcConfig>>(robot, tci, ihwbc, "ihwbc");
  if (kind == "wbic") return std::make_unique<WbcAdapter<rpc::wbc::Wbic, rpc::wbc::WbicConfig>>(robot, tci, wbic, "wbic");
  throw std::invalid_argument("unknown wbc '" + kind + "' (ihwbc or wbic)");
}

}  // namespace rpc::controller
