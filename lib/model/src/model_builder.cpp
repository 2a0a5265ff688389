// URDF -> rpc::model::Model (urdfdom parsing, fixed-joint merging, checks).
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rpc/model/model.hpp"

namespace rpc::model {

namespace {

SE3 to_se3(const urdf::Pose& pose) {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
  pose.rotation.getQuaternion(x, y, z, w);
  const Eigen::Quaterniond quat(w, x, y, z);
  return {quat.normalized().toRotationMatrix(),
          Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z)};
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("rpc::model: cannot open URDF file '" + path + "'");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Order of appearance of every <joint name="..."> in the file text, so that the
/// tree is traversed in file order (urdfdom stores children sorted by name).
std::map<std::string, int> joint_file_order(const std::string& text) {
  std::map<std::string, int> order;
  const std::regex re("<joint\\b[^>]*\\bname\\s*=\\s*\"([^\"]*)\"");
  int k = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it) {
    order.emplace((*it)[1].str(), k++);
  }
  return order;
}

const char* joint_kind(const urdf::Joint& joint) {
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FIXED:
      return "fixed";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    default:
      return "unknown";
  }
}

std::string num(double x) {
  std::ostringstream os;
  os.precision(9);
  os << x;
  return os.str();
}

}  // namespace

/// Builds a Model; a friend of Model so it can fill the private members.
class ModelBuilder {
 public:
  ModelBuilder(const std::string& path, BaseType base) : path_(path), base_(base) {}

  Model build() {
    const std::string text = read_file(path_);
    order_ = joint_file_order(text);
    urdf_ = urdf::parseURDF(text);
    if (!urdf_) {
      throw std::runtime_error("rpc::model: urdfdom failed to parse URDF '" + path_ +
                               "' (invalid XML, missing parent/child link, or a link with two "
                               "parents, i.e. a closed loop)");
    }
    const auto root = urdf_->getRoot();
    if (!root) {
      throw std::runtime_error("rpc::model: URDF '" + path_ + "' has no root link");
    }
    model_.name_ = urdf_->getName();
    model_.urdf_path_ = path_;
    model_.floating_ = base_ == BaseType::kFloating;
    add_root(root);
    visit_children(root, 0, SE3());
    check_masses();
    resolve_couplings();
    finish();
    return std::move(model_);
  }

 private:
  std::string where(const std::string& kind, const std::string& name) const {
    return "URDF '" + path_ + "', " + kind + " '" + name + "'";
  }

  void add_root(const urdf::LinkConstSharedPtr& root) {
    Body body;
    body.name = root->name;
    body.parent = -1;
    if (model_.floating_) {
      body.joint_type = JointType::kFree;
      body.nv = 6;
      nq_ = 7;
      nv_ = 6;
    } else {
      body.joint_type = JointType::kWeld;
    }
    model_.bodies_.push_back(body);
    body_joint_.push_back(nullptr);
    body_has_inertial_.push_back(false);
    add_link_inertia(root, 0, SE3());
    add_frame(root->name, 0, SE3());
  }

  /// Positive definite and a + b >= c for the principal moments (relative
  /// tolerance 1e-9: MuJoCo refuses what fails the exact test).
  void check_inertia(const urdf::Link& link) const {
    const urdf::Inertial& in = *link.inertial;
    const std::string values = "mass " + num(in.mass) + ", ixx " + num(in.ixx) + ", iyy " +
                               num(in.iyy) + ", izz " + num(in.izz) + ", ixy " + num(in.ixy) +
                               ", ixz " + num(in.ixz) + ", iyz " + num(in.iyz);
    if (!std::isfinite(in.mass) || in.mass < 0.0) {
      throw std::runtime_error("rpc::model: " + where("link", link.name) +
                               ": <inertial> has a negative or non-finite mass (" + values + ")");
    }
    if (in.mass == 0.0) return;  // massless link: its inertia is ignored
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I.allFinite()) {
      throw std::runtime_error("rpc::model: " + where("link", link.name) +
                               ": <inertia> has a non-finite entry (" + values + ")");
    }
    const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    const std::string moments =
        "principal moments " + num(e[0]) + ", " + num(e[1]) + ", " + num(e[2]);
    if (!(e[0] > 0.0)) {
      throw std::runtime_error("rpc::model: " + where("link", link.name) +
                               ": <inertia> is not positive definite (" + values + "; " +
                               moments + "); every moment about a principal axis must be > 0");
    }
    if (e[0] + e[1] < e[2] * (1.0 - 1e-9)) {
      throw std::runtime_error(
          "rpc::model: " + where("link", link.name) +
          ": <inertia> violates the triangle inequality (" + values + "; " + moments + ": " +
          num(e[0]) + " + " + num(e[1]) + " < " + num(e[2]) +
          "); no rigid body has it (MuJoCo refuses it): fix the URDF values, e.g. from the "
          "link's geometry");
    }
  }

  /// Adds the link's inertia (link frame placed at X_BL in body b) to body b.
  void add_link_inertia(const urdf::LinkConstSharedPtr& link, int b, const SE3& X_BL) {
    if (!link->inertial) return;
    check_inertia(*link);
    body_has_inertial_[b] = true;
    if (link->inertial->mass <= 0.0) return;
    const urdf::Inertial& in = *link->inertial;
    Eigen::Matrix3d I_c;
    I_c << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const SE3 X_LI = to_se3(in.origin);
    const SE3 X_BI = X_BL * X_LI;
    const Inertia Y_new = Inertia::from_com(in.mass, X_BI.p, X_BI.R * I_c * X_BI.R.transpose());
    Body& body = model_.bodies_[b];
    Inertia Y =
        body.mass > 0.0 ? Inertia::from_com(body.mass, body.com_B, body.I_com_B) : Inertia();
    Y += Y_new;
    body.mass = Y.m;
    body.com_B = Y.com();
    body.I_com_B = Y.inertia_about_com();
  }

  void add_frame(const std::string& name, int b, const SE3& X_BF) {
    model_.frames_.push_back(Frame{name, b, X_BF, X_BF.R == Eigen::Matrix3d::Identity()});
  }

  std::vector<urdf::JointSharedPtr> ordered_children(const urdf::LinkConstSharedPtr& link) const {
    std::vector<urdf::JointSharedPtr> js = link->child_joints;
    auto rank = [this](const urdf::JointSharedPtr& j) {
      const auto it = order_.find(j->name);
      return it == order_.end() ? std::numeric_limits<int>::max() : it->second;
    };
    std::stable_sort(js.begin(), js.end(),
                     [&](const auto& a, const auto& c) { return rank(a) < rank(c); });
    return js;
  }

  /// Depth-first traversal. `b` is the body the link is part of, X_BL the
  /// link frame in that body.
  void visit_children(const urdf::LinkConstSharedPtr& link, int b, const SE3& X_BL) {
    for (const auto& joint : ordered_children(link)) {
      const urdf::LinkConstSharedPtr child = urdf_->getLink(joint->child_link_name);
      if (!child) {
        throw std::runtime_error("rpc::model: " + where("joint", joint->name) +
                                 " has a missing child link '" + joint->child_link_name + "'");
      }
      const auto [seen, first_visit] = reached_by_.emplace(child->name, joint->name);
      if (!first_visit) {
        throw std::runtime_error("rpc::model: " + where("link", child->name) +
                                 " is the child of joints '" + seen->second + "' and '" +
                                 joint->name + "' (closed kinematic loop, not supported)");
      }
      const SE3 X_BJ = X_BL * to_se3(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::FIXED) {
        add_link_inertia(child, b, X_BJ);
        add_frame(child->name, b, X_BJ);
        visit_children(child, b, X_BJ);
        continue;
      }
      const int child_body = add_moving_joint(*joint, child, b, X_BJ);
      visit_children(child, child_body, SE3());
    }
  }

  int add_moving_joint(const urdf::Joint& joint, const urdf::LinkConstSharedPtr& child, int parent,
                       const SE3& X_PJ) {
    check_joint(joint);
    Body body;
    body.name = child->name;
    body.parent = parent;
    body.joint_type =
        joint.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
    body.X_PJ = X_PJ;
    Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (axis.norm() < 1e-12) {
      throw std::runtime_error("rpc::model: " + where("joint", joint.name) + " has a zero axis");
    }
    body.axis = axis.normalized();
    for (int k = 0; k < 3; ++k) {
      if (std::abs(std::abs(body.axis[k]) - 1.0) == 0.0) {
        body.axis_index = k;
        body.axis_sign = body.axis[k] > 0.0 ? 1.0 : -1.0;
      }
    }
    body.joint_rotation_identity = X_PJ.R == Eigen::Matrix3d::Identity();
    body.idx_q = nq_;
    body.idx_v = nv_;
    body.nv = 1;
    body.joint = static_cast<int>(model_.joints_.size());
    model_.bodies_.push_back(body);
    body_joint_.push_back(&joint);
    body_has_inertial_.push_back(false);
    const int b = static_cast<int>(model_.bodies_.size()) - 1;
    if (joint.mimic) mimics_.push_back(&joint);

    Joint j;
    j.name = joint.name;
    j.type = body.joint_type;
    j.body = b;
    j.idx_q = nq_;
    j.idx_v = nv_;
    const double inf = std::numeric_limits<double>::infinity();
    j.lower = -inf;
    j.upper = inf;
    if (joint.limits) {
      j.velocity_limit = joint.limits->velocity;
      j.effort_limit = joint.limits->effort;
      if (joint.type != urdf::Joint::CONTINUOUS) {
        j.lower = joint.limits->lower;
        j.upper = joint.limits->upper;
      }
    }
    model_.joints_.push_back(j);
    ++nq_;
    ++nv_;
    add_link_inertia(child, b, SE3());
    add_frame(child->name, b, SE3());
    return b;
  }

  void check_joint(const urdf::Joint& joint) const {
    if (joint.type == urdf::Joint::FLOATING || joint.type == urdf::Joint::PLANAR) {
      throw std::runtime_error(
          "rpc::model: " + where("joint", joint.name) +
          " is floating/planar; only the root may float (BaseType::kFloating)");
    }
    if (joint.type != urdf::Joint::REVOLUTE && joint.type != urdf::Joint::CONTINUOUS &&
        joint.type != urdf::Joint::PRISMATIC) {
      throw std::runtime_error("rpc::model: " + where("joint", joint.name) +
                               " has an unsupported joint type");
    }
  }

  /// After every fixed link is merged: each moving body needs mass itself or in
  /// a descendant body; the whole robot needs mass.
  void check_masses() const {
    const auto& bodies = model_.bodies_;
    std::vector<double> subtree(bodies.size(), 0.0);
    for (int b = static_cast<int>(bodies.size()) - 1; b >= 0; --b) {
      subtree[b] += bodies[b].mass;
      if (bodies[b].parent >= 0) subtree[bodies[b].parent] += subtree[b];
    }
    for (std::size_t b = 1; b < bodies.size(); ++b) {
      if (subtree[b] > 0.0) continue;
      const urdf::Joint& j = *body_joint_[b];
      throw std::runtime_error(
          "rpc::model: " + where("link", bodies[b].name) + " (joint '" + j.name + "', " +
          joint_kind(j) + ") " +
          (body_has_inertial_[b] ? "has zero mass" : "has no <inertial>") +
          " and carries no link with mass: give it a mass (e.g. <inertial><mass "
          "value=\"0.01\"/><inertia ixx=\"1e-6\" iyy=\"1e-6\" izz=\"1e-6\" ixy=\"0\" "
          "ixz=\"0\" iyz=\"0\"/></inertial>) or make its joint fixed");
    }
    if (!(subtree[0] > 0.0)) {
      throw std::runtime_error("rpc::model: URDF '" + path_ +
                               "' has no link with positive mass (no <inertial> anywhere)");
    }
  }

  /// <mimic> -> JointCoupling. The master must be a moving joint that does not
  /// mimic another one itself (compose the two instead).
  void resolve_couplings() {
    for (const urdf::Joint* j : mimics_) {
      const urdf::JointMimic& mimic = *j->mimic;
      const auto is_joint = [&](const Joint& mj) { return mj.name == mimic.joint_name; };
      const auto& joints = model_.joints_;
      if (std::none_of(joints.begin(), joints.end(), is_joint)) {
        const auto master = urdf_->getJoint(mimic.joint_name);
        throw std::runtime_error(
            "rpc::model: " + where("joint", j->name) + " has <mimic joint=\"" +
            mimic.joint_name + "\">, but " +
            (master ? "that joint is fixed: remove the <mimic> or make '" + j->name + "' fixed"
                    : std::string("there is no such joint")));
      }
      const auto chained = std::find_if(mimics_.begin(), mimics_.end(), [&](const urdf::Joint* o) {
        return o->name == mimic.joint_name;
      });
      if (chained != mimics_.end()) {
        const urdf::JointMimic& m2 = *(*chained)->mimic;
        throw std::runtime_error(
            "rpc::model: " + where("joint", j->name) + " mimics '" + mimic.joint_name +
            "', which mimics '" + m2.joint_name + "' itself: make '" + j->name + "' mimic '" +
            m2.joint_name + "' directly (multiplier " + num(mimic.multiplier * m2.multiplier) +
            ", offset " + num(mimic.multiplier * m2.offset + mimic.offset) + ")");
      }
      if (mimic.joint_name == j->name) {
        throw std::runtime_error("rpc::model: " + where("joint", j->name) + " mimics itself");
      }
      model_.couplings_.emplace_back(j->name, mimic.joint_name, mimic.multiplier, mimic.offset);
    }
  }

  void finish() {
    model_.nq_ = nq_;
    model_.nv_ = nv_;
    model_.dof_body_.assign(nv_, 0);
    model_.dof_parent_.assign(nv_, -1);
    double mass = 0.0;
    std::vector<int> last_dof(model_.bodies_.size(), -1);  // deepest dof on the path to b
    for (int b = 0; b < static_cast<int>(model_.bodies_.size()); ++b) {
      const Body& body = model_.bodies_[b];
      int prev = body.parent >= 0 ? last_dof[body.parent] : -1;
      for (int k = 0; k < body.nv; ++k) {
        model_.dof_body_[body.idx_v + k] = b;
        model_.dof_parent_[body.idx_v + k] = prev;
        prev = body.idx_v + k;
      }
      last_dof[b] = prev;
      mass += body.mass;
    }
    model_.total_mass_ = mass;
    const Body& root = model_.bodies_[0];
    if (root.joint_type == JointType::kWeld && root.mass > 0.0) {
      const SE3& X = root.X_PJ;  // the root's world pose
      model_.root_Y_W_ =
          Inertia::from_com(root.mass, X.act_point(root.com_B), X.R * root.I_com_B * X.R.transpose());
    }
    for (Body& body : model_.bodies_) {
      const Eigen::Matrix3d& I = body.I_com_B;
      body.inertia_diagonal = I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 2) == 0.0 &&
                              I(1, 0) == 0.0 && I(2, 0) == 0.0 && I(2, 1) == 0.0;
    }
  }

  std::string path_;
  BaseType base_;
  urdf::ModelInterfaceSharedPtr urdf_;
  std::map<std::string, int> order_;
  std::map<std::string, std::string> reached_by_;  ///< link -> joint that reached it
  std::vector<const urdf::Joint*> body_joint_;      ///< per body: its URDF joint (root: null)
  std::vector<bool> body_has_inertial_;             ///< per body: a merged link has <inertial>
  std::vector<const urdf::Joint*> mimics_;          ///< moving joints with <mimic>
  Model model_;
  int nq_ = 0;
  int nv_ = 0;
};

Model Model::from_urdf(const std::string& urdf_path, BaseType base) {
  return ModelBuilder(urdf_path, base).build();
}

namespace {
template <typename T>
int find_by_name(const std::vector<T>& items, const std::string& name, const char* kind,
                 const std::string& urdf_path) {
  for (int i = 0; i < static_cast<int>(items.size()); ++i) {
    if (items[i].name == name) return i;
  }
  throw std::runtime_error(std::string("rpc::model: no ") + kind + " named '" + name +
                           "' in model from URDF '" + urdf_path + "'");
}
}  // namespace

int Model::body_index(const std::string& link_name) const {
  return find_by_name(bodies_, link_name, "body (moving link)", urdf_path_);
}
int Model::joint_index(const std::string& joint_name) const {
  return find_by_name(joints_, joint_name, "joint", urdf_path_);
}
int Model::frame_index(const std::string& frame_name) const {
  return find_by_name(frames_, frame_name, "frame", urdf_path_);
}

Model Model::with_gravity(const Eigen::Vector3d& gravity_W) const {
  Model copy = *this;
  copy.gravity_W_ = gravity_W;
  return copy;
}

}  // namespace rpc::model

namespace rpc::model {

std::vector<JointCoupling> merge_couplings(const Model& model,
                                           const std::vector<JointCoupling>& extra) {
  std::vector<JointCoupling> out = model.couplings();
  const auto fail = [&](const JointCoupling& c, const std::string& what) {
    return std::runtime_error("rpc::model: URDF '" + model.urdf_path() + "', coupling (slave '" +
                              c.slave + "', master '" + c.master + "'): " + what);
  };
  for (const JointCoupling& c : extra) {
    for (const std::string* name : {&c.slave, &c.master}) {
      model.joint_index(*name);  // throws naming the joint and the URDF
    }
    if (c.slave == c.master) throw fail(c, "a joint cannot be coupled to itself");
    const auto same_slave = std::find_if(out.begin(), out.end(),
                                         [&](const JointCoupling& o) { return o.slave == c.slave; });
    if (same_slave != out.end()) {
      if (!(*same_slave == c)) {
        throw fail(c, "the slave is already coupled to '" + same_slave->master + "' (ratio " +
                          num(same_slave->ratio) + ", offset " + num(same_slave->offset) + ")");
      }
      continue;
    }
    out.push_back(c);
  }
  for (const JointCoupling& c : out) {
    for (const JointCoupling& o : out) {
      if (o.master == c.slave) throw fail(c, "the slave is also the master of '" + o.slave + "'");
    }
  }
  return out;
}

}  // namespace rpc::model
