// rpc::model vs MuJoCo 2.2.2 on the same URDF, side by side (issue 3).
// Each "ours" benchmark starts from q (and v) and includes its own forward
// kinematics; each "mujoco" benchmark runs the MuJoCo stages needed to produce
// the same quantity from qpos/qvel (listed per benchmark). MuJoCo models are
// loaded with fusestatic (its URDF default), so it has no extra frame bodies.
#include <benchmark/benchmark.h>
#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "rpc/model/centroidal.hpp"
#include "rpc/model/dynamics.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/robot_system.hpp"
#include "rpc/sim/mujoco_model.hpp"

namespace {

using rpc::model::BaseType;
using rpc::model::Data;
using rpc::model::Model;

struct Robot {
  std::string name;
  BaseType base;
  std::string urdf() const {
    return std::string(RPC_SOURCE_DIR) + "/config/robots/" + name + "/" + name + ".urdf";
  }
};

/// Everything a benchmark needs: both models at the same random state.
struct Fixture {
  explicit Fixture(const Robot& r)
      : model(Model::from_urdf(r.urdf(), r.base)),
        data(model),
        robot(Model::from_urdf(r.urdf(), r.base)) {
    rpc::sim::MujocoModelOptions opt;
    opt.floating_base = r.base == BaseType::kFloating;
    opt.fuse_static_bodies = true;
    m = rpc::sim::load_mujoco_model(r.urdf(), opt);
    d.reset(mj_makeData(m.get()));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    q = rpc::model::neutral_configuration(model);
    for (const auto& j : model.joints()) q[j.idx_q] = 0.5 * (j.lower + j.upper) + 0.3 * u(rng);
    if (model.floating_base()) {
      q.segment<4>(3) = Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized();
    }
    v = Eigen::VectorXd::NullaryExpr(model.nv(), [&]() { return u(rng); });
    a = Eigen::VectorXd::NullaryExpr(model.nv(), [&]() { return u(rng); });
    rpc::sim::MujocoIndexMap map(model, m.get());
    map.to_mujoco(q, v, d->qpos, d->qvel);
    for (int i = 0; i < model.nv(); ++i) d->qacc[map.v_to_dof[i]] = a[i];
    J.setZero(6, model.nv());
    jacp.resize(3 * m->nv);
    jacr.resize(3 * m->nv);
    // Frames in MuJoCo: parent body + constant offset (fused frame links).
    for (const auto& f : model.frames()) {
      frame_mj_body.push_back(map.body_id[f.body]);
      frame_offset.push_back(f.X_BF.p);
    }
    tau_mj.resize(m->nv);
  }

  void mj_frame_jacobians() {
    for (std::size_t f = 0; f < frame_mj_body.size(); ++f) {
      const int b = frame_mj_body[f];
      mjtNum point[3];
      mju_rotVecMat(point, frame_offset[f].data(), d->xmat + 9 * b);
      mju_addTo3(point, d->xpos + 3 * b);
      mj_jac(m.get(), d.get(), jacp.data(), jacr.data(), point, b);
    }
  }

  Model model;
  Data data;
  rpc::model::RobotSystem robot;
  rpc::sim::MjModelPtr m;
  rpc::sim::MjDataPtr d;
  Eigen::VectorXd q, v, a;
  Eigen::MatrixXd J;
  std::vector<mjtNum> jacp, jacr, tau_mj;
  std::vector<int> frame_mj_body;
  std::vector<Eigen::Vector3d> frame_offset;
};

std::vector<Robot> robots() {
  return {{"humanoid", BaseType::kFloating},
          {"quadruped", BaseType::kFloating},
          {"arm", BaseType::kFixed}};
}

/// Every case as (name, one call), for the instruction-count mode.
using Cases = std::vector<std::pair<std::string, std::function<void()>>>;

/// Registers one named benchmark that runs `fn` on a shared fixture.
struct Registrar {
  std::string robot;
  std::shared_ptr<Fixture> fx;
  Cases* cases;
  template <typename Fn>
  void operator()(const std::string& what, Fn fn) const {
    auto fixture = fx;
    cases->emplace_back(robot + "/" + what, [fixture, fn]() { fn(*fixture); });
    benchmark::RegisterBenchmark((robot + "/" + what).c_str(), [fixture, fn](benchmark::State& st) {
      for (auto _ : st) {
        fn(*fixture);
        benchmark::ClobberMemory();
      }
    });
  }
};

using F = Fixture;

void register_kinematics(const Registrar& reg) {
  reg("fk/ours", [](F& f) { rpc::model::forward_kinematics(f.model, f.data, f.q); });
  reg("fk/mujoco(kinematics)", [](F& f) { mj_kinematics(f.m.get(), f.d.get()); });
  reg("frame_jacobians/ours(fk+all frames)", [](F& f) {
    rpc::model::forward_kinematics(f.model, f.data, f.q);
    for (int k = 0; k < f.model.num_frames(); ++k) {
      rpc::model::frame_jacobian(f.model, f.data, k, rpc::model::ReferenceFrame::kLocalWorldAligned,
                                 f.J);
    }
  });
  reg("frame_jacobians/mujoco(kinematics+comPos+jac all frames)", [](F& f) {
    mj_kinematics(f.m.get(), f.d.get());
    mj_comPos(f.m.get(), f.d.get());
    f.mj_frame_jacobians();
  });
}

void register_dynamics(const Registrar& reg) {
  reg("crba/ours", [](F& f) { rpc::model::crba(f.model, f.data, f.q); });
  reg("crba/mujoco(kinematics+comPos+crb)", [](F& f) {
    mj_kinematics(f.m.get(), f.d.get());
    mj_comPos(f.m.get(), f.d.get());
    mj_crb(f.m.get(), f.d.get());
  });
  reg("rnea/ours", [](F& f) { rpc::model::rnea(f.model, f.data, f.q, f.v, f.a); });
  reg("rnea/mujoco(kinematics+comPos+comVel+rne)", [](F& f) {
    mj_kinematics(f.m.get(), f.d.get());
    mj_comPos(f.m.get(), f.d.get());
    mj_comVel(f.m.get(), f.d.get());
    mj_rne(f.m.get(), f.d.get(), 1, f.tau_mj.data());
  });
  reg("nle/ours", [](F& f) { rpc::model::nonlinear_effects(f.model, f.data, f.q, f.v); });
  reg("nle/mujoco(kinematics+comPos+comVel+rne)", [](F& f) {
    mj_kinematics(f.m.get(), f.d.get());
    mj_comPos(f.m.get(), f.d.get());
    mj_comVel(f.m.get(), f.d.get());
    mj_rne(f.m.get(), f.d.get(), 0, f.d->qfrc_bias);
  });
  reg("centroidal/ours(A_g,h_g,I_g,com,J_com)",
      [](F& f) { rpc::model::centroidal_momentum(f.model, f.data, f.q, f.v); });
  reg("centroidal/mujoco(kinematics+comPos+comVel+subtreeVel+jacSubtreeCom)", [](F& f) {
    mj_kinematics(f.m.get(), f.d.get());
    mj_comPos(f.m.get(), f.d.get());
    mj_comVel(f.m.get(), f.d.get());
    mj_subtreeVel(f.m.get(), f.d.get());
    mj_jacSubtreeCom(f.m.get(), f.d.get(), f.jacp.data(), 0);
  });
}

void register_update(const Registrar& reg) {
  reg("update/ours(RobotSystem::update, all frames)", [](F& f) { f.robot.update(f.q, f.v); });
  reg("update/mujoco(kin+comPos+crb+comVel+rne+subtreeVel+jacSubtreeCom+jac all frames)", [](F& f) {
    mj_kinematics(f.m.get(), f.d.get());
    mj_comPos(f.m.get(), f.d.get());
    mj_crb(f.m.get(), f.d.get());
    mj_comVel(f.m.get(), f.d.get());
    mj_rne(f.m.get(), f.d.get(), 0, f.d->qfrc_bias);
    mj_subtreeVel(f.m.get(), f.d.get());
    mj_jacSubtreeCom(f.m.get(), f.d.get(), f.jacp.data(), 0);
    f.mj_frame_jacobians();
  });
  reg("update/mujoco(fwdPosition+fwdVelocity, reference)", [](F& f) {
    mj_fwdPosition(f.m.get(), f.d.get());
    mj_fwdVelocity(f.m.get(), f.d.get());
  });
}

void register_all(Cases& cases) {
  for (const Robot& r : robots()) {
    const Registrar reg{r.name, std::make_shared<Fixture>(r), &cases};
    register_kinematics(reg);
    register_dynamics(reg);
    register_update(reg);
  }
}

}  // namespace

/// --instructions=N: under `valgrind --tool=callgrind --collect-atstart=no`,
/// each case runs N times with collection on and its counts are dumped as a
/// part named after the case (bench/callgrind_counts.sh makes the table).
/// Instruction counts are repeatable on a loaded machine, where times are not.
void count_instructions(const Cases& cases, int n) {
  for (const auto& [name, fn] : cases) {
    fn();  // warm
    CALLGRIND_TOGGLE_COLLECT;
    for (int i = 0; i < n; ++i) fn();
    CALLGRIND_TOGGLE_COLLECT;
    CALLGRIND_DUMP_STATS_AT(name.c_str());
  }
}

int main(int argc, char** argv) {
  Cases cases;
  register_all(cases);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--instructions=", 0) == 0) {
      count_instructions(cases, std::atoi(a.c_str() + 15));
      return 0;
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
