// Closed-loop test plant: a single rigid body with point or surface feet, integrated with RK4
// at 1 kHz, driven by the MPC's first-step wrenches held between MPC ticks (zero-order hold,
// as a whole-body controller tracking the MPC forces would apply them). Feet in stance are
// fixed in the world; swing feet follow a SwingTrajectory to the LocomotionMpc's foot target
// and land when it reaches the ground. The body's inertia may vary with time (the VI-MPC
// manoeuvres): the state is the angular momentum L, omega = I_W(t)^-1 L,
// I_W = R I_B(t) R', dL/dt = tau (the exact rigid-body law, gyroscopic terms included).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "mpc_fixtures.hpp"
#include "rpc/mpc/locomotion_mpc.hpp"
#include "rpc/mpc/srbd.hpp"
#include "rpc/mpc/swing_trajectory.hpp"

namespace rpc::mpc::test {

class SrbdPlant {
 public:
  SrbdPlant(double mass, std::function<Eigen::Matrix3d(double)> body_inertia)
      : m_(mass), I_B_(std::move(body_inertia)) {}

  void set_state(const Eigen::Vector3d& rpy, const Eigen::Vector3d& p, const Eigen::Vector3d& w,
                 const Eigen::Vector3d& v, double t) {
    R_ = rotation_from_rpy(rpy);
    p_ = p;
    v_ = v;
    t_ = t;
    L_ = inertia_W(R_, t) * w;
  }

  /// One RK4 step with constant net force F and moment tau about the CoM (world).
  void step(double dt, const Eigen::Vector3d& F, const Eigen::Vector3d& tau) {
    struct D {
      Eigen::Matrix3d R;
      Eigen::Vector3d p, v, L;
    };
    const auto f = [&](const D& x, double t) {
      const Eigen::Vector3d w = inertia_W(x.R, t).inverse() * x.L;
      return D{skew(w) * x.R, x.v, F / m_ + g_, tau};
    };
    const auto add = [](const D& x, double h, const D& d) {
      return D{x.R + h * d.R, x.p + h * d.p, x.v + h * d.v, x.L + h * d.L};
    };
    const D x{R_, p_, v_, L_};
    const D k1 = f(x, t_), k2 = f(add(x, 0.5 * dt, k1), t_ + 0.5 * dt),
            k3 = f(add(x, 0.5 * dt, k2), t_ + 0.5 * dt), k4 = f(add(x, dt, k3), t_ + dt);
    R_ += dt / 6.0 * (k1.R + 2 * k2.R + 2 * k3.R + k4.R);
    p_ += dt / 6.0 * (k1.p + 2 * k2.p + 2 * k3.p + k4.p);
    v_ += dt / 6.0 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v);
    L_ += dt / 6.0 * (k1.L + 2 * k2.L + 2 * k3.L + k4.L);
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R_, Eigen::ComputeFullU | Eigen::ComputeFullV);
    R_ = svd.matrixU() * svd.matrixV().transpose();  // re-orthonormalise
    t_ += dt;
  }

  Eigen::Vector3d omega() const { return inertia_W(R_, t_).inverse() * L_; }
  Eigen::Vector3d rpy() const { return rpy_from_rotation(R_); }
  const Eigen::Vector3d& p() const { return p_; }
  const Eigen::Vector3d& v() const { return v_; }
  double time() const { return t_; }
  Vector12d state() const {
    Vector12d x;
    x << rpy(), p_, omega(), v_;
    return x;
  }

 private:
  Eigen::Matrix3d inertia_W(const Eigen::Matrix3d& R, double t) const {
    return R * I_B_(t) * R.transpose();
  }
  double m_;
  std::function<Eigen::Matrix3d(double)> I_B_;
  Eigen::Vector3d g_ = Eigen::Vector3d(0, 0, -9.81);
  Eigen::Matrix3d R_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero(),
                  L_ = Eigen::Vector3d::Zero();
  double t_ = 0.0;
};

/// Feet of the plant: stance feet stay put, swing feet follow a SwingTrajectory to the
/// MPC's foot target (retargeted at every MPC tick) and land at the ground height.
class PlantFeet {
 public:
  PlantFeet(const std::vector<Eigen::Vector3d>& feet, const SwingConfig& swing, double ground = 0.0)
      : pos_(feet),
        on_ground_(feet.size(), 1),
        scheduled_(feet.size(), 1),
        swing_(feet.size(), SwingTrajectory(swing)),
        ground_(feet.size(), ground) {}

  /// Per servo tick: lift-offs from the schedule, swing motion, touchdowns.
  void update(double t, const LocomotionMpc& loco) {
    for (std::size_t c = 0; c < pos_.size(); ++c) {
      const int ci = static_cast<int>(c);
      const bool scheduled = loco.gait().in_stance(ci, t);
      const bool lift_off = scheduled_[c] && !scheduled;  // the schedule's stance ends
      scheduled_[c] = scheduled ? 1 : 0;
      if (on_ground_[c] && lift_off &&
          swing_[c].start(t, loco.gait().next_touchdown(ci, t), pos_[c], loco.foot_target(ci))) {
        on_ground_[c] = 0;
      }
      if (on_ground_[c]) continue;
      pos_[c] = swing_[c].position(t);
      if (t > swing_[c].t0() + 0.5 * (swing_[c].t1() - swing_[c].t0()) &&
          pos_[c].z() <= ground_[c]) {
        pos_[c].z() = ground_[c];
        on_ground_[c] = 1;
      }
    }
  }
  /// At an MPC tick: swing feet head for the new targets.
  void retarget(double t, const LocomotionMpc& loco) {
    for (std::size_t c = 0; c < pos_.size(); ++c) {
      if (!on_ground_[c]) swing_[c].retarget(t, loco.foot_target(static_cast<int>(c)));
    }
  }
  /// The ground under foot c (a step or a hole for early / late touchdown tests).
  void set_ground(int c, double z) { ground_[static_cast<std::size_t>(c)] = z; }

  const std::vector<Eigen::Vector3d>& pos() const { return pos_; }
  bool on_ground(int c) const { return on_ground_[static_cast<std::size_t>(c)] != 0; }

 private:
  std::vector<Eigen::Vector3d> pos_;
  std::vector<std::uint8_t> on_ground_, scheduled_;
  std::vector<SwingTrajectory> swing_;
  std::vector<double> ground_;
};

/// LocomotionMpc, plant and feet of a robot standing at rest on flat ground at t = 0; the
/// plant's body inertia is the fixture's unless `inertia(t)` is given (base axes).
struct StandingRig {
  StandingRig(const RobotFixture& robot, const LocomotionMpcConfig& cfg, const GaitTable& gait,
              const SwingConfig& swing, std::function<Eigen::Matrix3d(double)> inertia = nullptr)
      : loco(cfg, gait),
        plant(
            robot.mass,
            inertia ? std::move(inertia) : [I = robot.body_inertia](double) { return I; }),
        feet(robot.foot, swing) {
    plant.set_state(Eigen::Vector3d::Zero(), robot.com, Eigen::Vector3d::Zero(),
                    Eigen::Vector3d::Zero(), 0.0);
    loco.reset(0.0);
  }
  LocomotionMpc loco;
  SrbdPlant plant;
  PlantFeet feet;
};

/// Runs plant + feet + LocomotionMpc for `duration` seconds from t0 at 1 kHz; the MPC runs
/// every config.dt. `command(t)` gives the velocity command, `on_tick(t)` observes every
/// servo tick, `joint_plan(t)` (optional) gives VI-MPC predicted joints.
struct ClosedLoop {
  SrbdPlant& plant;
  PlantFeet& feet;
  LocomotionMpc& loco;
  std::function<VelocityCommand(double)> command;
  std::function<const Eigen::MatrixXd*(double)> joint_plan = nullptr;
  std::function<void(const LocomotionInput&)> on_mpc = nullptr;  ///< after every MPC update
  int failed_solves = 0;
  int mpc_ticks = 0;

  void run(double t0, double duration, const std::function<void(double)>& on_tick) {
    const double servo_dt = 0.001;
    const int nc = static_cast<int>(feet.pos().size());
    const int ticks_per_mpc = static_cast<int>(std::lround(loco.config().mpc.dt / servo_dt));
    LocomotionInput in(nc);
    Eigen::Matrix<double, 6, Eigen::Dynamic> wrench =
        Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, nc);
    const int n = static_cast<int>(std::lround(duration / servo_dt));
    for (int i = 0; i < n; ++i) {
      const double t = t0 + i * servo_dt;
      feet.update(t, loco);
      if (i % ticks_per_mpc == 0) {
        in.time = t;
        in.x0 = plant.state();
        for (int c = 0; c < nc; ++c) {
          in.foot_pos.col(c) = feet.pos()[static_cast<std::size_t>(c)];
          in.foot_yaw(c) = in.x0(kTheta + 2);
          in.measured_contact[static_cast<std::size_t>(c)] = feet.on_ground(c) ? 1 : 0;
        }
        in.command = command(t);
        in.joint_plan = joint_plan ? joint_plan(t) : nullptr;
        const MpcSolution& s = loco.update(in);
        if (on_mpc) on_mpc(in);
        ++mpc_ticks;
        if (!s.ok()) ++failed_solves;
        for (int c = 0; c < nc; ++c) wrench.col(c) = s.wrench_at(0, c);
        feet.retarget(t, loco);
      }
      Eigen::Vector3d F = Eigen::Vector3d::Zero(), tau = Eigen::Vector3d::Zero();
      for (int c = 0; c < nc; ++c) {
        if (!feet.on_ground(c)) continue;  // a force on a foot in the air does nothing
        F += wrench.col(c).head<3>();
        tau +=
            (feet.pos()[static_cast<std::size_t>(c)] - plant.p()).cross(wrench.col(c).head<3>()) +
            wrench.col(c).tail<3>();
      }
      plant.step(servo_dt, F, tau);
      if (on_tick) on_tick(t + servo_dt);
    }
  }
};

}  // namespace rpc::mpc::test
