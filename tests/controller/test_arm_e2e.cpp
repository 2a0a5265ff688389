// Issue 5 end to end, in MuJoCo and ODE: the arm's end effector reaches five poses commanded over
// TELEOP within 5 mm / 2 degrees (pose from our kinematics on the logged joint
// positions of SENSORS: a fixed base makes FK exact).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "../common/launch_log.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/model.hpp"
#include "rpc/config/config.hpp"

namespace {

void check_five_poses(const std::string& launch, int salt, rpc::test::LaunchMode mode) {
  const std::string dir = std::string(RPC_SOURCE_DIR) + "/tests/controller/launch";
  const auto r = rpc::test::run_launch(dir, launch, salt, 300.0, mode);
  ASSERT_TRUE(r.exited_ok()) << launch;
  // Targets from the scenario script (the log may miss a one-off message).
  const auto script = rpc::config::Config::load(std::string(RPC_SOURCE_DIR) + "/tests/controller/scripts/arm_5_poses.yaml");
  const auto events = script.list("events");
  ASSERT_EQ(events.size(), 5u);
  const auto model = rpc::model::Model::from_urdf(std::string(RPC_SOURCE_DIR) + "/config/robots/arm/arm.urdf",
                                                  rpc::model::BaseType::kFixed);
  rpc::model::Data data(model);
  const int ee = model.frame_index("ee");
  // The scenario sends target i at t = 1 + 3 i; check just before the next one.
  for (int i = 0; i < 5; ++i) {
    const double t_check = 1.0 + 3.0 * i + 2.9;
    const rpc::sensors_t* s = nullptr;
    for (const auto& m : r.sensors) {
      if (rpc::test::seconds(m.utime) >= t_check) {
        s = &m;
        break;
      }
    }
    ASSERT_NE(s, nullptr) << "no SENSORS at t = " << t_check;
    Eigen::VectorXd q(model.nq());
    for (int j = 0; j < model.nq(); ++j) q[j] = s->q[static_cast<std::size_t>(j)];
    rpc::model::forward_kinematics(model, data, q);
    const auto& X = data.X_WF[static_cast<std::size_t>(ee)];
    const auto tel = events[static_cast<std::size_t>(i)].child("teleop");
    const Eigen::Vector3d p_t = tel.get_eigen("pos", 3);
    const Eigen::Vector4d qv = tel.get_eigen("quat", 4);
    const Eigen::Quaterniond q_t(qv[0], qv[1], qv[2], qv[3]);
    const double pos_err = (X.p - p_t).norm();
    const double ang_err = Eigen::AngleAxisd(Eigen::Quaterniond(X.R) * q_t.normalized().conjugate()).angle();
    EXPECT_LT(pos_err, 0.005) << launch << " pose " << i;
    EXPECT_LT(ang_err, 2.0 * M_PI / 180.0) << launch << " pose " << i;
    std::printf("%s pose %d: position error %.2f mm, orientation error %.3f deg\n", launch.c_str(), i, pos_err * 1e3,
                ang_err * 180.0 / M_PI);
  }
}

class ArmE2E : public ::testing::TestWithParam<rpc::test::LaunchMode> {};

}  // namespace

TEST_P(ArmE2E, ReachesFiveCommandedPosesMujoco) { check_five_poses("arm_mujoco_ihwbc", 48, GetParam()); }
TEST_P(ArmE2E, ReachesFiveCommandedPosesOde) { check_five_poses("arm_ode_ihwbc", 49, GetParam()); }

INSTANTIATE_TEST_SUITE_P(Modes, ArmE2E, rpc::test::kBothModes, rpc::test::mode_name);
