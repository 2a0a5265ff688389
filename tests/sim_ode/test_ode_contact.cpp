// OdeBackend with ground contact: humanoid standing under a joint PD (foot
// wrenches, CoP, IMU at rest), rolling-knee coupling error, allocation-free step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "alloc_counter.hpp"
#include "ode_test_util.hpp"

namespace rpc::sim::test {
namespace {

constexpr double kG = 9.81;

/// Humanoid on its soles in the standing posture, held by a joint PD on the
/// actuated joints (passive joints get zero torque, as from the bridge).
class StandingHumanoid {
 public:
  StandingHumanoid() : backend_(spec()) {
    q_des_ = humanoid_stand(backend_);
    BaseState base;
    base.pos_W.z() = base_height_for(backend_, q_des_, {"l_foot_contact", "r_foot_contact"}, 0.0);
    backend_.set_state(base, q_des_, Eigen::VectorXd::Zero(backend_.num_joints()));
    bounded_pd_gains(backend_, base, q_des_, kKpMax, kKdMax, kp_, kd_);
    for (const auto& c : spec().coupled) {  // passive joints get no torque
      kp_[backend_.model().joint_index(c.slave)] = 0.0;
      kd_[backend_.model().joint_index(c.slave)] = 0.0;
    }
    tau_ = Eigen::VectorXd::Zero(backend_.num_joints());
  }
  static SimRobotSpec spec() {
    SimRobotSpec s = humanoid_spec();
    // Implicit in ODE (unconditionally stable); damps the whole-body sway mode
    // that the inertia-bounded explicit kd cannot.
    s.joint_damping = 50.0;
    return s;
  }
  void step() {
    backend_.joint_state(q_, qd_);
    tau_ = kp_.cwiseProduct(q_des_ - q_) - kd_.cwiseProduct(qd_);
    backend_.step(tau_);
  }
  OdeBackend& backend() { return backend_; }
  Eigen::VectorXd& q_des() { return q_des_; }

  static constexpr double kKpMax = 1500.0;
  static constexpr double kKdMax = 10.0;

 private:
  OdeBackend backend_;
  Eigen::VectorXd q_des_, q_, qd_, tau_, kp_, kd_;
};

TEST(OdeContact, StandingHumanoidFeetCarryItsWeight) {
  StandingHumanoid h;
  OdeBackend& b = h.backend();
  const double dt = b.timestep();
  for (int i = 0; i < static_cast<int>(2.0 / dt); ++i) h.step();
  std::vector<FootReading> feet(2);
  double fz_sum = 0.0;
  int n = 0;
  for (int i = 0; i < static_cast<int>(0.5 / dt); ++i, ++n) {
    h.step();
    b.feet(feet);
    fz_sum += feet[0].force_W.z() + feet[1].force_W.z();
    ASSERT_TRUE(feet[0].contact && feet[1].contact);
    ASSERT_EQ(b.non_foot_ground_contacts(), 0);
    for (const FootReading& f : feet) {
      // Sole frame is level: wrench_S force = world force (up to the tilt).
      ASSERT_GT(f.wrench_S[2], 0.0);
      const double cop_x = -f.wrench_S[4] / f.wrench_S[2];
      const double cop_y = f.wrench_S[3] / f.wrench_S[2];
      EXPECT_LE(std::abs(cop_x), 0.08) << "CoP outside the 0.16 m foot";
      EXPECT_LE(std::abs(cop_y), 0.04) << "CoP outside the 0.08 m foot";
    }
  }
  const double weight = b.model().total_mass() * kG;
  const double mean = fz_sum / n;
  std::printf("[ode] standing: mean sum fz = %.3f N, m g = %.3f N (%.3f %%)\n", mean, weight,
              100.0 * (mean - weight) / weight);
  EXPECT_NEAR(mean, weight, 0.02 * weight);
  // The robot stands still: base velocity ~ 0 and the accelerometer reads +g.
  BaseState s;
  b.base_state(s);
  EXPECT_LT(s.lin_vel_W.norm(), 0.01);
  ImuReading imu;
  b.imu(imu);
  const Eigen::Vector3d g_I =
      imu.quat_WI.toRotationMatrix().transpose() * Eigen::Vector3d(0, 0, kG);
  EXPECT_LT((imu.accel_I - g_I).norm(), 0.1);
  EXPECT_NEAR(imu.accel_I.norm(), kG, 0.1);
  EXPECT_LT(imu.gyro_I.norm(), 0.01);
}

/// Max |q_passive - q_driver| while the knees are driven through a squat.
TEST(OdeContact, RollingKneeCouplingError) {
  StandingHumanoid h;
  OdeBackend& b = h.backend();
  const rpc::model::Model& m = b.model();
  const int lp = m.joint_index("l_knee_proximal"), ld = m.joint_index("l_knee_distal");
  const int rp = m.joint_index("r_knee_proximal"), rd = m.joint_index("r_knee_distal");
  const int lh = m.joint_index("l_hip_pitch"), rh = m.joint_index("r_hip_pitch");
  const int la = m.joint_index("l_ankle_pitch"), ra = m.joint_index("r_ankle_pitch");
  const double dt = b.timestep();
  Eigen::VectorXd q, qd;
  double max_err = 0.0, max_knee_rate = 0.0;
  // Squat at 1 Hz: knee (each half) 0.3 +- 0.2 rad, hips/ankles follow.
  for (int i = 0; i < static_cast<int>(3.0 / dt); ++i) {
    const double half = 0.3 + 0.2 * std::sin(2.0 * M_PI * 1.0 * i * dt);
    h.q_des()[ld] = h.q_des()[rd] = half;
    h.q_des()[lp] = h.q_des()[rp] = half;
    h.q_des()[lh] = h.q_des()[rh] = -half;
    h.q_des()[la] = h.q_des()[ra] = -half;
    h.step();
    b.joint_state(q, qd);
    max_err = std::max({max_err, std::abs(q[lp] - q[ld]), std::abs(q[rp] - q[rd])});
    max_knee_rate = std::max(max_knee_rate, std::abs(qd[ld]));
  }
  std::printf("[ode] rolling knee: max |q_prox - q_dist| = %.3e rad (max knee rate %.2f rad/s)\n",
              max_err, max_knee_rate);
  EXPECT_GT(max_knee_rate, 0.5) << "the knees must actually move";
  // The transmission joint is a hard velocity constraint solved exactly by the
  // direct LCP; what remains is position drift: the constraint is linearised
  // at the start of the step while the bodies rotate by ~ qd dt, a second-
  // order error ~ (qd dt)^2 per step, removed at rate ERP (kJointErp = 0.2) per
  // step, so |e| ~ (qd dt)^2 / ERP. Bound: 3x that at the largest knee rate.
  // (A stiff PD coupling at 1 kHz is limited to k < I/dt^2 ~ 400 N m/rad by
  // the 0.3 kg knee link, i.e. > 0.04 rad under a 16 N m knee load.)
  const double erp = OdeBackend::kJointErp;
  const double bound = 3.0 * (max_knee_rate * dt) * (max_knee_rate * dt) / erp;
  std::printf("[ode] rolling knee: bound %.3e rad\n", bound);
  EXPECT_LT(max_err, bound);
}

TEST(OdeContact, StepAndReadingsDoNotAllocate) {
  StandingHumanoid h;
  OdeBackend& b = h.backend();
  for (int i = 0; i < 200; ++i) h.step();  // contacts established, ODE arenas grown
  ASSERT_GT(b.num_contacts(), 0);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(b.num_joints());
  Eigen::VectorXd q(b.num_joints()), qd(b.num_joints());
  std::vector<FootReading> feet(2);
  BaseState s;
  ImuReading imu;
  Eigen::Vector3d c, vc;
  b.set_external_wrench(b.body_index("pelvis"), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero());
  rpc::test::AllocGuard g;
  for (int i = 0; i < 50; ++i) {
    b.step(tau);
    b.joint_state(q, qd);
    b.base_state(s);
    b.imu(imu);
    b.feet(feet);
    b.com(c, vc);
    (void)b.non_foot_ground_contacts();
  }
  EXPECT_EQ(g.count(), 0u);
}

TEST(OdeContact, QuadrupedStandsOnItsFeet) {
  OdeBackend b(quadruped_spec());
  const Eigen::VectorXd q_des = joints(b, {{"fl_hip_flex", 0.8},
                                           {"fr_hip_flex", 0.8},
                                           {"hl_hip_flex", 0.8},
                                           {"hr_hip_flex", 0.8},
                                           {"fl_knee", -1.5},
                                           {"fr_knee", -1.5},
                                           {"hl_knee", -1.5},
                                           {"hr_knee", -1.5}});
  BaseState base;
  base.pos_W.z() = base_height_for(b, q_des, quadruped_spec().foot_frames, 0.02);
  b.set_state(base, q_des, Eigen::VectorXd::Zero(b.num_joints()));
  Eigen::VectorXd q, qd;
  std::vector<FootReading> feet(4);
  for (int i = 0; i < 2000; ++i) {
    b.joint_state(q, qd);
    b.step(60.0 * (q_des - q) - 1.0 * qd);
  }
  b.feet(feet);
  double fz = 0.0;
  for (const FootReading& f : feet) {
    EXPECT_TRUE(f.contact);
    fz += f.force_W.z();
  }
  EXPECT_NEAR(fz, b.model().total_mass() * kG, 0.02 * b.model().total_mass() * kG);
  EXPECT_EQ(b.non_foot_ground_contacts(), 0);
}

}  // namespace
}  // namespace rpc::sim::test
