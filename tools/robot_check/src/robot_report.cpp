#include "robot_report.hpp"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <iomanip>
#include <memory>
#include <random>
#include <vector>

#include "rpc/model/dynamics.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/model.hpp"
#include "rpc/sim/mujoco_backend.hpp"
#include "rpc/sim/ode_backend.hpp"
#include "rpc/sim/urdf_mesh.hpp"

namespace rpc::tools {

namespace {

using rpc::model::Model;

struct Problems {
  std::vector<std::string> errors, warnings;
  void error(const std::string& s) { errors.push_back(s); }
  void warn(const std::string& s) { warnings.push_back(s); }
};

const char* type_name(rpc::model::JointType t) {
  switch (t) {
    case rpc::model::JointType::kRevolute:
      return "revolute";
    case rpc::model::JointType::kPrismatic:
      return "prismatic";
    case rpc::model::JointType::kFree:
      return "free";
    default:
      return "weld";
  }
}

std::string range(double lo, double hi) {
  std::ostringstream os;
  if (std::isinf(lo) && std::isinf(hi)) return "unlimited (continuous)";
  os << std::setprecision(4) << "[" << lo << ", " << hi << "]";
  return os.str();
}

void print_model(const Model& model, std::ostream& out) {
  out << std::setprecision(6);
  out << "robot '" << model.name() << "' (" << model.urdf_path() << ")\n"
      << "  base: " << (model.floating_base() ? "floating" : "fixed") << ", nq " << model.nq()
      << ", nv " << model.nv() << ", total mass " << model.total_mass() << " kg\n";
  out << "bodies (" << model.num_bodies() << "): name, parent, mass [kg], CoM in body [m]\n";
  for (const auto& b : model.bodies()) {
    out << "  " << b.name << "  parent " << (b.parent < 0 ? "world" : model.bodies()[b.parent].name)
        << "  mass " << b.mass << "  com (" << b.com_B.transpose() << ")\n";
  }
  out << "joints (" << model.joints().size()
      << "): name, type, limits [rad|m], effort [N m|N], velocity [rad/s|m/s]\n";
  for (const auto& j : model.joints()) {
    bool slave = false;
    for (const auto& c : model.couplings()) slave = slave || c.slave == j.name;
    out << "  " << j.name << "  " << type_name(j.type) << "  " << range(j.lower, j.upper)
        << "  effort " << j.effort_limit << "  velocity " << j.velocity_limit
        << (slave ? "  (coupling slave: no motor)" : j.effort_limit == 0.0 ? "  (passive)" : "")
        << "\n";
  }
  out << "frames (" << model.num_frames() << "): name -> body\n";
  for (const auto& f : model.frames()) {
    out << "  " << f.name << " -> " << model.bodies()[f.body].name;
    if (!f.X_BF.p.isZero(0.0)) out << "  at (" << f.X_BF.p.transpose() << ")";
    out << "\n";
  }
  out << "couplings (" << model.couplings().size() << "): q_slave = ratio * q_master + offset\n";
  for (const auto& c : model.couplings()) {
    out << "  " << c.slave << " = " << c.ratio << " * " << c.master << " + " << c.offset << "\n";
  }
}

void check_joints(const Model& model, Problems& p) {
  for (const auto& j : model.joints()) {
    bool slave = false;
    for (const auto& c : model.couplings()) slave = slave || c.slave == j.name;
    if (!(j.velocity_limit > 0.0)) {
      p.warn("joint '" + j.name +
             "' has no velocity limit: the controllers' integrator clamps to it; add <limit "
             "velocity=\"...\"/>");
    }
    if (j.effort_limit == 0.0 && !slave) {
      p.warn("joint '" + j.name +
             "' has effort 0: it is treated as PASSIVE (no motor, e.g. a rolling knee's proximal "
             "joint, which needs a coupling); if it has a motor give <limit effort=\"...\"/>");
    }
  }
  for (const auto& b : model.bodies()) {
    if (b.parent >= 0 && b.mass == 0.0) {
      p.warn("link '" + b.name +
             "' is massless (allowed: a descendant has mass); ODE gives it " +
             std::to_string(rpc::sim::OdeBackend::kMasslessBodyMass) +
             " x the total mass, MuJoCo 1e-12 kg; give it its real <inertial> if it has one");
    }
  }
}

void check_mass_matrix(const Model& model, Problems& p, std::ostream& out) {
  rpc::model::Data data(model);
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int s = 0; s < 20; ++s) {
    Eigen::VectorXd q = rpc::model::neutral_configuration(model);
    for (const auto& j : model.joints()) {
      const double lo = std::isfinite(j.lower) ? j.lower : -M_PI;
      const double hi = std::isfinite(j.upper) ? j.upper : M_PI;
      if (s > 0) q[j.idx_q] = lo + (hi - lo) * u(rng);
    }
    const Eigen::VectorXd e =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(rpc::model::crba(model, data, q))
            .eigenvalues();
    const double cond = e[0] > 0.0 ? e[e.size() - 1] / e[0] : INFINITY;
    worst = std::max(worst, cond);
  }
  out << "mass matrix: worst condition number over 20 configurations " << std::setprecision(3)
      << worst << "\n";
  if (!(worst < 1e12)) {
    p.error("the mass matrix is (nearly) singular (condition " + std::to_string(worst) +
            "): a massless link whose joint moves nothing with mass, or two joints with the same "
            "axis through a massless link; give the link its mass or merge the joints");
  }
}

void check_geometry(const std::string& urdf_path, const Model& model, Problems& p,
                    std::ostream& out) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(urdf_path);
  if (!urdf) return;
  out << "collision geometry (from <collision>; <visual> is never used for contact):\n";
  int count = 0;
  std::string bare;
  for (const auto& [name, link] : urdf->links_) {
    for (const auto& col : link->collision_array) {
      if (!col || !col->geometry) continue;
      ++count;
      out << "  " << name << ": ";
      switch (col->geometry->type) {
        case urdf::Geometry::BOX:
          out << "box\n";
          break;
        case urdf::Geometry::CYLINDER:
          out << "cylinder\n";
          break;
        case urdf::Geometry::SPHERE:
          out << "sphere\n";
          break;
        case urdf::Geometry::MESH: {
          const auto& m = static_cast<const urdf::Mesh&>(*col->geometry);
          try {
            const std::string path = rpc::sim::resolve_mesh_path(urdf_path, name, m.filename);
            const auto mesh = rpc::sim::load_mesh(path);
            out << "mesh " << path << " (" << mesh.triangles.size() << " triangles)\n";
          } catch (const std::exception& e) {
            out << "mesh " << m.filename << " (UNRESOLVED)\n";
            p.error(e.what());
          }
          break;
        }
      }
    }
    for (const auto& vis : link->visual_array) {
      if (!vis || !vis->geometry || vis->geometry->type != urdf::Geometry::MESH) continue;
      const auto& m = static_cast<const urdf::Mesh&>(*vis->geometry);
      try {
        rpc::sim::resolve_mesh_path(urdf_path, name, m.filename);
      } catch (const std::exception& e) {
        p.warn(std::string("visual only (not simulated): ") + e.what());
      }
    }
    const int f = model.frame_index(name);
    const auto& body = model.bodies()[model.frames()[f].body];
    if (link->inertial && link->inertial->mass > 0.0 && link->collision_array.empty() &&
        body.parent >= 0 && model.frames()[f].X_BF.p.isZero(0.0)) {
      bare += (bare.empty() ? "" : ", ") + name;
    }
  }
  if (count == 0) p.warn("no <collision> geometry at all: the robot falls through the ground");
  if (!bare.empty()) {
    p.warn("moving links with mass but no <collision> (they pass through the ground; fine for "
           "links inside others): " + bare);
  }
}

/// Builds the engine, simulates, reports. Returns false on an error.
void check_engine(const std::string& engine, const RobotCheckOptions& opt, const Model& model,
                  Problems& p, std::ostream& out) {
  rpc::sim::SimRobotSpec spec;
  spec.urdf_path = opt.urdf_path;
  spec.floating_base = opt.floating_base;
  spec.imu_frame = model.bodies()[0].name;
  spec.joint_damping = 0.01;
  try {
    std::unique_ptr<rpc::sim::PhysicsBackend> b;
    std::string detail;
    if (engine == "mujoco") {
      auto mj = std::make_unique<rpc::sim::MujocoBackend>(spec);
      const mjModel* m = mj->mj_model();
      detail = std::to_string(m->nbody) + " bodies, " + std::to_string(m->njnt) + " joints, " +
               std::to_string(m->ngeom) + " geoms (" + std::to_string(m->nmesh) + " meshes), " +
               std::to_string(m->neq) + " equality constraints";
      b = std::move(mj);
    } else {
      b = std::make_unique<rpc::sim::OdeBackend>(spec);
    }
    Eigen::VectorXd q = Eigen::VectorXd::Zero(b->num_joints()), qd = q;
    for (const auto& j : model.joints()) {
      q[model.joint_index(j.name)] = std::isfinite(j.lower) && j.lower > 0.0 ? j.lower
                                     : std::isfinite(j.upper) && j.upper < 0.0 ? j.upper
                                                                               : 0.0;
    }
    for (const auto& c : model.couplings()) {
      q[model.joint_index(c.slave)] = c.ratio * q[model.joint_index(c.master)] + c.offset;
    }
    rpc::sim::BaseState base;
    base.pos_W.z() = 2.0;  // clear of the ground for limbs up to ~2 m
    b->set_state(base, q, qd);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(b->num_joints());
    for (int k = 0; k < opt.sim_steps; ++k) b->step(zero);
    b->joint_state(q, qd);
    rpc::sim::BaseState s;
    b->base_state(s);
    if (!q.allFinite() || !qd.allFinite() || !s.pos_W.allFinite() || qd.cwiseAbs().maxCoeff() > 1e3) {
      p.error(engine + ": the simulation blew up within " + std::to_string(opt.sim_steps) +
              " steps at zero torque (check inertias and joint limits)");
      out << engine << ": UNSTABLE\n";
      return;
    }
    out << engine << ": ok" << (detail.empty() ? "" : " (" + detail + ")") << ", "
        << opt.sim_steps << " steps at zero torque\n";
  } catch (const std::exception& e) {
    out << engine << ": REFUSED\n";
    p.error(engine + ": " + e.what());
  }
}

}  // namespace

int check_robot(const RobotCheckOptions& opt, std::ostream& out) {
  Problems p;
  std::unique_ptr<Model> model;
  try {
    model = std::make_unique<Model>(Model::from_urdf(
        opt.urdf_path, opt.floating_base ? rpc::model::BaseType::kFloating
                                         : rpc::model::BaseType::kFixed));
  } catch (const std::exception& e) {
    p.error(std::string("model: ") + e.what());
  }
  if (model) {
    print_model(*model, out);
    check_joints(*model, p);
    check_mass_matrix(*model, p, out);
    check_geometry(opt.urdf_path, *model, p, out);
    check_engine("mujoco", opt, *model, p, out);
    check_engine("ode", opt, *model, p, out);
  }
  out << "problems:\n";
  for (const auto& e : p.errors) out << "  ERROR " << e << "\n";
  for (const auto& w : p.warnings) out << "  WARNING " << w << "\n";
  out << p.errors.size() << " errors, " << p.warnings.size() << " warnings\n";
  return static_cast<int>(p.errors.size());
}

}  // namespace rpc::tools
