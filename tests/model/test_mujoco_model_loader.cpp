// rpc::sim::load_mujoco_model: free joint on the floating root, fixed base
// welded, static-body fusion option, ground, clear errors; with the default
// fusestatic the dynamics still match rpc::model (frames fused away); the MJCF
// stage (mjcf_extra) adds equality/actuators without losing precision.
#include <gtest/gtest.h>

#include <cmath>

#include "model_test_utils.hpp"
#include "rpc/model/dynamics.hpp"
#include "rpc/sim/mujoco_model.hpp"

namespace rpc::model::test {
namespace {

TEST(MujocoModelLoader, FloatingBaseGetsAFreeJointOnTheRoot) {
  const RobotCase rc = robot_cases()[0];
  const sim::MjModelPtr m = sim::load_mujoco_model(rc.urdf, {});
  const Model model = Model::from_urdf(rc.urdf, rc.base);
  const int jid = mj_name2id(m.get(), mjOBJ_JOINT, "root");
  ASSERT_GE(jid, 0);
  EXPECT_EQ(m->jnt_type[jid], mjJNT_FREE);
  EXPECT_STREQ(mj_id2name(m.get(), mjOBJ_BODY, m->jnt_bodyid[jid]), "pelvis");
  EXPECT_EQ(m->nq, model.nq());
  EXPECT_EQ(m->nv, model.nv());
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
  // fuse_static_bodies = false keeps the frame links as bodies.
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "l_foot_contact"), 0);
  EXPECT_NEAR(m->body_subtreemass[1], model.total_mass(), 1e-12);
}

TEST(MujocoModelLoader, FixedBaseIsWelded) {
  const RobotCase rc = robot_cases()[2];
  sim::MujocoModelOptions opt;
  opt.floating_base = false;
  const sim::MjModelPtr m = sim::load_mujoco_model(rc.urdf, opt);
  EXPECT_EQ(m->nv, 8);
  for (int j = 0; j < m->njnt; ++j) EXPECT_NE(m->jnt_type[j], mjJNT_FREE);
}

TEST(MujocoModelLoader, FusedStaticBodiesStillMatchTheDynamics) {
  for (const RobotCase& rc : robot_cases()) {
    sim::MujocoModelOptions opt;
    opt.floating_base = rc.base == BaseType::kFloating;
    opt.fuse_static_bodies = true;
    const sim::MjModelPtr m = sim::load_mujoco_model(rc.urdf, opt);
    const sim::MjDataPtr d(mj_makeData(m.get()));
    const Model model = Model::from_urdf(rc.urdf, rc.base);
    Data data(model);
    const sim::MujocoIndexMap map(model, m.get());
    int fused = 0;
    for (int id : map.frame_body_id) fused += id < 0 ? 1 : 0;
    EXPECT_GT(fused, 0) << rc.name << ": frame links should be fused into their parents";
    std::mt19937 rng(31);
    const int nv = model.nv();
    std::vector<mjtNum> dense(nv * nv);
    for (int s = 0; s < 20; ++s) {
      const Eigen::VectorXd q = random_q(model, rng);
      const Eigen::VectorXd v = random_vec(nv, 3.0, rng);
      map.to_mujoco(q, v, d->qpos, d->qvel);
      mj_forward(m.get(), d.get());
      mj_fullM(m.get(), dense.data(), d->qM);
      Eigen::MatrixXd M_mj(nv, nv);
      Eigen::VectorXd b_mj(nv);
      for (int i = 0; i < nv; ++i) {
        b_mj[i] = d->qfrc_bias[map.v_to_dof[i]];
        for (int j = 0; j < nv; ++j) M_mj(i, j) = dense[map.v_to_dof[i] * nv + map.v_to_dof[j]];
      }
      EXPECT_LE(rel_err(crba(model, data, q), M_mj), 1e-9) << rc.name;
      EXPECT_LE(rel_err(nonlinear_effects(model, data, q, v), b_mj), 1e-9) << rc.name;
    }
  }
}

TEST(MujocoModelLoader, MjcfStageKeepsFullPrecisionAndAddsElements) {
  const RobotCase rc = robot_cases()[0];
  sim::MujocoModelOptions opt;
  opt.mjcf_extra =
      "<equality>"
      "<joint joint1=\"l_knee_proximal\" joint2=\"l_knee_distal\" polycoef=\"0 1 0 0 0\" "
      "solref=\"0.005 1\"/>"
      "<joint joint1=\"r_knee_proximal\" joint2=\"r_knee_distal\" polycoef=\"0 1 0 0 0\" "
      "solref=\"0.005 1\"/>"
      "</equality>"
      "<actuator><motor name=\"l_knee_distal_motor\" joint=\"l_knee_distal\"/></actuator>";
  const sim::MjModelPtr m = sim::load_mujoco_model(rc.urdf, opt);
  EXPECT_EQ(m->neq, 2);
  EXPECT_EQ(m->nu, 1);
  const sim::MjDataPtr d(mj_makeData(m.get()));
  const Model model = Model::from_urdf(rc.urdf, rc.base);
  Data data(model);
  const sim::MujocoIndexMap map(model, m.get());
  std::mt19937 rng(41);
  const int nv = model.nv();
  std::vector<mjtNum> dense(nv * nv);
  for (int s = 0; s < 20; ++s) {
    const Eigen::VectorXd q = random_q(model, rng);
    const Eigen::VectorXd v = random_vec(nv, 3.0, rng);
    map.to_mujoco(q, v, d->qpos, d->qvel);
    mj_forward(m.get(), d.get());
    mj_fullM(m.get(), dense.data(), d->qM);
    Eigen::MatrixXd M_mj(nv, nv);
    Eigen::VectorXd b_mj(nv);
    for (int i = 0; i < nv; ++i) {
      b_mj[i] = d->qfrc_bias[map.v_to_dof[i]];
      for (int j = 0; j < nv; ++j) M_mj(i, j) = dense[map.v_to_dof[i] * nv + map.v_to_dof[j]];
    }
    // Without restore_precision these differ by ~3e-9 (6-digit MJCF).
    EXPECT_LE(rel_err(crba(model, data, q), M_mj), 1e-9);
    EXPECT_LE(rel_err(nonlinear_effects(model, data, q, v), b_mj), 1e-9);
  }
  // Kinematic and inertial numbers are bit-identical to the URDF-only load.
  sim::MujocoModelOptions plain = opt;
  plain.mjcf_extra.clear();
  const sim::MjModelPtr m0 = sim::load_mujoco_model(rc.urdf, plain);
  ASSERT_EQ(m0->nbody, m->nbody);
  for (int b = 1; b < m->nbody; ++b) {
    const int b0 = mj_name2id(m0.get(), mjOBJ_BODY, mj_id2name(m.get(), mjOBJ_BODY, b));
    ASSERT_GE(b0, 0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(m->body_pos[3 * b + k], m0->body_pos[3 * b0 + k]);
      EXPECT_EQ(m->body_ipos[3 * b + k], m0->body_ipos[3 * b0 + k]);
      EXPECT_EQ(m->body_inertia[3 * b + k], m0->body_inertia[3 * b0 + k]);
    }
    EXPECT_EQ(m->body_mass[b], m0->body_mass[b0]);
  }
  // The equality couples the rolling knee in simulation.
  mj_resetData(m.get(), d.get());
  d->qpos[2] = 1.0;
  const int prox = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "l_knee_proximal")];
  const int dist = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "l_knee_distal")];
  d->ctrl[0] = 2.0;  // small enough to stay inside the 1.2 rad limits
  for (int k = 0; k < 200; ++k) mj_step(m.get(), d.get());
  EXPECT_GT(d->qpos[dist], 0.05) << "motor moved the distal knee";
  EXPECT_NEAR(d->qpos[prox], d->qpos[dist], 0.02) << "proximal follows distal";
}

TEST(MujocoModelLoader, GroundSupportsTheQuadruped) {
  const RobotCase rc = robot_cases()[1];
  sim::MujocoModelOptions opt;
  opt.add_ground = true;
  const sim::MjModelPtr m = sim::load_mujoco_model(rc.urdf, opt);
  const sim::MjDataPtr d(mj_makeData(m.get()));
  d->qpos[2] = 0.5;  // drop from 0.5 m, unactuated
  for (int k = 0; k < 2000; ++k) mj_step(m.get(), d.get());
  EXPECT_TRUE(std::isfinite(d->qpos[2]));
  EXPECT_GT(d->qpos[2], 0.0) << "fell through the ground";
  EXPECT_LT(d->qpos[2], 0.5);
}

TEST(MujocoModelLoader, ErrorsNameTheFile) {
  try {
    sim::load_mujoco_model("/nonexistent/x.urdf", {});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.urdf"), std::string::npos);
  }
  const Model model = Model::from_urdf(robot_cases()[1].urdf, BaseType::kFloating);
  const sim::MjModelPtr arm = sim::load_mujoco_model(robot_cases()[2].urdf, {});
  EXPECT_THROW(sim::MujocoIndexMap(model, arm.get()), std::runtime_error);
}

}  // namespace
}  // namespace rpc::model::test
