// Internal-consistency tests of rpc::model (no simulator), 100 seeded random
// states per robot:
//   * M equals RNEA columns: M e_i = rnea(q, 0, e_i) - g(q);
//   * rnea(q, v, a) = M a + nle;  M symmetric positive definite;
//   * J v against central differences of frame poses along q (+) t v;
//   * Jdot*v of every frame against central differences of J(q(t)) v along
//     q(t) = q (+) t v (constant v), world-aligned and local; frame velocity = J v;
//   * A_g v against momentum summed body by body; vcom = J_com v;
//     I_g against inertia about the CoM summed body by body;
//   * RobotSystem::update equals the free functions.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "model_test_utils.hpp"
#include "rpc/model/centroidal.hpp"
#include "rpc/model/dynamics.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/robot_system.hpp"

namespace rpc::model::test {
namespace {

constexpr int kStates = 100;
// Exact identities evaluated by different recursions: round-off only.
constexpr double kTolExact = 1e-9;

class Properties : public ::testing::TestWithParam<RobotCase> {
 protected:
  void SetUp() override {
    model_ = std::make_unique<Model>(Model::from_urdf(GetParam().urdf, GetParam().base));
    data_ = std::make_unique<Data>(*model_);
  }
  std::unique_ptr<Model> model_;
  std::unique_ptr<Data> data_;
};

TEST_P(Properties, MassMatrixEqualsRneaColumns) {
  std::mt19937 rng(11);
  const int nv = model_->nv();
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = random_q(*model_, rng);
    const Eigen::MatrixXd M = crba(*model_, *data_, q);
    const Eigen::VectorXd g = generalized_gravity(*model_, *data_, q);
    Eigen::MatrixXd M_rnea(nv, nv);
    for (int i = 0; i < nv; ++i) {
      M_rnea.col(i) =
          rnea(*model_, *data_, q, Eigen::VectorXd::Zero(nv), Eigen::VectorXd::Unit(nv, i)) - g;
    }
    ASSERT_LE(rel_err(M, M_rnea), kTolExact) << "state " << s;
    ASSERT_LE(rel_err(M, M.transpose()), 1e-15) << "state " << s;
    ASSERT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success) << "state " << s;
  }
}

TEST_P(Properties, RneaEqualsMassMatrixTimesAccelerationPlusNle) {
  std::mt19937 rng(12);
  const int nv = model_->nv();
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = random_q(*model_, rng);
    const Eigen::VectorXd v = random_vec(nv, 3.0, rng);
    const Eigen::VectorXd a = random_vec(nv, 10.0, rng);
    const Eigen::VectorXd tau = rnea(*model_, *data_, q, v, a);
    const Eigen::MatrixXd M = crba(*model_, *data_, q);
    const Eigen::VectorXd nle = nonlinear_effects(*model_, *data_, q, v);
    ASSERT_LE(rel_err(tau, M * a + nle), kTolExact) << "state " << s;
    ASSERT_LE(rel_err(rnea(*model_, *data_, q, v, Eigen::VectorXd::Zero(nv)), nle), kTolExact);
  }
}

TEST_P(Properties, JdotVMatchesFiniteDifferences) {
  // Central difference of x(t) = J(q(t)) v, q(t) = q (+) t v (exact for constant
  // v): truncation h^2/6 |x'''| <~ 1e-10 * 1e2 for |v| <= 2, round-off
  // eps |x| / h ~ 1e-11 with h = 1e-5. Tolerance 1e-6 (relative, floor 1) is
  // far above both, and far below any missing term (O(|v|^2) ~ 1).
  constexpr double h = 1e-5;
  constexpr double kTolFd = 1e-6;
  std::mt19937 rng(13);
  const int nv = model_->nv();
  Eigen::MatrixXd Jp(6, nv), Jm(6, nv);
  Eigen::VectorXd qp(model_->nq()), qm(model_->nq());
  Data data_fd(*model_);
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = random_q(*model_, rng);
    const Eigen::VectorXd v = random_vec(nv, 2.0, rng);
    forward_kinematics(*model_, *data_, q, v);
    integrate(*model_, q, v, h, qp);
    integrate(*model_, q, v, -h, qm);
    for (ReferenceFrame rf : {ReferenceFrame::kLocalWorldAligned, ReferenceFrame::kLocal}) {
      for (int f = 0; f < model_->num_frames(); ++f) {
        forward_kinematics(*model_, data_fd, qp);
        frame_jacobian(*model_, data_fd, f, ReferenceFrame::kLocalWorldAligned, Jp);
        forward_kinematics(*model_, data_fd, qm);
        frame_jacobian(*model_, data_fd, f, ReferenceFrame::kLocalWorldAligned, Jm);
        Vector6d fd = (Jp * v - Jm * v) / (2.0 * h);
        if (rf == ReferenceFrame::kLocal) {
          const Eigen::Matrix3d Rt = data_->X_WF[f].R.transpose();
          fd.head<3>() = Rt * fd.head<3>().eval();
          fd.tail<3>() = Rt * fd.tail<3>().eval();
        }
        const Vector6d ours = frame_jdot_v(*model_, *data_, f, rf);
        frame_jacobian(*model_, *data_, f, rf, Jp);
        ASSERT_LE(rel_err(frame_velocity(*model_, *data_, f, rf), Vector6d(Jp * v)), kTolExact);
        ASSERT_LE(rel_err(ours, fd), kTolFd) << model_->frames()[f].name << " state " << s;
      }
    }
  }
}

TEST_P(Properties, FrameJacobianMatchesFiniteDifferenceOfPoses) {
  // d/dt of the frame pose along q(t) = q (+) t v equals J v (this ties the
  // Jacobians, the v convention and integrate() together). Central difference,
  // h = 1e-6: truncation h^2/6 |x'''| ~ 1e-12 * 10, round-off eps |x| / h ~ 1e-10;
  // tolerance 1e-7.
  constexpr double h = 1e-6;
  std::mt19937 rng(16);
  const int nv = model_->nv();
  Eigen::MatrixXd J(6, nv);
  Eigen::VectorXd qp(model_->nq()), qm(model_->nq());
  Data dp(*model_), dm(*model_);
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = random_q(*model_, rng);
    const Eigen::VectorXd v = random_vec(nv, 2.0, rng);
    forward_kinematics(*model_, *data_, q);
    integrate(*model_, q, v, h, qp);
    integrate(*model_, q, v, -h, qm);
    forward_kinematics(*model_, dp, qp);
    forward_kinematics(*model_, dm, qm);
    for (int f = 0; f < model_->num_frames(); ++f) {
      frame_jacobian(*model_, *data_, f, ReferenceFrame::kLocalWorldAligned, J);
      Vector6d fd;
      fd.head<3>() = (dp.X_WF[f].p - dm.X_WF[f].p) / (2.0 * h);
      // World angular velocity from R(t+h) R(t-h)^T = exp([w]x 2h).
      const Eigen::AngleAxisd aa(Eigen::Matrix3d(dp.X_WF[f].R * dm.X_WF[f].R.transpose()));
      fd.tail<3>() = aa.axis() * aa.angle() / (2.0 * h);
      ASSERT_LE(rel_err(Vector6d(J * v), fd), 1e-7) << model_->frames()[f].name << " state " << s;
    }
  }
}

TEST_P(Properties, CentroidalMomentumMatchesSumOverBodies) {
  std::mt19937 rng(14);
  const int nv = model_->nv();
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = random_q(*model_, rng);
    const Eigen::VectorXd v = random_vec(nv, 3.0, rng);
    forward_kinematics(*model_, *data_, q, v);
    // Independent reference from body masses, CoMs and inertias.
    double m = 0.0;
    Eigen::Vector3d mc = Eigen::Vector3d::Zero();
    for (int b = 0; b < model_->num_bodies(); ++b) {
      const Body& body = model_->bodies()[b];
      m += body.mass;
      mc += body.mass * data_->X_WB[b].act_point(body.com_B);
    }
    const Eigen::Vector3d com = mc / m;
    Eigen::Vector3d p_lin = Eigen::Vector3d::Zero();
    Eigen::Vector3d k_ang = Eigen::Vector3d::Zero();
    Eigen::Matrix3d I_c = Eigen::Matrix3d::Zero();
    for (int b = 0; b < model_->num_bodies(); ++b) {
      const Body& body = model_->bodies()[b];
      const SE3& X = data_->X_WB[b];
      const Eigen::Vector3d c_i = X.act_point(body.com_B);
      const Motion& V = data_->V_WB[b];
      const Eigen::Vector3d v_ci = V.v + V.w.cross(c_i);
      const Eigen::Matrix3d I_i = X.R * body.I_com_B * X.R.transpose();
      p_lin += body.mass * v_ci;
      k_ang += (c_i - com).cross(body.mass * v_ci) + I_i * V.w;
      const Eigen::Vector3d r = c_i - com;
      I_c += I_i + body.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
    Vector6d h_ref;
    h_ref << p_lin, k_ang;
    centroidal_momentum(*model_, *data_, q, v);
    ASSERT_LE(rel_err(data_->h_g, h_ref), kTolExact) << "state " << s;
    ASSERT_LE(rel_err(Vector6d(data_->A_g * v), h_ref), kTolExact);
    ASSERT_LE(rel_err(data_->com_W, com), kTolExact);
    ASSERT_LE(rel_err(data_->vcom_W, p_lin / m), kTolExact);
    ASSERT_LE(rel_err(Eigen::Vector3d(data_->J_com * v), p_lin / m), kTolExact);
    ASSERT_LE(rel_err(Eigen::Matrix3d(data_->I_g.bottomRightCorner<3, 3>()), I_c), kTolExact);
    ASSERT_NEAR(data_->I_g(0, 0), m, 1e-12);
    center_of_mass(*model_, *data_, q, v);
    ASSERT_LE(rel_err(data_->vcom_W, p_lin / m), kTolExact);
  }
}

TEST_P(Properties, RobotSystemUpdateMatchesFreeFunctions) {
  std::mt19937 rng(15);
  RobotSystem robot(Model::from_urdf(GetParam().urdf, GetParam().base));
  const int nv = model_->nv();
  Eigen::MatrixXd J(6, nv);
  for (int s = 0; s < 20; ++s) {
    const Eigen::VectorXd q = random_q(*model_, rng);
    const Eigen::VectorXd v = random_vec(nv, 3.0, rng);
    robot.update(q, v);
    EXPECT_LE(rel_err(robot.mass_matrix(), crba(*model_, *data_, q)), 1e-12);
    EXPECT_LE(rel_err(robot.nonlinear_effects(), nonlinear_effects(*model_, *data_, q, v)), 1e-12);
    EXPECT_LE(rel_err(robot.gravity(), generalized_gravity(*model_, *data_, q)), 1e-12);
    centroidal_momentum(*model_, *data_, q, v);
    EXPECT_LE(rel_err(robot.centroidal_matrix(), data_->A_g), 1e-12);
    EXPECT_LE(rel_err(robot.centroidal_momentum(), data_->h_g), 1e-12);
    EXPECT_LE(rel_err(robot.com(), data_->com_W), 1e-12);
    EXPECT_LE(rel_err(robot.com_jacobian(), data_->J_com), 1e-12);
    forward_kinematics(*model_, *data_, q, v);
    for (int k = 0; k < robot.num_tracked(); ++k) {
      frame_jacobian(*model_, *data_, k, ReferenceFrame::kLocalWorldAligned, J);
      EXPECT_LE(rel_err(robot.frame_jacobian(k), J), 1e-12);
      EXPECT_LE(rel_err(robot.frame_jdot_v(k),
                        frame_jdot_v(*model_, *data_, k, ReferenceFrame::kLocalWorldAligned)),
                1e-12);
    }
  }
  EXPECT_THROW(robot.tracked_index("no_such_frame"), std::runtime_error);
}

INSTANTIATE_TEST_SUITE_P(Robots, Properties, ::testing::ValuesIn(robot_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace rpc::model::test
