// Contact cones: wrenches from the defining construction are inside, specific
// violations are outside.
//
// Oracle for the surface cone (Caron et al. 2015): the contact wrench cone of a
// rectangle is exactly the set of wrenches produced by forces at its 4 corners,
// each inside the friction pyramid |f_x|, |f_y| <= mu f_z. So every such sum must
// satisfy U w >= lower (up to round-off 1e-9), and boundary cases (max yaw torque,
// CoP at the edge) must be tight.
#include <gtest/gtest.h>

#include <random>

#include "wbc_fixtures.hpp"

namespace rpc::wbc {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

class ContactCones : public ::testing::Test {
 protected:
  void SetUp() override {
    rs_ = test::load_robot("humanoid", true);
    q_ = test::humanoid_standing_q(*rs_);
    // Rotate the left sole (ankle roll + hip yaw) so that world and sole axes differ.
    test::set_joint(*rs_, q_, "l_ankle_roll", 0.3);
    test::set_joint(*rs_, q_, "l_hip_yaw", 0.4);
    rs_->update(q_, Eigen::VectorXd::Zero(rs_->nv()));
  }
  /// Wrench [f; tau] about the sole origin, sole axes, from corner forces.
  Vec6 corner_wrench(const SurfaceContact& c, const Eigen::Matrix<double, 3, 4>& f) const {
    Vec6 w = Vec6::Zero();
    const double X = c.half_length(), Y = c.half_width();
    const double px[4] = {X, X, -X, -X}, py[4] = {Y, -Y, Y, -Y};
    for (int i = 0; i < 4; ++i) {
      w.head<3>() += f.col(i);
      w.tail<3>() += Eigen::Vector3d(px[i], py[i], 0.0).cross(f.col(i));
    }
    return w;
  }
  /// Sole-frame wrench -> world-aligned wrench at the sole origin.
  Vec6 to_world(const SurfaceContact& c, const Vec6& w_S) const {
    const Eigen::Matrix3d R = rs_->frame_pose(c.tracked_frame()).R;
    Vec6 w;
    w << R * w_S.head<3>(), R * w_S.tail<3>();
    return w;
  }
  double min_margin(const Contact& c, const Eigen::VectorXd& F) const {
    return (c.cone_matrix() * F - c.cone_lower()).minCoeff();
  }

  std::unique_ptr<rpc::model::RobotSystem> rs_;
  Eigen::VectorXd q_;
};

TEST_F(ContactCones, SurfaceConeContainsCornerForceWrenches) {
  SurfaceContact c(*rs_, "l_foot", "l_foot_contact", 0.6, 0.08, 0.04, 1000.0);
  c.update(*rs_);
  ASSERT_EQ(c.cone_matrix().rows(), SurfaceContact::kRows);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::Matrix<double, 3, 4> f;
    for (int i = 0; i < 4; ++i) {
      const double fz = 100.0 * pos(gen);
      f.col(i) << 0.6 * fz * u(gen), 0.6 * fz * u(gen), fz;
    }
    const Vec6 w = to_world(c, corner_wrench(c, f));
    ASSERT_GE(min_margin(c, w), -1e-9 * (1.0 + w.norm())) << "trial " << trial;
  }
}

TEST_F(ContactCones, SurfaceConeBoundaryIsTight) {
  const double mu = 0.6, X = 0.08, Y = 0.04;
  SurfaceContact c(*rs_, "l_foot", "l_foot_contact", mu, X, Y, 1000.0);
  c.update(*rs_);
  // Maximal yaw torque: corner forces tangent to the rectangle's "rotation".
  Eigen::Matrix<double, 3, 4> f;
  const double px[4] = {X, X, -X, -X}, py[4] = {Y, -Y, Y, -Y};
  for (int i = 0; i < 4; ++i) {
    const double sx = px[i] > 0 ? 1.0 : -1.0, sy = py[i] > 0 ? 1.0 : -1.0;
    f.col(i) << -mu * 50.0 * sy, mu * 50.0 * sx, 50.0;
  }
  const Vec6 w_S = corner_wrench(c, f);
  EXPECT_NEAR(w_S(5), mu * (X + Y) * 200.0, 1e-9);
  EXPECT_NEAR(min_margin(c, to_world(c, w_S)), 0.0, 1e-9);
  Vec6 more = w_S;
  more(5) *= 1.01;  // a bit more yaw torque: outside
  EXPECT_LT(min_margin(c, to_world(c, more)), -1e-3);
}

TEST_F(ContactCones, SurfaceConeRejectsViolations) {
  const double mu = 0.6, X = 0.08, Y = 0.04, fz = 200.0;
  SurfaceContact c(*rs_, "l_foot", "l_foot_contact", mu, X, Y, 500.0);
  c.update(*rs_);
  auto wrench = [&](double fx, double fy, double fzz, double tx, double ty, double tz) {
    Vec6 w;
    w << fx, fy, fzz, tx, ty, tz;
    return to_world(c, w);
  };
  EXPECT_GE(min_margin(c, wrench(10, -20, fz, 2, -3, 1)), 0.0);            // well inside
  EXPECT_LT(min_margin(c, wrench(0, 0, fz, 0, -1.05 * X * fz, 0)), 0.0);   // CoP x = 1.05 X
  EXPECT_LT(min_margin(c, wrench(0, 0, fz, 1.05 * Y * fz, 0, 0)), 0.0);    // CoP y = 1.05 Y
  EXPECT_LT(min_margin(c, wrench(1.05 * mu * fz, 0, fz, 0, 0, 0)), 0.0);   // slipping in x
  EXPECT_LT(min_margin(c, wrench(0, -1.05 * mu * fz, fz, 0, 0, 0)), 0.0);  // slipping in y
  EXPECT_LT(min_margin(c, wrench(0, 0, -1.0, 0, 0, 0)), 0.0);              // pulling
  EXPECT_LT(min_margin(c, wrench(0, 0, 501.0, 0, 0, 0)), 0.0);             // above max_fz
  EXPECT_LT(min_margin(c, wrench(0, 0, fz, 0, 0, -1.05 * mu * (X + Y) * fz)), 0.0);  // yaw
  c.set_max_normal_force(100.0);
  c.update(*rs_);
  EXPECT_LT(min_margin(c, wrench(0, 0, fz, 0, 0, 0)), 0.0);  // ramped-down max normal force
}

TEST_F(ContactCones, PointCone) {
  PointContact c(*rs_, "pt", "l_foot_contact", 0.5, 300.0);
  c.update(*rs_);
  ASSERT_EQ(c.dim(), 3);
  EXPECT_TRUE(c.jacobian().isApprox(rs_->frame_jacobian(c.tracked_frame()).topRows<3>()));
  auto margin = [&](double fx, double fy, double fz) {
    return min_margin(c, Eigen::Vector3d(fx, fy, fz));
  };
  EXPECT_GE(margin(20, -30, 100), 0.0);
  EXPECT_NEAR(margin(50, 0, 100), 0.0, 1e-12);  // on the pyramid face
  EXPECT_LT(margin(51, 0, 100), 0.0);
  EXPECT_LT(margin(0, -51, 100), 0.0);
  EXPECT_LT(margin(0, 0, -1), 0.0);
  EXPECT_LT(margin(0, 0, 301), 0.0);
  // Tilted surface: the normal is z of R_WC.
  const Eigen::Matrix3d R_WC = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()).toRotationMatrix();
  c.set_surface_rotation(R_WC);
  c.update(*rs_);
  EXPECT_GE(min_margin(c, R_WC * Eigen::Vector3d(10, 10, 100)), 0.0);
  EXPECT_LT(min_margin(c, R_WC * Eigen::Vector3d(0, 60, 100)), 0.0);
}

}  // namespace
}  // namespace rpc::wbc
