#include "robot_new.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <tuple>

#include "rpc/config/config.hpp"
#include "rpc/controller/control_architecture.hpp"
#include "rpc/controller/controller_config.hpp"
#include "rpc/estimation/estimator_config.hpp"
#include "rpc/model/data.hpp"
#include "rpc/model/dynamics.hpp"
#include "rpc/model/centroidal.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/model/model.hpp"
#include "rpc/planner/planner_config.hpp"
#include "rpc/robot/robot_description.hpp"
#include "rpc/sim/sim_robot.hpp"

namespace rpc::tools {
namespace {

using rpc::model::Data;
using rpc::model::Model;

// ---------------------------------------------------------------------------------------------
// The policy: every rule that turns a URDF into numbers of the configs, per kind, in one place.
// The factors reproduce the hand-tuned robots of config/robots (quadruped 8.6 kg: kp 5, kd 0.2,
// damping 0.5, max_fz 150, force_on 8 / off 3, contact 3 N; humanoid 41 kg: kp 20, kd 1,
// damping 3, max_fz 800, force_on 60 / off 25, contact 5 N; arm 18.9 kg: kp 20, kd 1, damping 2).
// ---------------------------------------------------------------------------------------------
struct KindPolicy {
  int num_feet;
  double crouch;             ///< leg height over its straight height in the nominal posture
  double kp_per_kg;          ///< bridge PD stiffness [N m/rad per kg of robot]
  double kd_over_kp;         ///< [s]
  double damping_per_kg;     ///< safety damping [N m s/rad per kg]
  double damping_min;
  double max_fz_per_weight;  ///< WBC normal-force bound per foot, in robot weights
  double force_on_per_foot;  ///< estimator touch-down threshold, in weights per foot
  double force_off_per_foot;
  double threshold_per_foot; ///< sim contact flag, in weights per foot (clamped to [1, 5] N)
};

const KindPolicy& policy(RobotKind k) {
  static const KindPolicy quadruped{4, 0.72, 0.6, 0.04, 0.06, 0.3, 1.8, 0.35, 0.14, 0.13};
  static const KindPolicy humanoid{2, 0.93, 0.5, 0.05, 0.07, 0.5, 2.0, 0.30, 0.125, 0.025};
  static const KindPolicy arm{0, 1.0, 1.0, 0.05, 0.1, 0.5, 0.0, 0.0, 0.0, 0.0};
  return k == RobotKind::kQuadruped ? quadruped : k == RobotKind::kHumanoid ? humanoid : arm;
}

constexpr double kFootHeightTolerance = 0.01;  ///< [m] feet at one height / clearly lowest
constexpr double kLimitMargin = 0.05;           ///< arm: fraction of each range kept from a limit
constexpr double kEffortError = 1.0;            ///< stance torque / effort limit: refuse
constexpr double kEffortWarn = 0.6;             ///< ... warn

std::string num(double x, int precision = 4) {
  if (std::abs(x) < 1e-12) x = 0.0;
  std::ostringstream s;
  s << std::setprecision(precision) << x;
  return s.str();
}

std::string fixed(double x, int decimals = 4) {
  if (std::abs(x) < 0.5 * std::pow(10.0, -decimals)) x = 0.0;
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << x;
  return s.str();
}

bool exists(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0;
}

std::string absolute(const std::string& p) {
  if (!p.empty() && p[0] == '/') return p;
  char buf[PATH_MAX];
  if (::getcwd(buf, sizeof(buf)) == nullptr) return p;
  return std::string(buf) + "/" + p;
}

void mkdirs(const std::string& dir) {
  std::string cur;
  std::stringstream ss(dir);
  std::string part;
  if (!dir.empty() && dir[0] == '/') cur = "/";
  while (std::getline(ss, part, '/')) {
    if (part.empty()) continue;
    cur += part + "/";
    if (::mkdir(cur.c_str(), 0755) != 0 && errno != EEXIST) {
      throw RobotNewError("cannot create directory '" + cur + "': " + std::strerror(errno));
    }
  }
}

std::string read_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RobotNewError(what + ": cannot open '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw RobotNewError("cannot write '" + path + "'");
}

// The URDF's link tree and collision geometry (urdfdom), next to our model.
struct UrdfInfo {
  urdf::ModelInterfaceSharedPtr urdf;
  std::vector<std::string> leaves;  // links without children, file map order
  bool has_mesh = false;
};

UrdfInfo read_urdf(const std::string& path) {
  UrdfInfo u;
  u.urdf = urdf::parseURDFFile(path);
  if (!u.urdf) throw RobotNewError("--urdf: urdfdom failed to parse '" + path + "'");
  for (const auto& [name, link] : u.urdf->links_) {
    if (link->child_links.empty() && link->getParent() != nullptr) u.leaves.push_back(name);
    for (const auto& c : link->collision_array) {
      if (c && c->geometry && c->geometry->type == urdf::Geometry::MESH) u.has_mesh = true;
    }
    for (const auto& v : link->visual_array) {
      if (v && v->geometry && v->geometry->type == urdf::Geometry::MESH) u.has_mesh = true;
    }
  }
  return u;
}

rpc::model::SE3 pose_of(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  return {Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix(),
          Eigen::Vector3d(p.position.x, p.position.y, p.position.z)};
}

/// Body index of each URDF link (frames share their body).
int body_of(const Model& model, const std::string& link) { return model.frames()[model.frame_index(link)].body; }

/// Moving joints from the root to `body` (root first).
std::vector<int> chain_joints(const Model& model, int body) {
  std::vector<int> out;
  for (int b = body; b >= 0 && model.bodies()[b].parent >= 0; b = model.bodies()[b].parent) {
    if (model.bodies()[b].joint >= 0) out.push_back(model.bodies()[b].joint);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

/// The body right below the root on the way to `body` (the leg a foot belongs to).
int branch_of(const Model& model, int body) {
  int b = body;
  while (b >= 0 && model.bodies()[b].parent > 0) b = model.bodies()[b].parent;
  return b;
}

// `extra`: the couplings the generator adds (rolling joints, see derive_couplings; kept in
// DerivedRobot::couplings), besides the URDF's.
using Couplings = std::vector<rpc::model::JointCoupling>;

void apply_couplings(const Model& model, const Couplings& extra, Eigen::VectorXd& q) {
  Couplings all = model.couplings();
  all.insert(all.end(), extra.begin(), extra.end());
  for (const auto& c : all) {
    const auto& s = model.joints()[static_cast<std::size_t>(model.joint_index(c.slave))];
    const auto& m = model.joints()[static_cast<std::size_t>(model.joint_index(c.master))];
    q[s.idx_q] = c.ratio * q[m.idx_q] + c.offset;
  }
}

bool is_slave(const Model& model, const Couplings& extra, int joint) {
  for (const auto& c : model.couplings()) {
    if (c.slave == model.joints()[static_cast<std::size_t>(joint)].name) return true;
  }
  for (const auto& c : extra) {
    if (c.slave == model.joints()[static_cast<std::size_t>(joint)].name) return true;
  }
  return false;
}

// A passive joint (effort 0) that no <mimic> drives is a rolling joint when the next joint down
// the chain is actuated and parallel to it (a rolling knee: proximal follows distal 1:1); anything
// else cannot be controlled and is refused with the fix.
std::vector<rpc::model::JointCoupling> derive_couplings(const Model& model, Data& data, const Eigen::VectorXd& q0) {
  std::vector<rpc::model::JointCoupling> out;
  rpc::model::forward_kinematics(model, data, q0);
  for (const auto& j : model.joints()) {
    // Only the URDF's couplings count here: the derived ones are what this function finds.
    if (j.effort_limit > 0.0 || is_slave(model, Couplings{}, model.joint_index(j.name))) continue;
    const Eigen::Vector3d axis = data.X_WB[j.body].R * model.bodies()[static_cast<std::size_t>(j.body)].axis;
    std::string master;
    for (const auto& b : model.bodies()) {
      if (b.parent != j.body || b.joint < 0) continue;
      const auto& c = model.joints()[static_cast<std::size_t>(b.joint)];
      const Eigen::Vector3d ca = data.X_WB[c.body].R * b.axis;
      if (c.type == j.type && c.effort_limit > 0.0 && std::abs(ca.dot(axis)) > 0.999) {
        master = c.name;
        out.emplace_back(j.name, master, ca.dot(axis) > 0 ? 1.0 : -1.0, 0.0);
        break;
      }
    }
    if (master.empty()) {
      throw RobotNewError(model.urdf_path() + ": joint '" + j.name +
                          "' is passive (<limit effort=\"0\">) and nothing drives it: give it a <mimic joint=...> "
                          "in the URDF, an effort limit, or make it fixed");
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Feet
// ---------------------------------------------------------------------------------------------
void choose_feet(const RobotNewOptions& opt, const Model& model, Data& data, const Eigen::VectorXd& q0,
                 const UrdfInfo& u, DerivedRobot& d) {
  const int n = policy(d.kind).num_feet;
  rpc::model::forward_kinematics(model, data, q0);
  auto z_of = [&](const std::string& link) { return data.X_WF[model.frame_index(link)].p.z(); };
  std::vector<std::string> feet;
  if (!opt.feet.empty()) {
    if (static_cast<int>(opt.feet.size()) != n) {
      throw RobotNewError("--feet: a " + std::string(to_string(d.kind)) + " has " + std::to_string(n) + " feet, got " +
                          std::to_string(opt.feet.size()));
    }
    for (const auto& f : opt.feet) {
      if (u.urdf->links_.count(f) == 0) throw RobotNewError("--feet: no link '" + f + "' in " + d.urdf);
      if (body_of(model, f) == 0) throw RobotNewError("--feet: link '" + f + "' is fixed to the base, not on a leg");
      feet.push_back(f);
    }
    d.feet_rule = "--feet";
  } else {
    std::vector<std::pair<double, std::string>> cand;
    for (const auto& l : u.leaves) {
      if (body_of(model, l) != 0) cand.emplace_back(z_of(l), l);  // leaves fixed to the base are no feet
    }
    std::sort(cand.begin(), cand.end());
    auto listing = [&] {
      std::string s;
      for (std::size_t i = 0; i < cand.size() && i < static_cast<std::size_t>(n) + 3; ++i) {
        s += (i ? ", " : "") + cand[i].second + " (z " + fixed(cand[i].first, 3) + ")";
      }
      return s;
    };
    std::string hint = "give the feet in order with --feet a,b";
    if (n == 4) hint += ",c,d (front-left, front-right, hind-left, hind-right)";
    else hint += " (left, right)";
    if (static_cast<int>(cand.size()) < n) {
      throw RobotNewError(d.urdf + ": a " + std::string(to_string(d.kind)) + " needs " + std::to_string(n) +
                          " foot links (leaf links on the legs), found " + std::to_string(cand.size()) +
                          (cand.empty() ? "" : ": " + listing()) + "; " + hint);
    }
    if (cand[static_cast<std::size_t>(n) - 1].first - cand[0].first > kFootHeightTolerance) {
      throw RobotNewError(d.urdf + ": the " + std::to_string(n) +
                          " lowest leaf links are not at one height in the zero posture (lowest first: " + listing() +
                          "): the feet are ambiguous; " + hint);
    }
    if (static_cast<int>(cand.size()) > n &&
        cand[static_cast<std::size_t>(n)].first - cand[static_cast<std::size_t>(n) - 1].first < kFootHeightTolerance) {
      throw RobotNewError(d.urdf + ": more than " + std::to_string(n) +
                          " leaf links are lowest in the zero posture (lowest first: " + listing() +
                          "): the feet are ambiguous; " + hint);
    }
    for (int i = 0; i < n; ++i) feet.push_back(cand[static_cast<std::size_t>(i)].second);
    d.feet_rule = "the " + std::to_string(n) + " lowest leaf links";
  }
  std::set<int> branches;
  for (const auto& f : feet) {
    if (!branches.insert(branch_of(model, body_of(model, f))).second) {
      throw RobotNewError(d.urdf + ": feet " + feet[0] + ", ... : two feet on one leg ('" + f +
                          "'); give one foot per leg with --feet");
    }
  }
  // Order: front before hind, left before right (humanoid: left, right), unless --feet gave it.
  if (opt.feet.empty()) {
    auto pos = [&](const std::string& l) { return data.X_WF[model.frame_index(l)].p; };
    std::sort(feet.begin(), feet.end(), [&](const std::string& a, const std::string& b) { return pos(a).y() > pos(b).y(); });
    if (n == 4) {
      std::sort(feet.begin(), feet.end(), [&](const std::string& a, const std::string& b) { return pos(a).x() > pos(b).x(); });
      for (int pair = 0; pair < 2; ++pair) {
        auto& a = feet[static_cast<std::size_t>(2 * pair)];
        auto& b = feet[static_cast<std::size_t>(2 * pair + 1)];
        if (pos(a).y() < pos(b).y()) std::swap(a, b);
      }
      if (std::abs(pos(feet[1]).x() - pos(feet[2]).x()) < 1e-3 || std::abs(pos(feet[0]).y() - pos(feet[1]).y()) < 1e-3) {
        throw RobotNewError(d.urdf + ": feet " + feet[0] + ", " + feet[1] + ", " + feet[2] + ", " + feet[3] +
                            " do not form front/hind and left/right pairs; give the order with --feet");
      }
    }
  }
  // Geometry: a sphere centred on the frame (point foot) or a box under it (sole).
  for (std::size_t i = 0; i < feet.size(); ++i) {
    DerivedFoot f;
    f.frame = feet[i];
    if (n == 2) f.side = i == 0 ? "left" : "right";
    const int fb = body_of(model, f.frame);
    const Eigen::Vector3d p_f = data.X_WF[model.frame_index(f.frame)].p;
    bool sphere = false, box = false;
    for (const auto& fr : model.frames()) {
      if (fr.body != fb) continue;
      const auto it = u.urdf->links_.find(fr.name);
      if (it == u.urdf->links_.end()) continue;
      const rpc::model::SE3& X_WL = data.X_WF[model.frame_index(fr.name)];
      for (const auto& c : it->second->collision_array) {
        if (!c || !c->geometry) continue;
        const rpc::model::SE3 X_WC = X_WL * pose_of(c->origin);
        if (c->geometry->type == urdf::Geometry::SPHERE && (X_WC.p - p_f).norm() < 1e-3) {
          sphere = true;
          f.ground_height = static_cast<const urdf::Sphere&>(*c->geometry).radius;
        } else if (c->geometry->type == urdf::Geometry::BOX && !box) {
          const auto& dim = static_cast<const urdf::Box&>(*c->geometry).dim;
          const Eigen::Vector3d ext = X_WC.R.cwiseAbs() * Eigen::Vector3d(dim.x, dim.y, dim.z) * 0.5;
          const Eigen::Vector3d rel = p_f - X_WC.p;
          const double above = rel.z() + ext.z();
          if (std::abs(rel.x()) < ext.x() && std::abs(rel.y()) < ext.y() && above > -1e-6 && above <= 2 * ext.z() + 1e-6) {
            box = true;
            f.half_length = ext.x() - std::abs(rel.x());
            f.half_width = ext.y() - std::abs(rel.y());
            if (!sphere) f.ground_height = std::max(0.0, above);
          }
        }
      }
    }
    if (d.kind == RobotKind::kHumanoid) {
      if (!box) {
        throw RobotNewError(d.urdf + ": humanoid foot '" + f.frame +
                            "': no <collision><box> under the frame on its body, so the sole size cannot be derived; "
                            "give the foot link a box collision (the sole) or choose the sole link with --feet");
      }
      f.point = false;
      if (sphere) f.ground_height = 0.0;
    } else if (!sphere) {
      f.ground_height = 0.0;
      d.notes.push_back("foot '" + f.frame + "': no collision sphere centred on the frame; ground_height 0 (the frame "
                        "itself touches the ground)");
    }
    d.feet.push_back(f);
  }
}

// ---------------------------------------------------------------------------------------------
// Nominal posture: each leg crouched by its pitch joints (Gauss-Newton on our kinematics).
// ---------------------------------------------------------------------------------------------
double pitch_of(const Eigen::Matrix3d& R) {  // rotation about world y of R (R ~ R_y)
  return std::atan2(R(0, 2), R(2, 2));
}

void crouch_leg(const Model& model, const Couplings& extra, Data& data, const DerivedFoot& foot, double crouch,
                bool keep_level, Eigen::VectorXd& q) {
  const int fi = model.frame_index(foot.frame);
  rpc::model::forward_kinematics(model, data, q);
  std::vector<int> pitch;
  for (int j : chain_joints(model, model.frames()[fi].body)) {
    const auto& jt = model.joints()[static_cast<std::size_t>(j)];
    const auto& b = model.bodies()[static_cast<std::size_t>(jt.body)];
    if (jt.type != rpc::model::JointType::kRevolute || is_slave(model, extra, j) || jt.effort_limit <= 0.0) continue;
    if (std::abs((data.X_WB[jt.body].R * b.axis).y()) > 0.95) pitch.push_back(j);
  }
  if (pitch.size() < 2) {
    throw RobotNewError(model.urdf_path() + ": the leg of foot '" + foot.frame + "' has " + std::to_string(pitch.size()) +
                        " actuated pitch joint(s) (axis along y), two are needed to crouch it; pass --crouch 1 to stand "
                        "on straight legs (the zero posture)");
  }
  const std::size_t k = keep_level && pitch.size() >= 3 ? 3 : 2;
  pitch.resize(k);
  const Eigen::Vector3d hip = data.X_WB[model.joints()[static_cast<std::size_t>(pitch[0])].body].p;
  const Eigen::Vector3d p0 = data.X_WF[fi].p;
  const double pitch0 = pitch_of(data.X_WF[fi].R);
  const double L = hip.z() - p0.z();
  if (!(L > 0.0)) throw RobotNewError(model.urdf_path() + ": foot '" + foot.frame + "' is not below its hip joint");
  const Eigen::Vector3d target(p0.x(), p0.y(), p0.z() + (1.0 - crouch) * L);

  auto residual = [&](const Eigen::VectorXd& qq) {
    Eigen::VectorXd qc = qq;
    apply_couplings(model, extra, qc);
    rpc::model::forward_kinematics(model, data, qc);
    Eigen::VectorXd r(static_cast<Eigen::Index>(k));
    r[0] = data.X_WF[fi].p.x() - target.x();
    r[1] = data.X_WF[fi].p.z() - target.z();
    if (k == 3) r[2] = pitch_of(data.X_WF[fi].R) - pitch0;
    return r;
  };
  auto idx = [&](std::size_t i) { return model.joints()[static_cast<std::size_t>(pitch[i])].idx_q; };
  const auto& knee = model.joints()[static_cast<std::size_t>(pitch[1])];
  auto solve = [&](double sign, Eigen::VectorXd& qq) {
    qq = q;
    qq[idx(1)] = std::clamp(sign * 0.6, knee.lower, knee.upper);
    qq[idx(0)] = -0.5 * qq[idx(1)];
    if (k == 3) qq[idx(2)] = -0.5 * qq[idx(1)];
    Eigen::VectorXd r = residual(qq);
    for (int it = 0; it < 200 && r.norm() > 1e-10; ++it) {
      Eigen::MatrixXd J(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k));
      for (std::size_t c = 0; c < k; ++c) {
        Eigen::VectorXd qp = qq;
        qp[idx(c)] += 1e-7;
        J.col(static_cast<Eigen::Index>(c)) = (residual(qp) - r) / 1e-7;
      }
      Eigen::VectorXd dq = -(J.transpose() * J + 1e-9 * Eigen::MatrixXd::Identity(J.cols(), J.cols()))
                                .ldlt()
                                .solve(J.transpose() * r);
      if (dq.norm() > 0.3) dq *= 0.3 / dq.norm();
      for (std::size_t c = 0; c < k; ++c) qq[idx(c)] += dq[static_cast<Eigen::Index>(c)];
      r = residual(qq);
    }
    bool within = true;
    for (std::size_t c = 0; c < k; ++c) {
      const auto& jt = model.joints()[static_cast<std::size_t>(pitch[c])];
      within = within && qq[idx(c)] >= jt.lower - 1e-9 && qq[idx(c)] <= jt.upper + 1e-9;
    }
    return r.norm() < 1e-6 && within;
  };
  // The knee bends toward the side where its limits leave more room; a tie: knee ahead of the hip.
  const double room_pos = std::max(0.0, knee.upper), room_neg = std::max(0.0, -knee.lower);
  std::vector<double> signs;
  if (room_pos > room_neg + 1e-9) signs = {1.0};
  else if (room_neg > room_pos + 1e-9) signs = {-1.0};
  else signs = {1.0, -1.0};
  Eigen::VectorXd best;
  for (double s : signs) {
    Eigen::VectorXd qq;
    if (!solve(s, qq)) continue;
    if (signs.size() == 2 && best.size() == 0) {
      Eigen::VectorXd qc = qq;
      apply_couplings(model, extra, qc);
      rpc::model::forward_kinematics(model, data, qc);
      const double knee_x = data.X_WB[knee.body].p.x();
      const double hip_x = data.X_WB[model.joints()[static_cast<std::size_t>(pitch[0])].body].p.x();
      best = qq;
      if (knee_x > hip_x) break;  // knee ahead: take it; otherwise try the other sign
      continue;
    }
    best = qq;
    break;
  }
  if (best.size() == 0) {
    throw RobotNewError(model.urdf_path() + ": cannot crouch the leg of foot '" + foot.frame + "' to " + num(crouch) +
                        " of its height (" + num(L) + " m) with joints " +
                        model.joints()[static_cast<std::size_t>(pitch[0])].name + ", " + knee.name +
                        " inside their limits; pass another --crouch (1 = straight legs)");
  }
  q = best;
}

void nominal_legged(const RobotNewOptions& opt, const Model& model, Data& data, Eigen::VectorXd& q, DerivedRobot& d) {
  d.crouch = opt.crouch > 0.0 ? opt.crouch : policy(d.kind).crouch;
  if (!(d.crouch > 0.3 && d.crouch <= 1.0)) throw RobotNewError("--crouch: must be in (0.3, 1], got " + num(d.crouch));
  if (d.crouch < 1.0) {
    for (const auto& f : d.feet) crouch_leg(model, d.couplings, data, f, d.crouch, d.kind == RobotKind::kHumanoid, q);
  }
}

void nominal_arm(const Model& model, Eigen::VectorXd& q) {
  for (const auto& j : model.joints()) {
    if (!std::isfinite(j.lower) || !std::isfinite(j.upper)) continue;
    const double m = kLimitMargin * (j.upper - j.lower);
    q[j.idx_q] = std::clamp(0.0, j.lower + m, j.upper - m);
  }
}

void choose_ee(const RobotNewOptions& opt, const Model& model, Data& data, const Eigen::VectorXd& q,
               const UrdfInfo& u, DerivedRobot& d) {
  if (!opt.ee.empty()) {
    if (u.urdf->links_.count(opt.ee) == 0) throw RobotNewError("--ee: no link '" + opt.ee + "' in " + d.urdf);
    d.ee_frame = opt.ee;
  } else {
    rpc::model::forward_kinematics(model, data, q);
    std::tuple<int, int, double> best{-1, 0, 0.0};
    for (const auto& l : u.leaves) {
      int rev = 0, pri = 0;
      for (int j : chain_joints(model, body_of(model, l))) {
        if (model.joints()[static_cast<std::size_t>(j)].type == rpc::model::JointType::kPrismatic) ++pri;
        else ++rev;
      }
      const std::tuple<int, int, double> key{rev, -pri, data.X_WF[model.frame_index(l)].p.norm()};
      if (key > best) {
        best = key;
        d.ee_frame = l;
      }
    }
    if (std::get<0>(best) <= 0) throw RobotNewError(d.urdf + ": no leaf link moved by a revolute joint; give --ee FRAME");
  }
  // A gripper: the first prismatic joint whose body is a leaf of the tree (a finger).
  for (const auto& j : model.joints()) {
    if (j.type != rpc::model::JointType::kPrismatic || is_slave(model, d.couplings, model.joint_index(j.name))) continue;
    bool leaf = true;
    for (const auto& b : model.bodies()) leaf = leaf && b.parent != j.body;
    if (leaf && std::isfinite(j.lower) && std::isfinite(j.upper)) {
      d.gripper_joint = j.name;
      d.gripper_open = j.upper;
      d.gripper_closed = j.lower;
      break;
    }
  }
}

// Static stance torques: joints hold the robot with the weight shared by the feet (legged), or
// hold the links against gravity (arm). Compared with the effort limits.
void check_efforts(const Model& model, Data& data, const Eigen::VectorXd& q, DerivedRobot& d) {
  const Eigen::VectorXd g = rpc::model::generalized_gravity(model, data, q);
  Eigen::VectorXd tau = g;
  if (!d.feet.empty()) {
    rpc::model::forward_kinematics(model, data, q);
    const double fz = d.mass * model.gravity().norm() / static_cast<double>(d.feet.size());
    Eigen::MatrixXd J(6, model.nv());
    for (const auto& f : d.feet) {
      rpc::model::frame_jacobian(model, data, model.frame_index(f.frame), rpc::model::ReferenceFrame::kLocalWorldAligned, J);
      tau -= J.row(2).transpose() * fz;
    }
  }
  for (const auto& j : model.joints()) {
    if (j.effort_limit <= 0.0) continue;
    const double ratio = std::abs(tau[j.idx_v]) / j.effort_limit;
    if (ratio > d.worst_effort_ratio) {
      d.worst_effort_ratio = ratio;
      d.worst_effort_joint = j.name;
    }
    if (ratio > kEffortError) {
      throw RobotNewError(d.urdf + ": joint '" + j.name + "' needs " + num(std::abs(tau[j.idx_v])) +
                          " N m to hold the nominal posture, its effort limit is " + num(j.effort_limit) +
                          " N m" + (d.feet.empty() ? "" : "; straighten the legs (a larger --crouch, 1 = straight)") +
                          " or raise <limit effort> in the URDF");
    }
    if (ratio > kEffortWarn) {
      d.notes.push_back("joint '" + j.name + "' uses " + num(100 * ratio, 2) + " % of its effort limit to hold the nominal posture");
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Files
// ---------------------------------------------------------------------------------------------
using Values = std::vector<std::pair<std::string, std::string>>;

std::string template_dir(const RobotNewOptions& o) {
  return o.template_dir.empty() ? std::string(RPC_SOURCE_DIR) + "/config/templates" : o.template_dir;
}

std::string fill(const RobotNewOptions& o, const std::string& name, const Values& v) {
  const std::string path = template_dir(o) + "/" + name;
  return render_template(read_file(path, "template"), v, path);
}

struct Output {
  std::string rel;  // relative to the config root
  std::string text;
};

}  // namespace

RobotKind parse_kind(const std::string& kind) {
  if (kind == "humanoid") return RobotKind::kHumanoid;
  if (kind == "quadruped") return RobotKind::kQuadruped;
  if (kind == "arm") return RobotKind::kArm;
  throw RobotNewError("--kind: expected humanoid, quadruped or arm, got '" + kind + "'");
}

const char* to_string(RobotKind kind) {
  return kind == RobotKind::kHumanoid ? "humanoid" : kind == RobotKind::kQuadruped ? "quadruped" : "arm";
}

std::string render_template(const std::string& text, const Values& values, const std::string& name) {
  std::map<std::string, std::string> v(values.begin(), values.end());
  std::istringstream in(text);
  std::string line, out;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::size_t first = line.find_first_not_of(' ');
    const bool block = first != std::string::npos && line.compare(first, 2, "{{") == 0 &&
                       line.size() >= 4 && line.compare(line.size() - 2, 2, "}}") == 0 &&
                       line.find("{{", first + 2) == std::string::npos;
    if (block) {
      const std::string key = line.substr(first + 2, line.size() - first - 4);
      const auto it = v.find(key);
      if (it == v.end()) throw RobotNewError(name + ": line " + std::to_string(line_no) + ": unknown placeholder {{" + key + "}}");
      std::istringstream vs(it->second);
      std::string vl;
      while (std::getline(vs, vl)) out += line.substr(0, first) + vl + "\n";
      continue;
    }
    std::string res;
    std::size_t pos = 0;
    while (true) {
      const std::size_t a = line.find("{{", pos);
      if (a == std::string::npos) break;
      const std::size_t b = line.find("}}", a + 2);
      if (b == std::string::npos) throw RobotNewError(name + ": line " + std::to_string(line_no) + ": unterminated {{");
      const std::string key = line.substr(a + 2, b - a - 2);
      const auto it = v.find(key);
      if (it == v.end()) throw RobotNewError(name + ": line " + std::to_string(line_no) + ": unknown placeholder {{" + key + "}}");
      if (it->second.find('\n') != std::string::npos) {
        throw RobotNewError(name + ": line " + std::to_string(line_no) + ": block placeholder {{" + key + "}} must stand alone on its line");
      }
      res += line.substr(pos, a - pos) + it->second;
      pos = b + 2;
    }
    out += res + line.substr(pos) + "\n";
  }
  return out;
}

DerivedRobot derive_robot(const RobotNewOptions& opt) {
  DerivedRobot d;
  d.kind = parse_kind(opt.kind);
  if (opt.urdf.empty()) throw RobotNewError("--urdf: missing (the robot's URDF file)");
  if (!exists(opt.urdf)) throw RobotNewError("--urdf: cannot open URDF file '" + opt.urdf + "'");
  d.urdf = absolute(opt.urdf);
  const bool legged = d.kind != RobotKind::kArm;
  std::unique_ptr<Model> mp;
  try {
    mp = std::make_unique<Model>(
        Model::from_urdf(d.urdf, legged ? rpc::model::BaseType::kFloating : rpc::model::BaseType::kFixed));
  } catch (const std::exception& e) {
    throw RobotNewError(std::string("--urdf: ") + e.what() + " (run `rpc robot check` on it for the fixes)");
  }
  const Model& model = *mp;
  Data data(model);
  const UrdfInfo u = read_urdf(d.urdf);
  d.base_link = model.bodies()[0].name;
  d.mass = model.total_mass();
  d.num_joints = static_cast<int>(model.joints().size());
  Eigen::VectorXd q = rpc::model::neutral_configuration(model);
  const KindPolicy& pol = policy(d.kind);
  d.couplings = derive_couplings(model, data, q);
  if (legged) {
    choose_feet(opt, model, data, q, u, d);
    nominal_legged(opt, model, data, q, d);
  } else {
    nominal_arm(model, q);
    choose_ee(opt, model, data, q, u, d);
  }
  // Round the posture as written, then measure with exactly those numbers.
  const int q0 = legged ? 7 : 0;
  for (const auto& j : model.joints()) {
    double& x = q[j.idx_q];
    x = std::round(x * 1e4) * 1e-4;
    if (x != 0.0 && !is_slave(model, d.couplings, model.joint_index(j.name))) d.nominal_posture.emplace_back(j.name, x);
  }
  (void)q0;
  apply_couplings(model, d.couplings, q);
  if (legged) {
    rpc::model::forward_kinematics(model, data, q);
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest, frames_z = 0.0;
    for (auto& f : d.feet) {
      f.pos_nominal = data.X_WF[model.frame_index(f.frame)].p;
      lowest = std::min(lowest, f.pos_nominal.z() - f.ground_height);
      highest = std::max(highest, f.pos_nominal.z() - f.ground_height);
      frames_z += f.pos_nominal.z() / static_cast<double>(d.feet.size());
    }
    if (highest - lowest > 2e-3) {
      d.notes.push_back("the feet are " + num(1e3 * (highest - lowest), 3) +
                        " mm apart in height in the nominal posture (legs of different lengths)");
    }
    const Eigen::Vector3d com = rpc::model::center_of_mass(model, data, q);
    d.base_height = -lowest;
    d.com_height = com.z() - frames_z;  // the controller stands the CoM this high over the foot frames
    // The CoM over the support polygon (the feet's bounding box is enough for a warning).
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (const auto& f : d.feet) {
      lo = lo.cwiseMin(f.pos_nominal.head<2>());
      hi = hi.cwiseMax(f.pos_nominal.head<2>());
    }
    if (d.kind == RobotKind::kQuadruped && ((com.head<2>() - lo).minCoeff() < 0.0 || (hi - com.head<2>()).minCoeff() < 0.0)) {
      d.notes.push_back("the CoM (" + num(com.x()) + ", " + num(com.y()) + ") is outside the feet's rectangle");
    }
  }
  check_efforts(model, data, q, d);
  // Mass-scaled numbers (KindPolicy).
  const double weight = d.mass * model.gravity().norm();
  auto round_to = [](double x, double step) { return std::max(step, std::round(x / step) * step); };
  d.joint_kp = round_to(pol.kp_per_kg * d.mass, 0.1);
  d.joint_kd = round_to(pol.kd_over_kp * d.joint_kp, 0.01);
  d.damping_kd = std::max(pol.damping_min, round_to(pol.damping_per_kg * d.mass, 0.05));
  if (legged) {
    const double per_foot = weight / pol.num_feet;
    d.max_fz = round_to(pol.max_fz_per_weight * weight, 1.0);
    d.force_on = round_to(pol.force_on_per_foot * per_foot, 0.1);
    d.force_off = round_to(pol.force_off_per_foot * per_foot, 0.1);
    d.contact_threshold = std::clamp(round_to(pol.threshold_per_foot * per_foot, 0.1), 1.0, 5.0);
  }
  return d;
}

GeneratedRobot generate_robot(const RobotNewOptions& opt, std::ostream& out) {
  const RobotKind kind = parse_kind(opt.kind);
  if (opt.name.empty()) throw RobotNewError("NAME: missing (the robot's name, e.g. `rpc robot new mydog ...`)");
  for (char c : opt.name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) {
      throw RobotNewError("NAME: '" + opt.name + "' may use letters, digits, '_' and '-' only (it names files)");
    }
  }
  GeneratedRobot g;
  g.derived = derive_robot(opt);
  const DerivedRobot& d = g.derived;
  const std::string root = absolute(opt.config_root.empty() ? std::string(RPC_SOURCE_DIR) : opt.config_root);
  const std::string& n = opt.name;
  const bool legged = kind != RobotKind::kArm;
  const UrdfInfo u = read_urdf(d.urdf);
  const bool reference = opt.reference_urdf || u.has_mesh;
  const std::string urdf_copy = "config/robots/" + n + "/" + n + ".urdf";

  // Values of the placeholders.
  std::string feet, contacts, foot_tasks, posture;
  for (const auto& f : d.feet) {
    if (f.point) {
      feet += "- {name: " + f.frame + ", frame: " + f.frame + ", type: point, ground_height: " + num(f.ground_height) + "}\n";
      contacts += "- {foot: " + f.frame + ", mu: 0.6, max_fz: " + num(d.max_fz) + "}\n";
    } else {
      feet += "- {name: " + f.frame + ", frame: " + f.frame + ", side: " + f.side + ", type: surface, half_length: " +
              num(f.half_length) + ", half_width: " + num(f.half_width) + ", ground_height: " + num(f.ground_height) + "}\n";
      contacts += "- {foot: " + f.frame + ", mu: 0.6, max_fz: " + num(d.max_fz) + "}\n";
      foot_tasks += "- {name: " + f.frame + "_pos, type: link_pos, frame: " + f.frame + ", kp: 300, kd: 30, weight: 100}\n";
      foot_tasks += "- {name: " + f.frame + "_ori, type: link_ori, frame: " + f.frame + ", kp: 300, kd: 30, weight: 100}\n";
    }
  }
  for (const auto& [joint, value] : d.nominal_posture) posture += joint + ": " + fixed(value) + "\n";
  std::string couplings;
  if (!d.couplings.empty()) {
    couplings = "couplings:   # passive rolling joints: each follows the parallel joint below it\n";
    for (const auto& c : d.couplings) {
      couplings += "  - {joint: " + c.slave + ", master: " + c.master + (c.ratio != 1.0 ? ", ratio: " + num(c.ratio) : "") + "}\n";
    }
  }
  if (posture.empty()) posture = "{}\n";
  std::string gripper;
  if (!d.gripper_joint.empty()) {
    gripper = "gripper_joint: " + d.gripper_joint + "\ngripper_open: " + num(d.gripper_open) +
              "\ngripper_closed: " + num(d.gripper_closed) + "\n";
  }
  double step_width = 0.0;
  if (d.feet.size() == 2) step_width = std::abs(d.feet[0].pos_nominal.y() - d.feet[1].pos_nominal.y());
  const double g_norm = 9.81;
  Values v{{"name", n},
           {"kind", to_string(kind)},
           {"urdf", reference ? d.urdf : n + ".urdf"},
           {"urdf_source", d.urdf},
           {"mass", num(d.mass)},
           {"num_joints", std::to_string(d.num_joints)},
           {"feet_rule", d.feet_rule},
           {"crouch", num(d.crouch)},
           {"base_height", fixed(d.base_height, 3)},
           {"com_height", fixed(d.com_height, 3)},
           {"imu_frame", d.base_link},
           {"torso_frame", d.base_link},
           {"feet", feet},
           {"nominal_posture", posture},
           {"couplings", couplings},
           {"damping_kd", num(d.damping_kd)},
           {"ee_frame", d.ee_frame},
           {"limit_margin", num(kLimitMargin)},
           {"foot_contact_threshold", num(d.contact_threshold)},
           {"weight_per_foot", d.feet.empty() ? "0" : num(d.mass * g_norm / static_cast<double>(d.feet.size()), 3)},
           {"force_on", num(d.force_on)},
           {"force_off", num(d.force_off)},
           {"num_feet", std::to_string(d.feet.size())},
           {"joint_kp", num(d.joint_kp)},
           {"joint_kd", num(d.joint_kd)},
           {"contacts", contacts},
           {"foot_tasks", foot_tasks},
           {"gripper", gripper},
           {"step_width", fixed(step_width, 3)}};
  auto with = [&](Values extra) {
    Values all = v;
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  };

  std::vector<Output> files;
  files.push_back({"config/robots/" + n + "/robot.yaml", fill(opt, legged ? "robot_legged.yaml" : "robot_arm.yaml", v)});
  for (const char* engine : {"mujoco", "ode"}) {
    const Values ev = with({{"engine", engine}, {"engine_title", std::string(engine) == "mujoco" ? "MuJoCo 2.2" : "ODE 0.16"}});
    files.push_back({"config/sim/" + n + "_" + engine + ".yaml", fill(opt, legged ? "sim_legged.yaml" : "sim_arm.yaml", ev)});
  }
  if (legged) files.push_back({"config/estimator/" + n + ".yaml", fill(opt, "estimator_legged.yaml", v)});
  files.push_back({"config/controller/" + n + ".yaml",
                   fill(opt, std::string("controller_") + to_string(kind) + ".yaml", v)});
  if (kind == RobotKind::kHumanoid) files.push_back({"config/planner/" + n + ".yaml", fill(opt, "planner_humanoid.yaml", v)});
  for (const char* engine : {"mujoco", "ode"}) {
    files.push_back({"config/launch/" + n + "_" + engine + ".yaml",
                     fill(opt, legged ? "launch_legged.yaml" : "launch_arm.yaml", with({{"engine", engine}}))});
  }
  if (!reference) files.push_back({urdf_copy, read_file(d.urdf, "--urdf")});

  // Nothing is written when any target exists (without --force).
  if (!opt.force) {
    std::string existing;
    int count = 0;
    for (const auto& f : files) {
      if (exists(root + "/" + f.rel)) {
        existing += (count++ ? ", " : "") + root + "/" + f.rel;
      }
    }
    if (count > 0) {
      throw RobotNewError("refusing to overwrite " + existing + " (" + std::to_string(count) +
                          " existing file" + (count > 1 ? "s" : "") + "; pass --force to overwrite, nothing was written)");
    }
  }
  for (const auto& f : files) {
    const std::string path = root + "/" + f.rel;
    mkdirs(path.substr(0, path.find_last_of('/')));
    write_file(path, f.text);
    g.files.push_back(path);
  }

  // Load everything back through the processes' own loaders, from the config root (process
  // configs name the robot `robot: NAME`, found as config/robots/NAME/robot.yaml from there).
  if (opt.validate) {
    char cwd[PATH_MAX];
    const bool have_cwd = ::getcwd(cwd, sizeof(cwd)) != nullptr;
    if (::chdir(root.c_str()) != 0) throw RobotNewError("cannot enter the config root '" + root + "'");
    std::string current;
    try {
      current = "config/robots/" + n + "/robot.yaml";
      const rpc::robot::RobotDescription robot = rpc::robot::load_robot(current);
      for (const char* engine : {"mujoco", "ode"}) {
        current = "config/sim/" + n + "_" + engine + ".yaml";
        const rpc::config::Config sc = rpc::config::Config::load(current);
        rpc::robot::load_robot_of(sc);
        rpc::sim::load_sim_config(sc, robot);
      }
      if (legged) {
        current = "config/estimator/" + n + ".yaml";
        rpc::estimation::load_estimator_config(current);
      }
      current = "config/controller/" + n + ".yaml";
      const auto cc = rpc::controller::load_controller_config(current);
      rpc::controller::ControlArchitecture arch(cc);
      if (kind == RobotKind::kHumanoid) {
        current = "config/planner/" + n + ".yaml";
        rpc::planner::load_planner_config(current);
      }
      for (const char* engine : {"mujoco", "ode"}) {
        current = "config/launch/" + n + "_" + engine + ".yaml";
        const rpc::config::Config lc = rpc::config::Config::load(current);
        for (const auto& p : lc.list("processes")) {
          const auto args = p.get_vector<std::string>("args");
          for (std::size_t i = 0; i + 1 < args.size(); ++i) {
            if (args[i] == "--config" && !exists(args[i + 1])) p.fail("args", "no file " + args[i + 1]);
          }
        }
      }
    } catch (const std::exception& e) {
      if (have_cwd) (void)::chdir(cwd);
      throw RobotNewError("the generated " + root + "/" + current + " does not load: " + e.what());
    }
    if (have_cwd) (void)::chdir(cwd);
  }

  out << "rpc robot new " << n << " (" << to_string(kind) << ") from " << d.urdf << "\n";
  out << "  mass " << num(d.mass) << " kg, " << d.num_joints << " joints, base link " << d.base_link << "\n";
  if (legged) {
    out << "  feet (" << d.feet_rule << "):";
    for (const auto& f : d.feet) {
      out << " " << f.frame << (f.point ? " (point, r " + num(f.ground_height) + ")" : " (sole " + num(2 * f.half_length) + " x " + num(2 * f.half_width) + ")");
    }
    out << "\n  nominal posture: legs at " << num(d.crouch) << " of their height; base " << fixed(d.base_height, 3)
        << " m over the ground, CoM " << fixed(d.com_height, 3) << " m over the feet\n";
  } else {
    out << "  end effector " << d.ee_frame << (d.gripper_joint.empty() ? "" : ", gripper " + d.gripper_joint) << "\n";
  }
  out << "  gains: joint kp " << num(d.joint_kp) << " kd " << num(d.joint_kd) << ", damping " << num(d.damping_kd);
  if (legged) out << ", max_fz " << num(d.max_fz) << " N";
  out << "; hardest joint " << d.worst_effort_joint << " at " << num(100 * d.worst_effort_ratio, 2) << " % of its effort\n";
  if (reference) out << "  the URDF is referenced where it is" << (u.has_mesh ? " (it has meshes with relative paths)" : "") << "\n";
  for (const auto& note : d.notes) out << "  WARNING: " << note << "\n";
  out << "wrote:\n";
  for (const auto& f : g.files) out << "  " << f << "\n";
  if (root == absolute(std::string(RPC_SOURCE_DIR))) {
    out << "run: ./rpc up " << n << "_mujoco   (or " << n << "_ode)\n";
  } else {
    out << "run (paths are relative to the config root): cd " << root << " && rpc_supervisor up " << n
        << "_mujoco --launch-dir " << root << "/config/launch\n";
  }
  return g;
}

}  // namespace rpc::tools
