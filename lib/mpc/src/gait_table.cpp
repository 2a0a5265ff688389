#include "rpc/mpc/gait_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rpc/mpc/mpc_problem.hpp"

namespace rpc::mpc {

GaitTable::GaitTable(std::string name, double period, std::vector<double> offset,
                     std::vector<double> duty)
    : name_(std::move(name)), period_(period), offset_(std::move(offset)), duty_(std::move(duty)) {
  const auto fail = [this](const char* what) {
    throw std::invalid_argument("rpc::mpc::GaitTable '" + name_ + "': " + what);
  };
  if (!(period_ > 0.0) || !std::isfinite(period_)) fail("period must be > 0");
  if (duty_.empty() || duty_.size() != offset_.size())
    fail("offset and duty need one entry per foot");
  for (std::size_t i = 0; i < duty_.size(); ++i) {
    if (!(duty_[i] > 0.0 && duty_[i] <= 1.0)) fail("duty must be in (0, 1]");
    if (!std::isfinite(offset_[i])) fail("offset must be finite");
  }
}

GaitTable GaitTable::stand(int num_feet, double period) {
  return GaitTable("stand", period, std::vector<double>(static_cast<std::size_t>(num_feet), 0.0),
                   std::vector<double>(static_cast<std::size_t>(num_feet), 1.0));
}

GaitTable GaitTable::trot(double period, double duty) {
  return GaitTable("trot", period, {0.0, 0.5, 0.5, 0.0}, std::vector<double>(4, duty));
}

GaitTable GaitTable::walk(double period, double duty) {
  // Lift-offs at t / period = 0 (hl), 0.25 (fl), 0.5 (hr), 0.75 (fr): offset = lift-off - duty.
  const double lift[4] = {0.25, 0.75, 0.0, 0.5};  // fl, fr, hl, hr
  std::vector<double> offset(4);
  for (int i = 0; i < 4; ++i) offset[static_cast<std::size_t>(i)] = lift[i] - duty;
  return GaitTable("walk", period, offset, std::vector<double>(4, duty));
}

GaitTable GaitTable::bound(double period, double duty) {
  return GaitTable("bound", period, {0.0, 0.0, 0.5, 0.5}, std::vector<double>(4, duty));
}

GaitTable GaitTable::quadruped(const std::string& name, double period) {
  if (name == "stand") return stand(4, period);
  if (name == "trot") return trot(period);
  if (name == "walk") return walk(period);
  if (name == "bound") return bound(period);
  throw std::invalid_argument("rpc::mpc::GaitTable: unknown quadruped gait '" + name +
                              "' (stand, trot, walk, bound)");
}

GaitTable GaitTable::biped_walk(double t_ss, double t_ds) {
  if (!(t_ss > 0.0) || !(t_ds >= 0.0)) {
    throw std::invalid_argument("rpc::mpc::GaitTable 'biped_walk': t_ss must be > 0, t_ds >= 0");
  }
  const double T = 2.0 * (t_ss + t_ds), duty = (t_ss + 2.0 * t_ds) / T;
  // Left lifts off at t_ds, right at 2 t_ds + t_ss.
  return GaitTable("biped_walk", T, {t_ds / T - duty, (2.0 * t_ds + t_ss) / T - duty},
                   {duty, duty});
}

double GaitTable::phase(int foot, double t) const {
  const double x = t / period_ - offset_[static_cast<std::size_t>(foot)];
  const double phi = x - std::floor(x);
  return phi < 1.0 ? phi : 0.0;
}

double GaitTable::progress(int foot, double t) const {
  const double phi = phase(foot, t), d = duty(foot);
  if (phi < d) return phi / d;
  return (phi - d) / (1.0 - d);
}

double GaitTable::time_to_liftoff(int foot, double t) const {
  const double phi = phase(foot, t), d = duty(foot);
  return phi < d ? (d - phi) * period_ : (1.0 - phi + d) * period_;
}

double GaitTable::time_to_touchdown(int foot, double t) const {
  return (1.0 - phase(foot, t)) * period_;
}

double GaitTable::next_touchdown(int foot, double t) const {
  return t + time_to_touchdown(foot, t);
}

void GaitTable::fill_schedule(double t0, MpcProblem& problem) const {
  const double dt = problem.dt();
  const int feet = std::min(num_feet(), problem.num_contacts());
  for (int k = 0; k < problem.horizon(); ++k) {
    for (int c = 0; c < feet; ++c) {
      problem.set_contact(k, c, in_stance(c, t0 + (k + 0.5) * dt));
    }
  }
}

}  // namespace rpc::mpc
