#include "rpc/mpc/mpc_config.hpp"

#include <stdexcept>
#include <string>

#include "rpc/mpc/mpc_problem.hpp"

namespace rpc::mpc {

int MpcConfig::max_variables() const {
  int per_step = 0;
  for (const ContactSpec& c : contacts) per_step += c.dim();
  return horizon * per_step;
}

int MpcConfig::max_rows() const {
  int per_step = 0;
  for (const ContactSpec& c : contacts) per_step += c.num_rows();
  return horizon * per_step;
}

void MpcConfig::validate() const {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("MpcConfig." + what);
  };
  if (horizon < 1) fail("horizon must be >= 1");
  if (!(dt > 0.0)) fail("dt must be > 0");
  if (!(mass > 0.0)) fail("mass must be > 0");
  if (!body_inertia.allFinite() || !body_inertia.isApprox(body_inertia.transpose()) ||
      body_inertia.llt().info() != Eigen::Success) {
    fail("body_inertia must be symmetric positive definite");
  }
  if (!gravity.allFinite()) fail("gravity must be finite");
  if (contacts.empty()) fail("contacts must not be empty");
  for (const ContactSpec& c : contacts) c.validate();
  if (!(state_weight.minCoeff() >= 0.0) || !state_weight.allFinite()) {
    fail("state_weight must be finite and >= 0");
  }
  if (!(terminal_weight_scale >= 0.0)) fail("terminal_weight_scale must be >= 0");
  if (!(input_weight.minCoeff() > 0.0) || !input_weight.allFinite()) {
    fail("input_weight must be finite and > 0 (it keeps the condensed Hessian definite)");
  }
  if (qp.max_iterations < 1) fail("qp.max_iterations must be >= 1");
}

MpcProblem::MpcProblem(const MpcConfig& config)
    : x_ref(Eigen::Matrix<double, 12, Eigen::Dynamic>::Zero(12, config.horizon)),
      state_weight(Eigen::Matrix<double, 12, Eigen::Dynamic>::Zero(12, config.horizon)),
      input_weight(Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(
          6, config.horizon * config.num_contacts())),
      input_ref(Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(
          6, config.horizon * config.num_contacts())),
      contact_pos(Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(
          3, config.horizon * config.num_contacts())),
      contact_rot(static_cast<std::size_t>(config.horizon * config.num_contacts()),
                  Eigen::Matrix3d::Identity()),
      inertia(static_cast<std::size_t>(config.horizon + 1), config.body_inertia),
      N_(config.horizon),
      nc_(config.num_contacts()),
      dt_(config.dt),
      in_contact_(static_cast<std::size_t>(config.horizon * config.num_contacts()), 1) {
  fill_default_weights(config, *this);
}

void fill_default_weights(const MpcConfig& config, MpcProblem& problem) {
  problem.state_weight.colwise() = config.state_weight;
  problem.state_weight.rightCols<1>() *= config.terminal_weight_scale;
  problem.input_weight.colwise() = config.input_weight;
}

void fill_weight_sharing(const MpcConfig& config, MpcProblem& problem) {
  const Eigen::Vector3d weight = -config.mass * config.gravity;
  for (int k = 0; k < problem.horizon(); ++k) {
    int stance = 0;
    for (int c = 0; c < problem.num_contacts(); ++c) stance += problem.contact(k, c) ? 1 : 0;
    for (int c = 0; c < problem.num_contacts(); ++c) {
      auto u = problem.input_ref.col(problem.idx(k, c));
      u.setZero();
      if (problem.contact(k, c)) u.head<3>() = weight / stance;
    }
  }
}

}  // namespace rpc::mpc
