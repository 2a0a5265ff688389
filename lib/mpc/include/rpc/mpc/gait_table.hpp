// Periodic contact schedule ("offset-duration" gait table): foot i is in stance when its
// phase phi_i(t) = frac(t / period - offset_i) is below duty_i.
//   stance progress = phi / duty,  swing progress = (phi - duty) / (1 - duty)
//   lift-off at phi = duty, touchdown at phi = 0 (mod 1).
// Factories (feet in the robot's order):
//   quadruped (fl, fr, hl, hr): stand (duty 1), trot (diagonal pairs fl+hr / fr+hl half a
//   period apart, duty 0.5), walk (lateral sequence hl, fl, hr, fr lift off a quarter period
//   apart, duty 0.75), bound (front pair / hind pair half a period apart, duty 0.5);
//   biped (left, right): biped_walk(t_ss, t_ds) = double support [0, t_ds), left swing
//   [t_ds, t_ds + t_ss), double support, right swing; period 2 (t_ss + t_ds).
// fill_schedule() samples every MPC step at its midpoint t0 + (k + 1/2) dt, so a step that
// lies in one phase is classified robustly when dt divides the phase durations.
// Queries never allocate; the factories allocate (configuration time).
#pragma once

#include <string>
#include <vector>

namespace rpc::mpc {

struct MpcProblem;

class GaitTable {
 public:
  /// Throws std::invalid_argument naming `name` unless period > 0, the vectors have the
  /// same non-zero size, duty in (0, 1] and offset finite.
  GaitTable(std::string name, double period, std::vector<double> offset, std::vector<double> duty);

  static GaitTable stand(int num_feet, double period = 1.0);
  static GaitTable trot(double period, double duty = 0.5);
  static GaitTable walk(double period, double duty = 0.75);
  static GaitTable bound(double period, double duty = 0.5);
  /// By name: "stand", "trot", "walk" or "bound" (throws naming an unknown one).
  static GaitTable quadruped(const std::string& name, double period);
  static GaitTable biped_walk(double t_ss, double t_ds);

  const std::string& name() const { return name_; }
  int num_feet() const { return static_cast<int>(duty_.size()); }
  double period() const { return period_; }
  double duty(int foot) const { return duty_[static_cast<std::size_t>(foot)]; }
  double stance_duration(int foot) const { return duty(foot) * period_; }
  double swing_duration(int foot) const { return (1.0 - duty(foot)) * period_; }

  double phase(int foot, double t) const;  ///< phi in [0, 1)
  bool in_stance(int foot, double t) const { return phase(foot, t) < duty(foot); }
  /// In [0, 1): fraction of the current stance (in_stance) or swing (otherwise) elapsed.
  double progress(int foot, double t) const;
  /// Time until the current stance ends / the current swing ends [s].
  double time_to_liftoff(int foot, double t) const;
  double time_to_touchdown(int foot, double t) const;
  /// Time of the first touchdown after t (t itself when a swing ends exactly at t).
  double next_touchdown(int foot, double t) const;

  /// problem.set_contact(k, c, in_stance(c, t0 + (k + 0.5) dt)) for every step and foot
  /// (feet beyond min(num_feet(), problem.num_contacts()) are left alone).
  void fill_schedule(double t0, MpcProblem& problem) const;

 private:
  std::string name_;
  double period_;
  std::vector<double> offset_, duty_;
};

}  // namespace rpc::mpc
