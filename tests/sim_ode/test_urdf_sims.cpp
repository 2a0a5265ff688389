// The URDF-support robots (tests/model/urdf: mimic couplings, massless links,
// fixed-child mass, continuous joints, STL/OBJ/DAE collision meshes, a 60-DoF
// tree) in both simulators: each loads, and 400 steps with a sinusoidal torque
// on every master joint stay finite, keep every coupling q_s = a q_m + b, and
// (floating bases) fall freely at g for the first 0.1 s. ODE refuses what its
// two-body joints cannot express (two parallel prismatic fingers), naming it.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "../model/model_test_utils.hpp"
#include "alloc_counter.hpp"
#include "rpc/sim/mujoco_backend.hpp"
#include "rpc/sim/ode_backend.hpp"
#include "rpc/sim/urdf_mesh.hpp"

namespace rpc::sim {
namespace {

using rpc::model::test::RobotCase;

SimRobotSpec spec_for(const RobotCase& rc) {
  SimRobotSpec s;
  s.urdf_path = rc.urdf;
  s.floating_base = rc.base == rpc::model::BaseType::kFloating;
  s.imu_frame = rpc::model::Model::from_urdf(rc.urdf, rc.base).bodies()[0].name;
  s.joint_damping = 0.01;
  return s;
}

std::unique_ptr<PhysicsBackend> make(const std::string& engine, const SimRobotSpec& s) {
  if (engine == "mujoco") return std::make_unique<MujocoBackend>(s);
  return std::make_unique<OdeBackend>(s);
}

/// Worst |q_s - (a q_m + b)| over 400 steps, base started 2 m up at rest (clear of
/// the ground: the 60-DoF tree's limbs reach 1 m),
/// masters started at 0.2 (couplings satisfied).
double run(PhysicsBackend& b, const rpc::model::Model& model, double& fall_z) {
  const auto couplings = model.couplings();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(b.num_joints()), qd = q;
  for (const auto& c : couplings) q[model.joint_index(c.master)] = 0.2;
  for (const auto& c : couplings) {
    q[model.joint_index(c.slave)] = c.ratio * q[model.joint_index(c.master)] + c.offset;
  }
  BaseState base;
  base.pos_W.z() = 2.0;
  b.set_state(base, q, qd);
  std::vector<bool> slave(b.num_joints(), false);
  for (const auto& c : couplings) slave[model.joint_index(c.slave)] = true;
  Eigen::VectorXd tau(b.num_joints());
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    b.joint_state(q, qd);
    for (int j = 0; j < b.num_joints(); ++j) {
      // A small open-loop torque (explicit PD gains would be unstable on the
      // 1e-5 kg m^2 fingers at 1 kHz); the backends' implicit joint damping brakes.
      tau[j] = slave[j] ? 0.0 : 0.002 * std::sin(0.02 * k + j);
    }
    b.step(tau);
    EXPECT_TRUE(q.allFinite() && qd.allFinite());
    EXPECT_LT(q.cwiseAbs().maxCoeff(), 20.0);
    for (const auto& c : couplings) {
      const double e = q[model.joint_index(c.slave)] -
                       (c.ratio * q[model.joint_index(c.master)] + c.offset);
      worst = std::max(worst, std::abs(e));
    }
    if (k == 99) {
      BaseState s;
      b.base_state(s);
      fall_z = s.pos_W.z();
    }
  }
  return worst;
}

class UrdfSims : public ::testing::TestWithParam<RobotCase> {};

TEST_P(UrdfSims, BothEnginesSimulateAndKeepTheCouplings) {
  const RobotCase& rc = GetParam();
  const rpc::model::Model model = rpc::model::Model::from_urdf(rc.urdf, rc.base);
  for (const std::string engine : {"mujoco", "ode"}) {
    SCOPED_TRACE(engine);
    if (engine == "ode" && rc.name == "prismatic_mimic_gripper") {
      try {
        OdeBackend b(spec_for(rc));
        FAIL() << "ODE accepted two coupled prismatic fingers";
      } catch (const std::runtime_error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(rc.urdf), std::string::npos) << msg;
        EXPECT_NE(msg.find("slave 'finger_joint2', master 'finger_joint1'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("prismatic"), std::string::npos) << msg;
      }
      continue;
    }
    auto b = make(engine, spec_for(rc));
    ASSERT_EQ(b->num_joints(), static_cast<int>(model.joints().size()));
    double fall_z = 1.0;
    const double worst = run(*b, model, fall_z);
    // MuJoCo's equality constraints are soft (solref 2 dt); ODE's transmission is hard.
    EXPECT_LT(worst, engine == "mujoco" ? 2e-2 : 1e-6) << rc.name;
    if (rc.base == rpc::model::BaseType::kFloating) {
      // 0.1 s of free fall: z = 2 - g t^2 / 2 (first-order integrators: within 1 mm).
      EXPECT_NEAR(fall_z, 2.0 - 0.5 * 9.81 * 0.01, 1e-3) << rc.name;
    }
    std::printf("[%s/%s] worst coupling error %.3g\n", rc.name.c_str(), engine.c_str(), worst);
  }
}

INSTANTIATE_TEST_SUITE_P(TestUrdfs, UrdfSims,
                         ::testing::ValuesIn(rpc::model::test::test_urdf_cases()),
                         [](const auto& info) { return info.param.name; });

TEST(UrdfSims, MujocoGetsTheCollisionMeshesInMetres) {
  const RobotCase rc = rpc::model::test::test_urdf_cases()[3];
  ASSERT_EQ(rc.name, "meshes");
  MujocoBackend b(spec_for(rc));
  const mjModel* m = b.mj_model();
  ASSERT_EQ(m->nmesh, 3) << "one mesh per <collision> (visual meshes are not used)";
  for (int i = 0; i < m->nmesh; ++i) {
    // The 4 x 2 x 1 cm box, whatever the file format (the DAE is in centimetres).
    double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
    for (int v = m->mesh_vertadr[i]; v < m->mesh_vertadr[i] + m->mesh_vertnum[i]; ++v) {
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], static_cast<double>(m->mesh_vert[3 * v + k]));
        hi[k] = std::max(hi[k], static_cast<double>(m->mesh_vert[3 * v + k]));
      }
    }
    // MuJoCo stores a mesh in its principal axes: compare sorted extents.
    double ext[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
    std::sort(ext, ext + 3);
    const double box[3] = {0.01, 0.02, 0.04};
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(ext[k], box[k], 1e-6) << "mesh " << i;
  }
}

TEST(UrdfSims, OdeMeshLinkRestsOnTheGround) {
  // A floating copy of the meshes robot dropped on the ground: the trimesh
  // geoms collide (contacts appear) and nothing falls through.
  const RobotCase rc = rpc::model::test::test_urdf_cases()[3];
  SimRobotSpec s = spec_for(rc);
  s.floating_base = true;
  OdeBackend b(s);
  BaseState base;
  base.pos_W.z() = 0.05;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(b.num_joints());
  b.set_state(base, zero, zero);
  int max_contacts = 0;
  for (int k = 0; k < 600; ++k) {
    b.step(zero);
    max_contacts = std::max(max_contacts, b.num_contacts());
  }
  // Trimesh collisions in the loop allocate nothing (like the primitives').
  std::size_t allocs = 0;
  {
    rpc::test::AllocGuard guard;
    for (int k = 0; k < 50; ++k) b.step(zero);
    allocs = guard.count();
  }
  EXPECT_EQ(allocs, 0u);
  BaseState out;
  b.base_state(out);
  EXPECT_GT(max_contacts, 0);
  EXPECT_GT(out.pos_W.z(), -0.02) << "fell through the ground";
}

}  // namespace
}  // namespace rpc::sim

namespace rpc::sim {
namespace {

TEST(UrdfMeshes, PackageAndRelativePathsResolveOrNameWhatIsMissing) {
  const std::string dir = std::string(RPC_SOURCE_DIR) + "/tests/model/urdf";
  const std::string urdf = dir + "/meshes.urdf";
  // package:// found by walking up from the URDF's folder; relative to it.
  EXPECT_EQ(resolve_mesh_path(urdf, "l", "package://rpc_test_meshes/meshes/box.stl"),
            dir + "/rpc_test_meshes/meshes/box.stl");
  EXPECT_EQ(resolve_mesh_path(urdf, "l", "rpc_test_meshes/meshes/box.obj"),
            dir + "/rpc_test_meshes/meshes/box.obj");
  // ROS_PACKAGE_PATH: a package outside the URDF's ancestors.
  const std::string elsewhere = "/nonexistent_dir/robot.urdf";
  ::setenv("ROS_PACKAGE_PATH", (std::string("/tmp:") + dir).c_str(), 1);
  EXPECT_EQ(resolve_mesh_path(elsewhere, "l", "package://rpc_test_meshes/meshes/box.dae"),
            dir + "/rpc_test_meshes/meshes/box.dae");
  ::unsetenv("ROS_PACKAGE_PATH");
  try {
    resolve_mesh_path(urdf, "gripper_link", "package://no_such_pkg/meshes/x.stl");
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    for (const std::string& needle :
         {urdf, std::string("link 'gripper_link'"), std::string("package://no_such_pkg/meshes/x.stl"),
          std::string("no folder 'no_such_pkg'"), std::string("ROS_PACKAGE_PATH")}) {
      EXPECT_NE(m.find(needle), std::string::npos) << m << " lacks " << needle;
    }
  }
  try {
    resolve_mesh_path(urdf, "l2", "meshes/missing.obj");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/meshes/missing.obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("link 'l2'"), std::string::npos) << e.what();
  }
}

TEST(UrdfMeshes, StlObjAndDaeGiveTheSameBox) {
  // The same 4 x 2 x 1 cm box in three formats (the DAE in centimetres): same
  // extents, 12 triangles, and a <mesh scale> applies componentwise.
  const std::string m = std::string(RPC_SOURCE_DIR) + "/tests/model/urdf/rpc_test_meshes/meshes/";
  for (const char* f : {"box.stl", "box.obj", "box.dae"}) {
    const TriangleMesh mesh = load_mesh(m + f, Eigen::Vector3d(1.0, 2.0, 3.0));
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (const auto& v : mesh.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    EXPECT_EQ(mesh.triangles.size(), 12u) << f;
    EXPECT_LT(((hi - lo) - Eigen::Vector3d(0.04, 0.04, 0.03)).norm(), 1e-7) << f;
  }
}

}  // namespace
}  // namespace rpc::sim
