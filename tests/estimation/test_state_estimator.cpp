// StateEstimator on the real URDFs with synthetic SENSORS: frames and STATE
// contents against rpc::model forward kinematics / CoM computed independently,
// rejection of NaN/Inf, wrong sizes and stale samples (never publishing them),
// and allocation-free updates in every mode.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "alloc_counter.hpp"
#include "rpc/estimation/state_estimator.hpp"
#include "estimator_msgs.hpp"
#include "rpc/model/centroidal.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/config/config.hpp"

namespace re = rpc::estimation;
namespace rm = rpc::model;

namespace {

const std::string kRoot = RPC_SOURCE_DIR;

re::EstimatorConfig config(const std::string& robot, re::EstimatorMode mode) {
  re::EstimatorConfig c = re::load_estimator_config(kRoot + "/config/estimator/" + robot + ".yaml");
  c.mode = mode;
  return c;
}

// A standing-like sample: bent knees (humanoid) or folded legs (quadruped), IMU
// orientation q_WI, feet loaded with `fz` [N] along the sole normal.
rpc::sensors_t sample(const re::StateEstimator& est, const Eigen::Quaterniond& q_WI, double fz,
                      int64_t seq) {
  rpc::sensors_t s{};
  const rm::Model& model = est.model();
  const auto nj = model.joints().size();
  s.utime = seq * 1000;
  s.seq = seq;
  s.num_joints = static_cast<int16_t>(nj);
  s.q.assign(nj, 0.0);
  s.qd.assign(nj, 0.0);
  s.tau.assign(nj, 0.0);
  for (std::size_t j = 0; j < nj; ++j) {
    const std::string& n = model.joints()[j].name;
    if (n.find("knee") != std::string::npos)
      s.q[j] = n.find("fl_") == 0 || n.find("h") == 0 || n.find("fr_") == 0 ? -1.6 : 0.35;
    if (n.find("hip_pitch") != std::string::npos || n.find("ankle_pitch") != std::string::npos)
      s.q[j] = -0.35;
    if (n.find("hip_flex") != std::string::npos) s.q[j] = 0.8;
    s.qd[j] = 0.01 * static_cast<double>(j % 5);
  }
  s.imu_quat[0] = q_WI.w();
  s.imu_quat[1] = q_WI.x();
  s.imu_quat[2] = q_WI.y();
  s.imu_quat[3] = q_WI.z();
  s.imu_gyro[0] = 0.1;
  s.imu_accel[2] = 9.81;
  s.num_feet = static_cast<int8_t>(est.num_feet());
  s.foot_wrench.assign(static_cast<std::size_t>(est.num_feet()),
                       std::vector<double>{0, 0, fz, 0, 0, 0});
  return s;
}

// Full model configuration with the STATE's base.
Eigen::VectorXd full_q(const rm::Model& model, const rpc::state_t& st) {
  Eigen::VectorXd q = rm::neutral_configuration(model);
  q.head<3>() << st.base_pos[0], st.base_pos[1], st.base_pos[2];
  q.segment<4>(3) << st.base_quat[0], st.base_quat[1], st.base_quat[2], st.base_quat[3];
  for (std::size_t j = 0; j < model.joints().size(); ++j) q[model.joints()[j].idx_q] = st.q[j];
  return q;
}

}  // namespace

TEST(StateEstimator, FirstSampleFramesAndComAgainstModel) {
  for (const auto mode : {re::EstimatorMode::kKf, re::EstimatorMode::kSimple}) {
    const re::EstimatorConfig cfg = config("humanoid", mode);
    re::StateEstimator est(cfg);
    rpc::state_t st{};
    rpc::test::init_state(est, st);
    const Eigen::Quaterniond q_WI(
        Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 0.1, 1.0).normalized()));
    const rpc::sensors_t s = sample(est, q_WI, 200.0, 1);
    ASSERT_EQ(rpc::test::update(est, s, st), re::UpdateResult::kPublished);
    EXPECT_EQ(st.seq, 1);
    EXPECT_EQ(st.utime, 1000);
    EXPECT_TRUE(st.foot_contact[0] && st.foot_contact[1]);
    const rm::Model& model = est.model();
    rm::Data data(model);
    const Eigen::VectorXd q = full_q(model, st);
    rm::forward_kinematics(model, data, q);
    // The IMU frame of the estimated base has the IMU's orientation.
    const Eigen::Matrix3d R_WI = data.X_WF[static_cast<std::size_t>(model.frame_index("imu"))].R;
    EXPECT_LT((R_WI - q_WI.toRotationMatrix()).norm(), 1e-9);
    // Initial height: the lower... both soles average at the ground.
    const double zl =
        data.X_WF[static_cast<std::size_t>(model.frame_index("l_foot_contact"))].p.z();
    const double zr =
        data.X_WF[static_cast<std::size_t>(model.frame_index("r_foot_contact"))].p.z();
    EXPECT_NEAR(0.5 * (zl + zr), 0.0, 1e-9);
    // CoM and DCM from the model at the estimated base (v = 0 at the first sample).
    Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv());
    v.segment<3>(3) = q_WI.toRotationMatrix().transpose() * (q_WI * Eigen::Vector3d(0.1, 0, 0));
    for (std::size_t j = 0; j < model.joints().size(); ++j) v[model.joints()[j].idx_v] = st.qd[j];
    rm::center_of_mass(model, data, q, v);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(st.com_pos[k], data.com_W[k], 1e-9);
      EXPECT_NEAR(st.com_vel[k], data.vcom_W[k], 1e-9);
      EXPECT_NEAR(st.dcm[k],
                  st.com_pos[k] + st.com_vel[k] / std::sqrt(9.81 / cfg.com_height_nominal), 1e-12);
    }
    const Eigen::Vector3d w_W = q_WI * Eigen::Vector3d(0.1, 0, 0);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(st.base_ang_vel[k], w_W[k], 1e-12);
    EXPECT_EQ(st.estimator,
              mode == re::EstimatorMode::kKf ? +rpc::state_t::EST_KF : +rpc::state_t::EST_SIMPLE);
  }
}

TEST(StateEstimator, QuadrupedPointFeetStartAtSphereRadius) {
  re::StateEstimator est(config("quadruped", re::EstimatorMode::kKf));
  rpc::state_t st{};
  rpc::test::init_state(est, st);
  ASSERT_EQ(rpc::test::update(est, sample(est, Eigen::Quaterniond::Identity(), 30.0, 1), st),
            re::UpdateResult::kPublished);
  rm::Data data(est.model());
  rm::forward_kinematics(est.model(), data, full_q(est.model(), st));
  double z = 0.0;
  for (const char* f : {"fl_foot", "fr_foot", "hl_foot", "hr_foot"}) {
    z += data.X_WF[static_cast<std::size_t>(est.model().frame_index(f))].p.z() / 4;
  }
  EXPECT_NEAR(z, 0.02, 1e-9);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(st.foot_contact[static_cast<std::size_t>(i)]);
}

TEST(StateEstimator, RejectsNanStaleAndMisSizedSamplesWithoutPublishing) {
  re::StateEstimator est(config("humanoid", re::EstimatorMode::kKf));
  rpc::state_t st{};
  rpc::test::init_state(est, st);
  const Eigen::Quaterniond qi = Eigen::Quaterniond::Identity();
  ASSERT_EQ(rpc::test::update(est, sample(est, qi, 200.0, 10), st), re::UpdateResult::kPublished);
  const rpc::state_t before = st;
  auto expect_rejected = [&](const rpc::sensors_t& s, int64_t count, const char* what) {
    EXPECT_EQ(rpc::test::update(est, s, st), re::UpdateResult::kRejected) << what;
    EXPECT_EQ(est.rejected(), count) << what;
    EXPECT_EQ(st.seq, before.seq) << what << ": STATE must be untouched";
    EXPECT_EQ(st.base_pos[2], before.base_pos[2]) << what;
  };
  rpc::sensors_t s = sample(est, qi, 200.0, 11);
  s.q[3] = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(s, 1, "NaN joint");
  s = sample(est, qi, 200.0, 11);
  s.imu_accel[1] = std::numeric_limits<double>::infinity();
  expect_rejected(s, 2, "Inf accel");
  s = sample(est, qi, 200.0, 11);
  s.foot_wrench[1][2] = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(s, 3, "NaN wrench");
  s = sample(est, qi, 200.0, 11);
  s.imu_quat[0] = s.imu_quat[1] = s.imu_quat[2] = s.imu_quat[3] = 0.0;
  expect_rejected(s, 4, "zero quaternion");
  expect_rejected(sample(est, qi, 200.0, 9), 5, "seq going backwards");
  s = sample(est, qi, 200.0, 10);
  s.utime += 1;
  expect_rejected(s, 6, "seq duplicated with another utime");
  s = sample(est, qi, 200.0, 11);
  s.utime = 10000;
  expect_rejected(s, 7, "utime not increasing");
  s = sample(est, qi, 200.0, 11);
  s.q.pop_back();
  expect_rejected(s, 8, "wrong joint count");
  // The exact same tick again is a repeat (lockstep re-send): not counted, not re-run.
  EXPECT_EQ(rpc::test::update(est, sample(est, qi, 200.0, 10), st), re::UpdateResult::kRepeat);
  EXPECT_EQ(est.rejected(), 8);
  // A good sample continues, and STATE reports the count.
  ASSERT_EQ(rpc::test::update(est, sample(est, qi, 200.0, 11), st), re::UpdateResult::kPublished);
  EXPECT_EQ(st.seq, 11);
  EXPECT_EQ(st.rejected_inputs, 8);
  EXPECT_TRUE(std::isfinite(st.base_pos[0]) && std::isfinite(st.base_lin_vel[0]));
}

TEST(StateEstimator, CheaterPassesGroundTruthAndComputesCom) {
  re::StateEstimator est(config("humanoid", re::EstimatorMode::kCheater));
  rpc::state_t st{};
  rpc::test::init_state(est, st);
  const rpc::sensors_t s = sample(est, Eigen::Quaterniond::Identity(), 200.0, 5);
  rpc::ground_truth_t gt{};
  gt.seq = 5;
  gt.utime = s.utime;
  const Eigen::Quaterniond qt(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()));
  const double pos[3] = {0.3, -0.2, 0.85}, vel[3] = {0.1, 0.2, -0.05}, w[3] = {0.0, 0.1, 0.3};
  for (int k = 0; k < 3; ++k) {
    gt.base_pos[k] = pos[k];
    gt.base_lin_vel[k] = vel[k];
    gt.base_ang_vel[k] = w[k];
  }
  gt.base_quat[0] = qt.w();
  gt.base_quat[1] = qt.x();
  gt.base_quat[2] = qt.y();
  gt.base_quat[3] = qt.z();
  gt.num_feet = 2;
  gt.foot_contact = {true, false};
  gt.foot_force_world.assign(2, std::vector<double>(3, 0.0));
  ASSERT_EQ(rpc::test::update_cheater(est, s, gt, st), re::UpdateResult::kPublished);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(st.base_pos[k], pos[k]);
    EXPECT_EQ(st.base_lin_vel[k], vel[k]);
    EXPECT_EQ(st.base_ang_vel[k], w[k]);
  }
  EXPECT_TRUE(st.foot_contact[0]);
  EXPECT_FALSE(st.foot_contact[1]);
  EXPECT_EQ(st.estimator, +rpc::state_t::EST_CHEATER);
  rm::Data data(est.model());
  rm::center_of_mass(est.model(), data, full_q(est.model(), st));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(st.com_pos[k], data.com_W[k], 1e-9);
  gt.seq = 6;  // mismatched pair
  EXPECT_EQ(rpc::test::update_cheater(est, sample(est, Eigen::Quaterniond::Identity(), 200.0, 7), gt, st),
            re::UpdateResult::kRejected);
}

TEST(StateEstimator, UpdateDoesNotAllocateInAnyMode) {
  for (const auto mode :
       {re::EstimatorMode::kKf, re::EstimatorMode::kSimple, re::EstimatorMode::kCheater}) {
    re::StateEstimator est(config("humanoid", mode));
    rpc::state_t st{};
    rpc::test::init_state(est, st);
    std::vector<rpc::sensors_t> in;
    for (int k = 1; k <= 20; ++k)
      in.push_back(sample(est, Eigen::Quaterniond::Identity(), k < 10 ? 200.0 : 10.0, k));
    rpc::ground_truth_t gt{};
    gt.num_feet = 2;
    gt.foot_contact = {true, true};
    gt.foot_force_world.assign(2, std::vector<double>(3, 0.0));
    gt.base_quat[0] = 1.0;
    auto run = [&](const rpc::sensors_t& s) {
      gt.seq = s.seq;
      return mode == re::EstimatorMode::kCheater ? rpc::test::update_cheater(est, s, gt, st)
                                                 : rpc::test::update(est, s, st);
    };
    ASSERT_EQ(run(in[0]), re::UpdateResult::kPublished);  // initialisation tick outside the guard
    rpc::test::AllocGuard g;
    for (std::size_t k = 1; k < in.size(); ++k) run(in[k]);  // includes a lift-off at k = 10
    run(in[3]);                                              // a stale one
    EXPECT_EQ(g.count(), 0u) << to_string(mode);
    EXPECT_EQ(st.seq, 20);
  }
}

// A URDF copy whose IMU is mounted rotated (rpy 0.1 0.2 0.3): R_WB = R_WI R_BI^T.
TEST(StateEstimator, RotatedImuMountIsComposedWithTheImuQuaternion) {
  std::ifstream in(kRoot + "/config/robots/humanoid/humanoid.urdf");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string urdf = ss.str();
  const std::string from = "<child link=\"imu\"/>\n    <origin xyz=\"0 0 0.03\" rpy=\"0 0 0\"/>";
  const auto pos = urdf.find(from);
  ASSERT_NE(pos, std::string::npos) << "humanoid.urdf IMU joint changed; update this test";
  urdf.replace(pos, from.size(),
               "<child link=\"imu\"/>\n    <origin xyz=\"0 0 0.03\" rpy=\"0.1 0.2 0.3\"/>");
  const std::string path =
      testing::TempDir() + "/humanoid_rotated_imu_" + std::to_string(::getpid()) + ".urdf";
  std::ofstream(path) << urdf;
  re::EstimatorConfig cfg = config("humanoid", re::EstimatorMode::kKf);
  cfg.urdf = path;
  cfg.model.reset();  // load this URDF, not the robot file's
  re::StateEstimator est(cfg);
  rpc::state_t st{};
  rpc::test::init_state(est, st);
  const Eigen::Quaterniond q_WI(
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, -0.3, 0.5).normalized()));
  ASSERT_EQ(rpc::test::update(est, sample(est, q_WI, 200.0, 1), st), re::UpdateResult::kPublished);
  rm::Data data(est.model());
  rm::forward_kinematics(est.model(), data, full_q(est.model(), st));
  const Eigen::Matrix3d R_WI =
      data.X_WF[static_cast<std::size_t>(est.model().frame_index("imu"))].R;
  EXPECT_LT((R_WI - q_WI.toRotationMatrix()).norm(), 1e-9);
  const Eigen::Quaterniond q_WB(st.base_quat[0], st.base_quat[1], st.base_quat[2], st.base_quat[3]);
  EXPECT_GT(q_WB.angularDistance(q_WI), 0.1) << "the mount rotation must matter";
  // Gyro in the IMU frame -> world angular velocity.
  const Eigen::Vector3d w_W = q_WI * Eigen::Vector3d(0.1, 0, 0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(st.base_ang_vel[k], w_W[k], 1e-12);
  std::remove(path.c_str());
}

TEST(StateEstimator, UnknownFramesAreConfigErrorsNamingTheKey) {
  re::EstimatorConfig cfg = config("humanoid", re::EstimatorMode::kKf);
  cfg.file = "humanoid.yaml";
  cfg.foot_frames = {"l_foot_contact", "r_foot_sole"};
  try {
    re::StateEstimator est(cfg);
    FAIL() << "unknown foot frame accepted";
  } catch (const rpc::config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("humanoid.yaml: foot_frames: "), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("r_foot_sole"), std::string::npos) << e.what();
  }
  cfg = config("humanoid", re::EstimatorMode::kKf);
  cfg.file = "humanoid.yaml";
  cfg.imu_frame = "imu_typo";
  EXPECT_THROW(re::StateEstimator{cfg}, rpc::config::ConfigError);
}
