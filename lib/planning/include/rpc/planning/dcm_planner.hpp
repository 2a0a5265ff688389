// DCM walking planner after Englsberger, Ott & Albu-Schaeffer, "Three-dimensional bipedal
// walking control based on divergent component of motion" (IEEE T-RO 2015).
//
// Model: DCM xi = x + xdot/omega, omega = sqrt(g / z_vrp); xi_dot = omega (xi - r_vrp);
// CoM xdot = -omega (x - xi) (solved in closed form, see dcm_segment.hpp).
//
// VRPs: r_k = stance-foot position + (0, 0, z_vrp) of step k-1 (k = 1..N; the stance foot is
// the foot that does not swing, at its latest placement), r_{N+1} = midpoint of the final
// feet + (0, 0, z_vrp). Step time T = t_ss + t_ds.
// Backward recursion (eq. of the paper with constant VRP per step):
//   xi_ini,N+1 = r_{N+1},   xi_ini,k = r_k + e^{-omega T} (xi_ini,k+1 - r_k).
// Double support around the switch into VRP k (duration t_ds, alpha_ds of it before):
//   start  xi_ds,ini,k = r_{k-1} + e^{-omega alpha t_ds} (xi_ini,k - r_{k-1}), vel omega (xi -
//   r_{k-1}) end    xi_ds,end,k = r_k + e^{omega (1-alpha) t_ds} (xi_ini,k - r_k),     vel omega
//   (xi - r_k)
// blended by a cubic Hermite (position and velocity continuous). Single support of step
// k-1 is the exponential xi = r_k + e^{omega tau} (xi_ds,end,k - r_k) for tau in [0, t_ss].
//
// Schedule (one DCM piece per phase), from t_start:
//   InitialTransfer [t_transfer]: cubic from the given (xi0, xi_dot0) to (xi_ds,end,1, vel)
//   for each step i: Left/RightSwing [t_ss] (exponential on r_{i+1}),
//                    DoubleSupport [t_ds]   (cubic into r_{i+2})
//   FinalSettle [t_settle]: xi = r_{N+1} constant, CoM converges as e^{-omega tau}.
// The DCM is C1 everywhere (C0 and C1 at every boundary), ends exactly at r_{N+1} with
// zero velocity; vrp(t) = xi - xi_dot/omega equals the stance-foot VRP in single support.
// With no footsteps the plan is InitialTransfer into the mid-feet VRP, then FinalSettle.
//
// Pelvis: yaw-only orientation; constant = mean yaw of the two feet in contact outside
// swings; during the swing of step i a HermiteQuaternionCurve (zero end angular velocity)
// from the mean yaw before the step to the mean yaw after it.
//
// Queries take t on the clock of plan()'s t_start and clamp to [start_time, end_time].
// Real-time: plan() does not allocate when steps.size() <= the reserve(max_steps) value;
// queries never allocate (binary search over the phases); the export functions allocate
// only when `out` lacks capacity.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "rpc/interp/hermite_quaternion_curve.hpp"
#include "rpc/planning/contact_phase.hpp"
#include "rpc/planning/dcm_planner_config.hpp"
#include "rpc/planning/dcm_segment.hpp"
#include "rpc/planning/dcm_state.hpp"
#include "rpc/planning/footstep.hpp"
#include "rpc/planning/hermite_segment.hpp"

namespace rpc::planning {

class DcmPlanner {
 public:
  /// Throws std::invalid_argument naming the offending DcmPlannerConfig field.
  explicit DcmPlanner(const DcmPlannerConfig& config);

  /// Pre-allocates for plans of up to max_steps footsteps (not real-time safe).
  void reserve(int max_steps);

  /// Plans from `initial` at time t_start with the feet currently at left_stance /
  /// right_stance (poses in world). Returns false (and error() says why) on non-finite input.
  /// t_transfer > 0 replaces config().t_transfer for the initial transfer (a walk continued
  /// from the middle of a double support transfers for the rest of it).
  bool plan(double t_start, const DcmState& initial, const Footstep& left_stance,
            const Footstep& right_stance, const std::vector<Footstep>& steps,
            double t_transfer = 0.0);
  const char* error() const { return error_; }

  Eigen::Vector3d dcm(double t) const;
  Eigen::Vector3d dcm_vel(double t) const;
  Eigen::Vector3d com(double t) const;
  Eigen::Vector3d com_vel(double t) const;
  /// r_vrp = xi - xi_dot / omega.
  Eigen::Vector3d vrp(double t) const;
  Eigen::Quaterniond pelvis_orientation(double t) const;
  Eigen::Vector3d pelvis_angular_velocity(double t) const;  ///< world frame, rad/s

  const ContactPhase& phase(double t) const { return phases_[std::size_t(phase_index(t))]; }
  int phase_index(double t) const;
  const std::vector<ContactPhase>& phases() const { return phases_; }
  /// VRPs r_1..r_{N+1} (index 0 is r_1), m.
  const std::vector<Eigen::Vector3d>& vrps() const { return vrp_; }
  const Eigen::Vector3d& final_vrp() const { return vrp_.back(); }
  const Footstep& final_left() const { return final_left_; }
  const Footstep& final_right() const { return final_right_; }

  double start_time() const { return t_start_; }
  double end_time() const { return t_end_; }
  double total_duration() const { return t_end_ - t_start_; }
  double omega() const { return omega_; }
  const DcmPlannerConfig& config() const { return config_; }
  bool has_plan() const { return !phases_.empty(); }

  /// Cubic Hermite pieces reproducing dcm(t) / com(t): every phase split into
  /// ceil(duration / resolution) equal pieces (boundaries on the phase boundaries), end
  /// values and velocities taken from the plan. Clears `out` first.
  void export_dcm_segments(double resolution, std::vector<HermiteSegment>& out) const;
  void export_com_segments(double resolution, std::vector<HermiteSegment>& out) const;

 private:
  void compute_vrps(const Footstep& left, const Footstep& right,
                    const std::vector<Footstep>& steps);
  void backward_recursion();
  void build_segments(const DcmState& initial, double t_transfer);
  void build_pelvis(const Footstep& left, const Footstep& right,
                    const std::vector<Footstep>& steps);
  void push_phase(PhaseType type, double duration, int step, const DcmSegment& seg);
  void export_segments(double resolution, bool com, std::vector<HermiteSegment>& out) const;
  const DcmSegment& segment(double t) const { return segments_[std::size_t(phase_index(t))]; }

  DcmPlannerConfig config_;
  double omega_ = 1.0;
  double t_start_ = 0.0, t_end_ = 0.0;
  const char* error_ = "no plan";
  std::vector<Eigen::Vector3d> vrp_;     // r_1..r_{N+1}
  std::vector<Eigen::Vector3d> xi_ini_;  // xi_ini,1..N+1
  std::vector<FootSide> swing_side_;     // per step
  std::vector<DcmSegment> segments_;     // one per phase
  std::vector<ContactPhase> phases_;
  std::vector<rpc::interp::HermiteQuaternionCurve> pelvis_;  // one per phase
  Footstep final_left_, final_right_;
};

}  // namespace rpc::planning
