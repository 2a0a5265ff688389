// Task Jacobians and bias accelerations against finite differences along the motion.
//
// Oracle: with a = 0 and v constant, q(t) = integrate(q, v, t) (model.hpp), so
//   d/dt x(q(t))      = J v          (position-level tasks; orientation: world
//                                     rotation vector of R(t+) R(t-)^T)
//   d/dt (J(q(t)) v)  = Jdot_v.
// Central differences with step h have truncation error O(h^2 |x'''|) and round-off
// O(eps |x| / h); with h = 1e-5 both are < 1e-8 for these O(1) quantities, so a
// 1e-6 relative tolerance cannot hide a wrong term (a missing term is O(|v|^2) ~ 1).
#include <gtest/gtest.h>

#include <random>

#include "rpc/wbc/rotation_error.hpp"
#include "rpc/wbc/selected_joint_task.hpp"
#include "rpc/wbc/wbo_task.hpp"
#include "wbc_fixtures.hpp"

namespace rpc::wbc {
namespace {

using rpc::model::RobotSystem;

struct Sample {
  Eigen::VectorXd pos, vel, jdot_v;
  Eigen::MatrixXd J;
};

Sample eval(Task& task, RobotSystem& rs, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  rs.update(q, v);
  task.update(rs, q, v);
  return {task.pos(), task.vel(), task.jdot_v(), task.jacobian()};
}

Eigen::VectorXd pos_difference(const Task& task, const Eigen::VectorXd& xp,
                               const Eigen::VectorXd& xm) {
  if (task.pos_dim() == 4) {
    return orientation_error_W(quat_from_wxyz(xp.head<4>()), quat_from_wxyz(xm.head<4>()));
  }
  return xp - xm;
}

class TaskFD : public ::testing::Test {
 protected:
  void SetUp() override {
    rs_ = test::load_robot("humanoid", true);
    q_ = test::humanoid_standing_q(*rs_);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 7; i < rs_->nq(); ++i) q_(i) += 0.2 * u(gen);
    Eigen::Quaterniond quat(
        Eigen::AngleAxisd(0.3, Eigen::Vector3d(u(gen), u(gen), u(gen)).normalized()));
    q_.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
    v_ = Eigen::VectorXd::Zero(rs_->nv());
    for (int i = 0; i < rs_->nv(); ++i) v_(i) = u(gen);
  }

  /// check_pos: x is the integral of J v (false for momentum / WBO proxy).
  void check(Task& task, bool check_pos) {
    const double h = 1e-5;
    Eigen::VectorXd qp(rs_->nq()), qm(rs_->nq());
    rpc::model::integrate(rs_->model(), q_, v_, h, qp);
    rpc::model::integrate(rs_->model(), q_, v_, -h, qm);
    const Sample s0 = eval(task, *rs_, q_, v_);
    const Sample sp = eval(task, *rs_, qp, v_);
    const Sample sm = eval(task, *rs_, qm, v_);
    ASSERT_EQ(s0.J.rows(), task.dim());
    ASSERT_EQ(s0.J.cols(), rs_->nv());
    EXPECT_LT((s0.vel - s0.J * v_).norm(), 1e-12 * (1.0 + s0.vel.norm())) << task.name();
    if (check_pos) {
      const Eigen::VectorXd xdot_fd = pos_difference(task, sp.pos, sm.pos) / (2.0 * h);
      EXPECT_LT((xdot_fd - s0.vel).norm(), 1e-6 * (1.0 + s0.vel.norm()))
          << task.name() << "\nfd " << xdot_fd.transpose() << "\nJv " << s0.vel.transpose();
    }
    const Eigen::VectorXd jdv_fd = (sp.J * v_ - sm.J * v_) / (2.0 * h);
    EXPECT_LT((jdv_fd - s0.jdot_v).norm(), 1e-6 * (1.0 + s0.jdot_v.norm()))
        << task.name() << "\nfd " << jdv_fd.transpose() << "\nJdv " << s0.jdot_v.transpose();
  }

  std::unique_ptr<RobotSystem> rs_;
  Eigen::VectorXd q_, v_;
};

TEST_F(TaskFD, JointTask) {
  JointTask t(*rs_);
  EXPECT_EQ(t.dim(), rs_->nv() - 6 - 2);  // 25 actuated joints, passive knees excluded
  check(t, true);
}

TEST_F(TaskFD, SelectedJointTask) {
  SelectedJointTask t(*rs_, "arms", {"l_elbow", "r_shoulder_pitch", "neck_pitch"});
  EXPECT_EQ(t.dim(), 3);
  check(t, true);
}

TEST_F(TaskFD, LinkPosTask) {
  LinkPosTask t(*rs_, "l_hand_pos", "l_hand_contact");
  check(t, true);
}

TEST_F(TaskFD, LinkOriTask) {
  LinkOriTask t(*rs_, "r_foot_ori", "r_foot_contact");
  check(t, true);
  LinkOriTask base(*rs_, "pelvis_ori", "pelvis");  // angular base velocity is body-frame in v
  check(base, true);
}

TEST_F(TaskFD, CoMTask) {
  CoMTask t(*rs_);
  check(t, true);
  CoMTask xy(*rs_, "com_xy", CoMTask::Axes::kXY);
  EXPECT_EQ(xy.dim(), 2);
  check(xy, true);
}

TEST_F(TaskFD, CAMTask) {
  CAMTask t(*rs_);
  check(t, false);
  rs_->update(q_, v_);
  t.update(*rs_, q_, v_);
  EXPECT_LT((t.vel() - rs_->centroidal_momentum().tail<3>()).norm(), 1e-10);
}

TEST_F(TaskFD, WBOTask) {
  WBOTask t(*rs_, "torso");
  check(t, false);
  // Average angular velocity: I_c w_avg = k_G.
  rs_->update(q_, v_);
  t.update(*rs_, q_, v_);
  const Eigen::Matrix3d I_c = rs_->centroidal_inertia().bottomRightCorner<3, 3>();
  EXPECT_LT((I_c * t.vel() - rs_->centroidal_momentum().tail<3>()).norm(), 1e-10);
  // For a rigid-body motion (only the base moves) w_avg is the base angular velocity.
  Eigen::VectorXd vb = Eigen::VectorXd::Zero(rs_->nv());
  vb.segment<3>(3) << 0.3, -0.2, 0.5;
  rs_->update(q_, vb);
  t.update(*rs_, q_, vb);
  const Eigen::Matrix3d R_WB =
      Eigen::Quaterniond(q_(3), q_(4), q_(5), q_(6)).normalized().toRotationMatrix();
  EXPECT_LT((t.vel() - R_WB * vb.segment<3>(3)).norm(), 1e-10);
}

TEST_F(TaskFD, CommandLawAndOrientationErrorSign) {
  rs_->update(q_, v_);
  LinkOriTask t(*rs_, "torso_ori", "torso");
  t.update(*rs_, q_, v_);
  const Eigen::Quaterniond q_now = quat_from_wxyz(t.pos().head<4>());
  const Eigen::Vector3d delta(0.01, -0.02, 0.015);  // world-frame rotation
  const Eigen::Quaterniond q_des =
      Eigen::Quaterniond(Eigen::AngleAxisd(delta.norm(), delta.normalized())) * q_now;
  EXPECT_TRUE(t.set_desired_pos(wxyz_from_quat(q_des)));
  EXPECT_FALSE(t.set_kp(Eigen::VectorXd::Ones(4)));  // wrong size rejected
  const Eigen::Vector3d kp(10, 20, 30), kd(1, 2, 3), wd(0.1, 0.2, 0.3), ad(-1, 0.5, 2);
  t.set_kp(kp);
  t.set_kd(kd);
  t.set_desired_vel(wd);
  t.set_desired_acc(ad);
  t.update(*rs_, q_, v_);
  EXPECT_LT((t.pos_err() - delta).norm(), 1e-12);
  const Eigen::Vector3d expected = ad + kp.cwiseProduct(delta) + kd.cwiseProduct(wd - t.vel());
  EXPECT_LT((t.xddot_cmd() - expected).norm(), 1e-12);
}

TEST(TaskFixedBase, ArmLinkPosTask) {
  auto rs = test::load_robot("arm", false);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(rs->nq(), 0.3);
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(rs->nv(), -1.0, 1.0);
  LinkPosTask t(*rs, "ee_pos", "ee");
  const double h = 1e-5;
  rs->update(q + h * v, v);
  t.update(*rs, q + h * v, v);
  const Eigen::Vector3d xp = t.pos();
  const Eigen::Vector3d jvp = t.vel();
  rs->update(q - h * v, v);
  t.update(*rs, q - h * v, v);
  const Eigen::Vector3d xm = t.pos();
  const Eigen::Vector3d jvm = t.vel();
  rs->update(q, v);
  t.update(*rs, q, v);
  EXPECT_LT(((xp - xm) / (2 * h) - t.vel()).norm(), 1e-6 * (1 + t.vel().norm()));
  EXPECT_LT(((jvp - jvm) / (2 * h) - t.jdot_v()).norm(), 1e-6 * (1 + t.jdot_v().norm()));
}

}  // namespace
}  // namespace rpc::wbc
