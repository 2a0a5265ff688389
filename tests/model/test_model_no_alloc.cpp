// Proves that no rpc::model algorithm allocates once Data is built: every
// algorithm (and RobotSystem::update) runs inside an AllocGuard and the count
// of malloc/new calls must be zero.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "model_test_utils.hpp"
#include "rpc/model/centroidal.hpp"
#include "rpc/model/dynamics.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/robot_system.hpp"

namespace rpc::model::test {
namespace {

class NoAlloc : public ::testing::TestWithParam<RobotCase> {};

TEST_P(NoAlloc, AlgorithmsDoNotAllocateAfterDataIsBuilt) {
  const Model model = Model::from_urdf(GetParam().urdf, GetParam().base);
  Data data(model);
  RobotSystem robot(Model::from_urdf(GetParam().urdf, GetParam().base));
  std::mt19937 rng(21);
  const Eigen::VectorXd q = random_q(model, rng);
  const Eigen::VectorXd v = random_vec(model.nv(), 2.0, rng);
  const Eigen::VectorXd a = random_vec(model.nv(), 2.0, rng);
  Eigen::VectorXd q_next(model.nq());
  Eigen::MatrixXd J(6, model.nv());
  Vector6d sink = Vector6d::Zero();
  std::size_t count = 0;
  {
    rpc::test::AllocGuard guard;
    forward_kinematics(model, data, q);
    forward_kinematics(model, data, q, v);
    for (int f = 0; f < model.num_frames(); ++f) {
      frame_jacobian(model, data, f, ReferenceFrame::kLocalWorldAligned, J);
      frame_jacobian(model, data, f, ReferenceFrame::kLocal, J);
      sink += frame_jdot_v(model, data, f, ReferenceFrame::kLocal);
      sink += frame_velocity(model, data, f, ReferenceFrame::kLocalWorldAligned);
    }
    crba(model, data, q);
    rnea(model, data, q, v, a);
    nonlinear_effects(model, data, q, v);
    generalized_gravity(model, data, q);
    center_of_mass(model, data, q);
    center_of_mass(model, data, q, v);
    jacobian_center_of_mass(model, data, q);
    centroidal_momentum(model, data, q, v);
    compute_all_terms(model, data, q, v);
    integrate(model, q, v, 1e-3, q_next);
    robot.update(q, v);
    count = guard.count();
  }
  EXPECT_EQ(count, 0u);
  EXPECT_TRUE(sink.allFinite());
}

TEST(NoAllocGuard, SeesAnEigenAllocation) {
  // The guard must be able to fail in this binary: a dynamic Eigen temporary.
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(50);
  std::size_t count = 0;
  {
    rpc::test::AllocGuard guard;
    const Eigen::VectorXd y = 2.0 * x;
    count = guard.count();
    EXPECT_EQ(y.size(), 50);
  }
  EXPECT_GT(count, 0u);
}

INSTANTIATE_TEST_SUITE_P(Robots, NoAlloc, ::testing::ValuesIn(robot_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace rpc::model::test
