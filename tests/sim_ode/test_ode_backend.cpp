// OdeBackend: state round trip, joint order, free fall, external wrench, arm
// PD hold against rpc::model gravity.
#include <gtest/gtest.h>

#include <cmath>

#include "ode_test_util.hpp"
#include "rpc/model/centroidal.hpp"
#include "rpc/model/dynamics.hpp"

namespace rpc::sim::test {
namespace {

constexpr double kG = 9.81;

TEST(OdeBackend, JointOrderIsTheModelOrder) {
  OdeBackend b(humanoid_spec());
  EXPECT_STREQ(b.engine_name(), "ode");
  ASSERT_EQ(b.num_joints(), static_cast<int>(b.model().joints().size()));
  EXPECT_EQ(b.num_joints(), 27);  // 25 actuated + 2 passive proximal knees
  for (int j = 0; j < b.num_joints(); ++j)
    EXPECT_EQ(b.joint_names()[j], b.model().joints()[j].name);
  EXPECT_EQ(b.joint_names()[0], "l_hip_yaw");  // depth-first URDF order
}

TEST(OdeBackend, SetStateRoundTripHumanoid) {
  OdeBackend b(humanoid_spec());
  Eigen::VectorXd q = humanoid_stand(b);
  q[b.model().joint_index("l_hip_roll")] = 0.2;
  q[b.model().joint_index("neck_pitch")] = -0.4;
  q[b.model().joint_index("r_shoulder_pitch")] = 1.1;
  Eigen::VectorXd qd = Eigen::VectorXd::LinSpaced(b.num_joints(), -1.0, 1.0);
  for (const auto& c : humanoid_spec().coupled)
    qd[b.model().joint_index(c.slave)] = qd[b.model().joint_index(c.master)];
  BaseState base;
  base.pos_W = Eigen::Vector3d(0.3, -0.2, 1.5);
  base.quat_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  base.lin_vel_W = Eigen::Vector3d(0.1, -0.2, 0.3);
  base.ang_vel_W = Eigen::Vector3d(-0.3, 0.2, 0.5);
  b.set_state(base, q, qd);

  Eigen::VectorXd q_out, qd_out;
  b.joint_state(q_out, qd_out);
  EXPECT_LT((q_out - q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((qd_out - qd).cwiseAbs().maxCoeff(), 1e-9);
  BaseState out;
  b.base_state(out);
  EXPECT_LT((out.pos_W - base.pos_W).norm(), 1e-12);
  EXPECT_GT(std::abs(out.quat_WB.dot(base.quat_WB)), 1.0 - 1e-12);
  EXPECT_LT((out.lin_vel_W - base.lin_vel_W).norm(), 1e-12);
  EXPECT_LT((out.ang_vel_W - base.ang_vel_W).norm(), 1e-12);
  EXPECT_EQ(b.time(), 0.0);

  // CoM and its velocity against the model (independent oracle: bodies at CoM).
  const rpc::model::Model& m = b.model();
  rpc::model::Data d(m);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv());
  v.head<3>() = base.lin_vel_W;
  v.segment<3>(3) = base.quat_WB.toRotationMatrix().transpose() * base.ang_vel_W;
  for (int j = 0; j < b.num_joints(); ++j) v[m.joints()[j].idx_v] = qd[j];
  rpc::model::center_of_mass(m, d, model_q(b, base, q), v);
  Eigen::Vector3d c, vc;
  b.com(c, vc);
  EXPECT_LT((c - d.com_W).norm(), 1e-12);
  EXPECT_LT((vc - d.vcom_W).norm(), 1e-12);

  // One step: every joint moves by qd dt (sign convention of ODE's angles),
  // up to qdd dt^2 (|qdd| < 500 rad/s^2 here).
  b.step(Eigen::VectorXd::Zero(b.num_joints()));
  Eigen::VectorXd q1, qd1;
  b.joint_state(q1, qd1);
  const double dt = b.timestep();
  EXPECT_LT((q1 - q - qd * dt).cwiseAbs().maxCoeff(), 500.0 * dt * dt);
  EXPECT_DOUBLE_EQ(b.time(), dt);
}

TEST(OdeBackend, SetStateRoundTripArmWithPrismaticFinger) {
  OdeBackend b(arm_spec());
  ASSERT_EQ(b.num_joints(), 8);
  const Eigen::VectorXd q =
      (Eigen::VectorXd(8) << 0.3, 0.5, -0.4, -1.0, 0.2, 0.7, -0.5, 0.02).finished();
  const Eigen::VectorXd qd =
      (Eigen::VectorXd(8) << 0.1, -0.2, 0.3, -0.4, 0.5, -0.6, 0.7, 0.01).finished();
  b.set_state(BaseState{}, q, qd);
  Eigen::VectorXd q_out, qd_out;
  b.joint_state(q_out, qd_out);
  EXPECT_LT((q_out - q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((qd_out - qd).cwiseAbs().maxCoeff(), 1e-9);
  BaseState out;
  b.base_state(out);
  EXPECT_LT(out.pos_W.norm(), 1e-15);  // welded at the identity
}

/// Drops a robot with its lowest foot frame `clearance` above the ground; its
/// lowest geometry is then `fall` above the ground.
void drop_test(const SimRobotSpec& spec, const Eigen::VectorXd* posture, double clearance,
               double fall) {
  OdeBackend b(spec);
  const Eigen::VectorXd q = posture != nullptr ? *posture : Eigen::VectorXd::Zero(b.num_joints());
  BaseState base;
  base.pos_W.z() = base_height_for(b, q, spec.foot_frames, clearance);
  b.set_state(base, q, Eigen::VectorXd::Zero(b.num_joints()));
  Eigen::Vector3d c0, vc;
  b.com(c0, vc);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(b.num_joints());
  const double dt = b.timestep();
  int k = 0;
  BaseState s;
  ImuReading imu;
  while (true) {
    b.step(zero);
    ++k;
    if (b.num_contacts() > 0) break;
    ASSERT_LT(k, 2000) << "never touched the ground";
    // Semi-implicit Euler: v_k = -g k dt, z_k = z0 - g dt^2 k (k + 1) / 2, i.e.
    // the continuous z0 - g t^2 / 2 minus g t dt / 2. Internal (joint) forces
    // cancel in the CoM, so the CoM follows this to round-off; the base too,
    // since uniform gravity from rest excites no joint motion.
    const double t = k * dt;
    const double z_cont = c0.z() - 0.5 * kG * t * t;
    Eigen::Vector3d c;
    b.com(c, vc);
    EXPECT_NEAR(c.z(), z_cont, 0.5 * kG * t * dt + 1e-9);
    EXPECT_NEAR(c.z(), c0.z() - 0.5 * kG * dt * dt * k * (k + 1), 1e-9);
    EXPECT_NEAR(vc.z(), -kG * t, 1e-9);
    b.base_state(s);
    EXPECT_NEAR(s.pos_W.z() - base.pos_W.z(), c.z() - c0.z(), 1e-9);
    b.imu(imu);
    EXPECT_LT(imu.accel_I.norm(), 1e-6) << "free fall: zero specific force";
  }
  // First contact after falling `clearance` (the feet are lowest): t = sqrt(2 h / g)
  // up to the integrator's half-step lag and the one-step detection delay.
  const double t_contact = k * dt;
  EXPECT_NEAR(t_contact, std::sqrt(2.0 * fall / kG), 3.0 * dt);
  // Then it collapses (zero torques) and comes to rest on the ground.
  for (int i = 0; i < static_cast<int>(3.0 / dt); ++i) b.step(zero);
  Eigen::Vector3d c;
  b.com(c, vc);
  EXPECT_LT(vc.norm(), 0.05);
  EXPECT_GT(c.z(), 0.0);
  EXPECT_LT(c.z(), c0.z() - fall + 0.01);  // below its height at touchdown: it settled
  EXPECT_GT(b.num_contacts(), 0);
}

TEST(OdeBackend, DropHumanoid) {
  OdeBackend probe(humanoid_spec());
  const Eigen::VectorXd q = humanoid_stand(probe);
  drop_test(humanoid_spec(), &q, 1.0, 1.0);  // the soles are the lowest geometry
}

TEST(OdeBackend, DropQuadruped) {
  OdeBackend probe(quadruped_spec());
  const Eigen::VectorXd q = joints(probe, {{"fl_hip_flex", 0.8},
                                           {"fr_hip_flex", 0.8},
                                           {"hl_hip_flex", 0.8},
                                           {"hr_hip_flex", 0.8},
                                           {"fl_knee", -1.5},
                                           {"fr_knee", -1.5},
                                           {"hl_knee", -1.5},
                                           {"hr_knee", -1.5}});
  // Foot frames are sphere centres (r = 0.02): 1.02 m puts the spheres 1 m up.
  drop_test(quadruped_spec(), &q, 1.02, 1.0);
}

TEST(OdeBackend, ExternalWrenchAcceleratesTheCom) {
  OdeBackend b(humanoid_spec());
  BaseState base;
  base.pos_W.z() = 3.0;  // high enough not to land during the test
  const Eigen::VectorXd q = humanoid_stand(b);
  b.set_state(base, q, Eigen::VectorXd::Zero(b.num_joints()));
  const double m = b.model().total_mass();
  const Eigen::Vector3d F(60.0, -30.0, 20.0);
  const int pelvis = b.body_index("pelvis");
  EXPECT_EQ(b.body_index("torso"), pelvis);  // merged fixed link -> parent body
  EXPECT_THROW(b.body_index("no_such_link"), std::runtime_error);
  // A torque too: it must not change the CoM acceleration.
  b.set_external_wrench(pelvis, F, Eigen::Vector3d(1.0, 2.0, -1.0));
  Eigen::Vector3d c0, v0, c1, v1;
  b.com(c0, v0);
  const int n = 200;
  for (int i = 0; i < n; ++i) b.step(Eigen::VectorXd::Zero(b.num_joints()));
  b.com(c1, v1);
  const double T = n * b.timestep();
  // Only gravity and F are external: m dv = (F + m g) T exactly per step.
  const Eigen::Vector3d expected = (F / m + Eigen::Vector3d(0, 0, -kG)) * T;
  EXPECT_LT((v1 - v0 - expected).norm(), 1e-9 * n);
  EXPECT_EQ(b.num_contacts(), 0);
  // Cleared: free fall again.
  b.set_external_wrench(pelvis, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  b.step(Eigen::VectorXd::Zero(b.num_joints()));
  Eigen::Vector3d c2, v2;
  b.com(c2, v2);
  EXPECT_LT((v2 - v1 - Eigen::Vector3d(0, 0, -kG) * b.timestep()).norm(), 1e-9);
}

TEST(OdeBackend, ArmHoldsPoseWithGravityOverKpError) {
  SimRobotSpec spec = arm_spec();
  spec.joint_damping = 2.0;  // implicit; does not change the equilibrium
  OdeBackend b(spec);
  const Eigen::VectorXd q_des =
      (Eigen::VectorXd(8) << 0.3, 0.6, -0.4, -1.2, 0.2, 0.8, -0.5, 0.02).finished();
  b.set_state(BaseState{}, q_des, Eigen::VectorXd::Zero(8));
  Eigen::VectorXd kp, kd;
  bounded_pd_gains(b, BaseState{}, q_des, 400.0, 4.0, kp, kd);
  Eigen::VectorXd q, qd, q_prev, qd_prev, tau(8);
  const double dt = b.timestep();
  for (int i = 0; i < static_cast<int>(8.0 / dt); ++i) {
    b.joint_state(q, qd);
    tau = kp.cwiseProduct(q_des - q) - kd.cwiseProduct(qd);
    qd_prev = qd;
    b.step(tau);
  }
  b.joint_state(q, qd);
  const Eigen::VectorXd qdd = (qd - qd_prev) / dt;
  // Equilibrium of  kp (q_des - q) - (kd + d) qd = M qdd + C qd + g(q):
  // err = q_des - q = g / kp + residual, |residual| <= (|(kd + d) qd| + |M qdd|) / kp.
  const rpc::model::Model& m = b.model();
  rpc::model::Data d(m);
  const Eigen::VectorXd g = rpc::model::generalized_gravity(m, d, q);
  const Eigen::MatrixXd M = rpc::model::crba(m, d, q);
  const Eigen::VectorXd err = q_des - q;
  const Eigen::VectorXd residual =
      (kd.array() + spec.joint_damping) * qd.array().abs() + (M * qdd).array().abs();
  const Eigen::VectorXd bound = residual.cwiseQuotient(kp) + Eigen::VectorXd::Constant(8, 1e-7);
  const Eigen::VectorXd predicted = g.cwiseQuotient(kp);
  EXPECT_LT(qd.cwiseAbs().maxCoeff(), 1e-3) << "settled";
  EXPECT_GT(predicted.cwiseAbs().maxCoeff(), 0.01) << "the pose must load the joints";
  for (int j = 0; j < 8; ++j) {
    EXPECT_NEAR(err[j], predicted[j], bound[j]) << b.joint_names()[j] << " qd " << qd[j];
  }
}

// Armature a and damping d (the passive motor row): one step from rest with
// torques tau must give the semi-implicit Euler acceleration of MuJoCo's
// integrator,  (M + diag(a) + h diag(d)) qdd = tau - g(q)  (qd = 0, so no
// Coriolis term and the damping acts only through qd+ = h qdd). Checked on the
// fixed-base arm (hinges and the prismatic finger) and on the quadruped in the
// air (floating base: armature on the joint dofs only).
void check_one_step_armature(SimRobotSpec spec, const BaseState& base, const Eigen::VectorXd& q) {
  spec.joint_armature = 0.01;
  spec.joint_damping = 0.5;
  OdeBackend b(spec);
  const rpc::model::Model& m = b.model();
  rpc::model::Data d(m);
  const int n = b.num_joints();
  const Eigen::VectorXd tau = Eigen::VectorXd::LinSpaced(n, -1.5, 2.0);
  b.set_state(base, q, Eigen::VectorXd::Zero(n));
  b.step(tau);
  Eigen::VectorXd q1, qd1;
  b.joint_state(q1, qd1);
  const double h = b.timestep();

  const Eigen::VectorXd qm = model_q(b, base, q);
  Eigen::MatrixXd M = rpc::model::crba(m, d, qm);
  const Eigen::MatrixXd M_rigid = M;
  Eigen::VectorXd rhs = -rpc::model::generalized_gravity(m, d, qm);
  for (int j = 0; j < n; ++j) {
    const int v = m.joints()[j].idx_v;
    M(v, v) += spec.joint_armature + h * spec.joint_damping;
    rhs[v] += tau[j];
  }
  const Eigen::VectorXd a = M.ldlt().solve(rhs);
  const Eigen::VectorXd a_rigid = M_rigid.ldlt().solve(rhs);
  double worst = 0.0, effect = 0.0;
  for (int j = 0; j < n; ++j) {
    const int v = m.joints()[j].idx_v;
    worst = std::max(worst, std::abs(qd1[j] / h - a[v]));
    effect = std::max(effect, std::abs(a_rigid[v] - a[v]));
  }
  const double scale = a.cwiseAbs().maxCoeff();
  EXPECT_LT(worst, 1e-6 * scale) << "joint accelerations vs (M + a + h d) qdd = tau - g";
  EXPECT_GT(effect, 1e3 * worst) << "armature and damping must change the step measurably";
}

TEST(OdeBackend, ArmatureAndDampingMatchMujocosEulerStep) {
  const Eigen::VectorXd q_arm =
      (Eigen::VectorXd(8) << 0.3, 0.6, -0.4, -1.2, 0.2, 0.8, -0.5, 0.02).finished();
  check_one_step_armature(arm_spec(), BaseState{}, q_arm);
  OdeBackend probe(quadruped_spec());
  BaseState air;
  air.pos_W = Eigen::Vector3d(0.0, 0.0, 2.0);
  air.quat_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, -2, 0.5).normalized()));
  // A posture strictly inside the joint limits (away from the stop rows).
  Eigen::VectorXd q_quad(probe.num_joints());
  for (int j = 0; j < probe.num_joints(); ++j) {
    const auto& joint = probe.model().joints()[j];
    q_quad[j] = joint.lower + (0.3 + 0.4 * j / probe.num_joints()) * (joint.upper - joint.lower);
  }
  check_one_step_armature(quadruped_spec(), air, q_quad);
}

// Stops: the arm's joint6 range [-0.0175, 3.7525] reaches beyond ODE's
// (-pi, pi] hinge angle, and the finger rests on its lower stop. With armature
// and damping (the passive motor row) a joint must sit still on a stop, and
// joint6 must be stopped at its URDF limit, not at pi.
TEST(OdeBackend, StopsAtUrdfLimitsBeyondPiAndQuietOnAStop) {
  SimRobotSpec spec = arm_spec();
  spec.joint_armature = 0.01;
  spec.joint_damping = 0.1;
  OdeBackend b(spec);
  const int j6 = b.model().joint_index("joint6"), finger = b.model().joint_index("finger_joint");
  Eigen::VectorXd q = (Eigen::VectorXd(8) << 0.0, 0.3, 0.0, -1.5, 0.0, 3.5, 0.0, 0.0).finished();
  b.set_state(BaseState{}, q, Eigen::VectorXd::Zero(8));
  Eigen::VectorXd q1, qd1;
  b.joint_state(q1, qd1);
  EXPECT_NEAR(q1[j6], 3.5, 1e-9) << "a posture beyond pi round-trips";
  // Hold every joint with a PD, push joint6 up into its stop (3.7525) and the
  // finger down into its stop (0).
  Eigen::VectorXd kp, kd;
  bounded_pd_gains(b, BaseState{}, q, 400.0, 4.0, kp, kd);
  Eigen::VectorXd q_des = q;
  q_des[j6] = 4.5;  // beyond the stop
  q_des[finger] = -0.02;
  double finger_peak = 0.0, j6_peak = 0.0;
  for (int i = 0; i < 2000; ++i) {
    b.joint_state(q1, qd1);
    b.step(kp.cwiseProduct(q_des - q1) - kd.cwiseProduct(qd1));
    if (i > 1000) {
      finger_peak = std::max(finger_peak, std::abs(q1[finger]));
      j6_peak = std::max(j6_peak, std::abs(qd1[j6]));
    }
  }
  b.joint_state(q1, qd1);
  EXPECT_NEAR(q1[j6], 3.7525, 0.01) << "joint6 stops at its URDF limit";
  EXPECT_LT(j6_peak, 0.01) << "and stays there";
  EXPECT_LT(finger_peak, 1e-3) << "the finger sits on its stop (q = 0) without chattering";
  EXPECT_LT(std::abs(qd1[finger]), 1e-3);
  // Off the stop again: the finger opens to 0.02 under its PD.
  q_des[finger] = 0.02;
  for (int i = 0; i < 2000; ++i) {
    b.joint_state(q1, qd1);
    b.step(kp.cwiseProduct(q_des - q1) - kd.cwiseProduct(qd1));
  }
  b.joint_state(q1, qd1);
  EXPECT_NEAR(q1[finger], 0.02, 2e-3);
}

}  // namespace
}  // namespace rpc::sim::test
