// Oracle tests: rpc::model against MuJoCo 2.2.2 on the same URDF, at 200
// seeded random states per robot: mass matrix (mj_fullM), bias forces
// (qfrc_bias), body and frame poses (xpos/xmat), frame Jacobians (mj_jac), CoM
// (subtree_com), CoM Jacobian (mj_jacSubtreeCom) and integrate (mj_integratePos). Bound: relative
// error
// ||ours - mujoco|| / max(1, ||mujoco||) <= 1e-9 (both are double precision
// O(n) recursions; 1e-9 leaves ~6 orders for accumulated round-off).
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "model_test_utils.hpp"
#include "rpc/model/centroidal.hpp"
#include "rpc/model/dynamics.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/sim/mujoco_model.hpp"

namespace rpc::model::test {
namespace {

constexpr double kTol = 1e-9;
constexpr int kStates = 200;

class VsMujoco : public ::testing::TestWithParam<RobotCase> {
 protected:
  void SetUp() override {
    const RobotCase& rc = GetParam();
    sim::MujocoModelOptions opt;
    opt.floating_base = rc.base == BaseType::kFloating;
    opt.fuse_static_bodies = false;  // keep frame links as bodies, to compare frames
    m_ = sim::load_mujoco_model(rc.urdf, opt);
    d_.reset(mj_makeData(m_.get()));
    const Model parsed = Model::from_urdf(rc.urdf, rc.base);
    model_ = std::make_unique<Model>(parsed.with_gravity(
        Eigen::Vector3d(m_->opt.gravity[0], m_->opt.gravity[1], m_->opt.gravity[2])));
    data_ = std::make_unique<Data>(*model_);
    map_ = std::make_unique<sim::MujocoIndexMap>(*model_, m_.get());
    ASSERT_EQ(m_->nv, model_->nv());
    ASSERT_EQ(m_->nq, model_->nq());
  }

  /// MuJoCo state for rpc (q, v) and a full mj_forward.
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    map_->to_mujoco(q, v, d_->qpos, d_->qvel);
    mj_forward(m_.get(), d_.get());
  }

  /// MuJoCo row-major 3 x nv block -> rpc column order.
  Eigen::MatrixXd from_mj_rows(const std::vector<mjtNum>& jac) const {
    const int nv = model_->nv();
    Eigen::MatrixXd out(3, nv);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < nv; ++c) out(r, c) = jac[r * nv + map_->v_to_dof[c]];
    return out;
  }

  Eigen::Matrix3d mj_rot(int body) const {
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = d_->xmat[9 * body + 3 * r + c];
    return R;
  }
  Eigen::Vector3d mj_pos(int body) const {
    return Eigen::Vector3d(d_->xpos[3 * body], d_->xpos[3 * body + 1], d_->xpos[3 * body + 2]);
  }

  sim::MjModelPtr m_;
  sim::MjDataPtr d_;
  std::unique_ptr<Model> model_;
  std::unique_ptr<Data> data_;
  std::unique_ptr<sim::MujocoIndexMap> map_;
};

TEST_P(VsMujoco, MassMatrixMatchesFullM) {
  std::mt19937 rng(1);
  const int nv = model_->nv();
  std::vector<mjtNum> dense(nv * nv);
  double worst = 0.0;
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = random_q(*model_, rng);
    set_state(q, Eigen::VectorXd::Zero(nv));
    mj_fullM(m_.get(), dense.data(), d_->qM);
    Eigen::MatrixXd M_mj(nv, nv);
    for (int i = 0; i < nv; ++i)
      for (int j = 0; j < nv; ++j) M_mj(i, j) = dense[map_->v_to_dof[i] * nv + map_->v_to_dof[j]];
    const Eigen::MatrixXd& M = crba(*model_, *data_, q);
    worst = std::max(worst, rel_err(M, M_mj));
  }
  EXPECT_LE(worst, kTol) << GetParam().name;
  std::printf("[%s] worst relative error %.3g\n", GetParam().name.c_str(), worst);
}

TEST_P(VsMujoco, BiasForcesMatchQfrcBias) {
  std::mt19937 rng(2);
  const int nv = model_->nv();
  double worst = 0.0;
  double worst_g = 0.0;
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = random_q(*model_, rng);
    const Eigen::VectorXd v = random_vec(nv, 3.0, rng);
    set_state(q, v);
    Eigen::VectorXd bias_mj(nv);
    for (int i = 0; i < nv; ++i) bias_mj[i] = d_->qfrc_bias[map_->v_to_dof[i]];
    worst = std::max(worst, rel_err(nonlinear_effects(*model_, *data_, q, v), bias_mj));
    set_state(q, Eigen::VectorXd::Zero(nv));
    for (int i = 0; i < nv; ++i) bias_mj[i] = d_->qfrc_bias[map_->v_to_dof[i]];
    worst_g = std::max(worst_g, rel_err(generalized_gravity(*model_, *data_, q), bias_mj));
  }
  EXPECT_LE(worst, kTol) << GetParam().name;
  std::printf("[%s] worst relative error %.3g\n", GetParam().name.c_str(), worst);
  EXPECT_LE(worst_g, kTol) << GetParam().name;
  std::printf("[%s] worst relative error gravity %.3g\n", GetParam().name.c_str(), worst_g);
}

TEST_P(VsMujoco, BodyAndFramePosesMatch) {
  std::mt19937 rng(3);
  double worst = 0.0;
  int frames_checked = 0;
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = random_q(*model_, rng);
    set_state(q, Eigen::VectorXd::Zero(model_->nv()));
    forward_kinematics(*model_, *data_, q);
    for (int b = 0; b < model_->num_bodies(); ++b) {
      const int id = map_->body_id[b];
      worst = std::max(worst, rel_err(data_->X_WB[b].p, mj_pos(id)));
      worst = std::max(worst, rel_err(data_->X_WB[b].R, mj_rot(id)));
    }
    for (int f = 0; f < model_->num_frames(); ++f) {
      const int id = map_->frame_body_id[f];
      ASSERT_GE(id, 0) << "frame " << model_->frames()[f].name << " missing in MuJoCo";
      worst = std::max(worst, rel_err(data_->X_WF[f].p, mj_pos(id)));
      worst = std::max(worst, rel_err(data_->X_WF[f].R, mj_rot(id)));
      ++frames_checked;
    }
  }
  EXPECT_EQ(frames_checked, kStates * model_->num_frames());
  EXPECT_LE(worst, kTol) << GetParam().name;
  std::printf("[%s] worst relative error %.3g\n", GetParam().name.c_str(), worst);
}

TEST_P(VsMujoco, FrameJacobiansMatchMjJac) {
  std::mt19937 rng(4);
  const int nv = model_->nv();
  std::vector<mjtNum> jacp(3 * nv), jacr(3 * nv);
  Eigen::MatrixXd J(6, nv), J_local(6, nv);
  double worst = 0.0;
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = random_q(*model_, rng);
    set_state(q, Eigen::VectorXd::Zero(nv));
    forward_kinematics(*model_, *data_, q);
    for (int f = 0; f < model_->num_frames(); ++f) {
      const int id = map_->frame_body_id[f];
      mj_jac(m_.get(), d_.get(), jacp.data(), jacr.data(), d_->xpos + 3 * id, id);
      frame_jacobian(*model_, *data_, f, ReferenceFrame::kLocalWorldAligned, J);
      worst = std::max(worst, rel_err(J.topRows<3>(), from_mj_rows(jacp)));
      worst = std::max(worst, rel_err(J.bottomRows<3>(), from_mj_rows(jacr)));
      // Local Jacobian = R_WF^T (MuJoCo world-aligned Jacobian), R_WF from MuJoCo.
      frame_jacobian(*model_, *data_, f, ReferenceFrame::kLocal, J_local);
      const Eigen::Matrix3d Rt = mj_rot(id).transpose();
      worst = std::max(worst, rel_err(J_local.topRows<3>(), Rt * from_mj_rows(jacp)));
      worst = std::max(worst, rel_err(J_local.bottomRows<3>(), Rt * from_mj_rows(jacr)));
    }
  }
  EXPECT_LE(worst, kTol) << GetParam().name;
  std::printf("[%s] worst relative error %.3g\n", GetParam().name.c_str(), worst);
}

TEST_P(VsMujoco, CenterOfMassAndJacobianMatchSubtreeCom) {
  std::mt19937 rng(5);
  const int nv = model_->nv();
  std::vector<mjtNum> jacp(3 * nv);
  double worst = 0.0;
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = random_q(*model_, rng);
    set_state(q, Eigen::VectorXd::Zero(nv));
    const int root = map_->body_id[0];
    const Eigen::Vector3d com_mj(d_->subtree_com[3 * root], d_->subtree_com[3 * root + 1],
                                 d_->subtree_com[3 * root + 2]);
    worst = std::max(worst, rel_err(center_of_mass(*model_, *data_, q), com_mj));
    mj_jacSubtreeCom(m_.get(), d_.get(), jacp.data(), root);
    worst =
        std::max(worst, rel_err(jacobian_center_of_mass(*model_, *data_, q), from_mj_rows(jacp)));
    worst = std::max(worst, rel_err(data_->com_W, com_mj));
    // 1e-9: MuJoCo carries 1e-12 kg on each massless moving link (mujoco_model.hpp).
    EXPECT_NEAR(data_->mass, m_->body_subtreemass[root], 1e-9 * data_->mass);
  }
  EXPECT_LE(worst, kTol) << GetParam().name;
  std::printf("[%s] worst relative error %.3g\n", GetParam().name.c_str(), worst);
}

TEST_P(VsMujoco, IntegrateMatchesMjIntegratePos) {
  // Same exponential map for the free joint (MuJoCo integrates qvel's angular
  // part in the body frame, like ours).
  std::mt19937 rng(6);
  const int nv = model_->nv();
  Eigen::VectorXd q_next(model_->nq());
  std::vector<mjtNum> qvel(nv, 0.0);
  double worst = 0.0;
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = random_q(*model_, rng);
    const Eigen::VectorXd v = random_vec(nv, 3.0, rng);
    map_->to_mujoco(q, v, d_->qpos, qvel.data());
    mj_integratePos(m_.get(), d_->qpos, qvel.data(), 0.01);
    integrate(*model_, q, v, 0.01, q_next);
    Eigen::VectorXd q_mj = Eigen::VectorXd::Zero(model_->nq());
    if (model_->floating_base()) {
      for (int k = 0; k < 7; ++k) q_mj[k] = d_->qpos[map_->free_qposadr + k];
      if (q_mj.segment<4>(3).dot(q_next.segment<4>(3)) < 0) q_mj.segment<4>(3) *= -1.0;
    }
    for (std::size_t j = 0; j < map_->joint_qposadr.size(); ++j) {
      q_mj[map_->joint_idx_q[j]] = d_->qpos[map_->joint_qposadr[j]];
    }
    worst = std::max(worst, rel_err(q_next, q_mj));
  }
  EXPECT_LE(worst, kTol) << GetParam().name;
  std::printf("[%s] integrate worst relative error %.3g\n", GetParam().name.c_str(), worst);
}

INSTANTIATE_TEST_SUITE_P(Robots, VsMujoco, ::testing::ValuesIn(robot_cases()),
                         [](const auto& info) { return info.param.name; });
INSTANTIATE_TEST_SUITE_P(TestUrdfs, VsMujoco, ::testing::ValuesIn(test_urdf_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace rpc::model::test
