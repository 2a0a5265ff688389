// Immutable kinematic/dynamic model of a robot, built once from a URDF.
//
// Generalized coordinates (the convention the whole project uses):
//   Floating base (BaseType::kFloating):
//     q = [p_WB (3), quat_WB (4, order w, x, y, z), joint positions (nq - 7)]
//     v = [v_WB_W (3): linear velocity of the base-link origin, WORLD frame,
//          w_WB_B (3): angular velocity of the base link, BASE (local) frame,
//          joint rates (nv - 6)]
//     This is exactly MuJoCo's free-joint qpos/qvel layout, so q/v copy 1:1 to
//     and from MuJoCo (after mapping joints by name). a = dv/dt componentwise.
//   Fixed base (BaseType::kFixed): the root link is welded to the world at the
//     identity; q = joint positions, v = joint rates.
//   Joints appear in depth-first order of the URDF tree (children in URDF file
//   order); use joint_index()/idx_q/idx_v rather than assuming an order.
//   Revolute and continuous joints: q in rad (continuous: one angle, not cos/sin),
//   prismatic: q in m. The axis is the URDF axis (normalized) in the joint frame.
//
// Bodies: every URDF link connected to its parent by a moving joint (and the root)
// is a body. Links attached by fixed joints are merged into their parent body:
// their inertia is added to it and they are kept as named frames with a constant
// placement X_BF. Every URDF link (merged or not) is a frame with its own name.
//
// Couplings: a URDF <mimic> makes its joint the slave of a JointCoupling
// (joint_coupling.hpp). The slave stays a degree of freedom here (M, nle and the
// Jacobians are those of the open tree, as MuJoCo's); couplings() lists them for
// the simulators and the controllers, which impose q_slave = ratio q_master + offset.
//
// Mass: a body's mass is that of its link plus every link merged into it by
// fixed joints (checked after merging). A moving body may be massless when some
// descendant body has mass (e.g. the middle link of a 2-DoF joint); a massless
// moving leaf is an error. For a fixed base the welded root is a body too: its
// mass counts in total_mass(), com_W and J_com (the whole robot's CoM; the root's
// Jacobian columns are zero since it never moves). This is MuJoCo's subtree_com of
// the root body and Pinocchio's com with the root inertia on the universe.
//
// Units SI. Gravity defaults to (0, 0, -9.81) m/s^2 in the world frame.
// Thread safety: a Model is immutable after construction and may be shared
// between threads; each thread owns its own Data.
#pragma once

#include <string>
#include <vector>

#include "rpc/model/joint_coupling.hpp"
#include "rpc/model/spatial.hpp"

namespace rpc::model {

enum class BaseType { kFloating, kFixed };

enum class JointType {
  kFree,       ///< 6-DoF floating base (root only): nq = 7, nv = 6
  kRevolute,   ///< URDF revolute or continuous: nq = nv = 1
  kPrismatic,  ///< URDF prismatic: nq = nv = 1
  kWeld        ///< fixed-base root welded to the world: nq = nv = 0
};

/// One rigid body of the kinematic tree (bodies are in topological order:
/// parent < child).
struct Body {
  std::string name;  ///< URDF link name
  int parent = -1;   ///< parent body index, -1 for the root (world)
  JointType joint_type = JointType::kWeld;
  int joint = -1;  ///< index into Model::joints(), -1 for kFree/kWeld roots
  SE3 X_PJ;        ///< joint frame in the parent body frame (body frame at q = 0)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();    ///< unit joint axis, joint frame
  int idx_q = 0;                                      ///< first coordinate in q
  int idx_v = 0;                                      ///< first coordinate in v
  int nv = 0;                                         ///< dofs of the joint (0, 1 or 6)
  double mass = 0.0;                                  ///< mass including merged fixed links [kg]
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();    ///< CoM in body frame [m]
  Eigen::Matrix3d I_com_B = Eigen::Matrix3d::Zero();  ///< inertia about CoM, body axes
  // Derived at build time for the algorithms (not URDF data):
  int axis_index = -1;  ///< 0/1/2 when axis = axis_sign * unit x/y/z, else -1
  double axis_sign = 1.0;
  bool joint_rotation_identity = false;  ///< X_PJ.R == identity (exactly)
  bool inertia_diagonal = false;         ///< I_com_B is diagonal (exactly)
};

/// One actuated/passive 1-DoF joint (the free joint is not listed here).
struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  int body = -1;  ///< child body moved by this joint
  int idx_q = 0;
  int idx_v = 0;
  double lower = 0.0;  ///< position limits (continuous: -inf, +inf)
  double upper = 0.0;
  double velocity_limit = 0.0;
  double effort_limit = 0.0;  ///< 0 marks a passive joint (e.g. the proximal rolling knee)
};

/// A named frame rigidly attached to a body (every URDF link is one).
struct Frame {
  std::string name;
  int body = -1;
  SE3 X_BF;  ///< frame placement in its body frame
  bool rotation_identity = false;  ///< derived: X_BF.R == identity (exactly)
};

class Model {
 public:
  /// Parses `urdf_path` with urdfdom. Throws std::runtime_error naming the file
  /// and the offending element (and the fix where there is one) for: unreadable
  /// or invalid file, floating/planar joints below the root, a moving leaf link
  /// without mass (after merging its fixed children), a negative mass, an inertia
  /// that is not positive definite or violates the triangle inequality
  /// (principal moments a + b >= c, relative tolerance 1e-9), a <mimic> naming an
  /// unknown, fixed or itself mimicking joint, zero axes, and non-tree structures.
  static Model from_urdf(const std::string& urdf_path, BaseType base);

  const std::string& name() const { return name_; }
  const std::string& urdf_path() const { return urdf_path_; }
  bool floating_base() const { return floating_; }
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<Frame>& frames() const { return frames_; }
  /// Couplings declared by <mimic> in the URDF (model joint order of the slaves).
  const std::vector<JointCoupling>& couplings() const { return couplings_; }
  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  int num_frames() const { return static_cast<int>(frames_.size()); }
  /// Body owning each velocity coordinate (size nv).
  const std::vector<int>& dof_body() const { return dof_body_; }
  /// Per velocity coordinate: the previous coordinate on its path to the root
  /// (the dof before it in the same joint, else the last dof of the nearest
  /// ancestor body with dofs), -1 at the root. Ancestor dofs of i: i,
  /// dof_parent()[i], dof_parent()[dof_parent()[i]], ...
  const std::vector<int>& dof_parent() const { return dof_parent_; }
  const Eigen::Vector3d& gravity() const { return gravity_W_; }
  /// Fixed base: the welded root's spatial inertia in the world (constant; derived).
  const Inertia& welded_root_inertia_W() const { return root_Y_W_; }
  double total_mass() const { return total_mass_; }

  /// Index lookup; throw std::runtime_error naming the missing element and the URDF.
  int body_index(const std::string& link_name) const;
  int joint_index(const std::string& joint_name) const;
  int frame_index(const std::string& frame_name) const;

  /// A copy with a different gravity vector (e.g. to match a simulator option).
  Model with_gravity(const Eigen::Vector3d& gravity_W) const;

 private:
  friend class ModelBuilder;
  Model() = default;

  std::string name_;
  std::string urdf_path_;
  bool floating_ = false;
  int nq_ = 0;
  int nv_ = 0;
  std::vector<Body> bodies_;
  std::vector<Joint> joints_;
  std::vector<Frame> frames_;
  std::vector<JointCoupling> couplings_;
  std::vector<int> dof_body_;
  std::vector<int> dof_parent_;
  Eigen::Vector3d gravity_W_ = Eigen::Vector3d(0.0, 0.0, -9.81);
  double total_mass_ = 0.0;
  Inertia root_Y_W_;
};

}  // namespace rpc::model

namespace rpc::model {

/// The URDF couplings of `model` followed by those of `extra` (e.g. a
/// simulator's rolling knees) that the URDF does not declare. Throws
/// std::runtime_error naming the URDF and the joint when a name is not a 1-DoF
/// joint of the model, a joint is coupled to itself, a slave is also a master, or
/// one slave is given twice with different master/ratio/offset.
std::vector<JointCoupling> merge_couplings(const Model& model,
                                           const std::vector<JointCoupling>& extra);

}  // namespace rpc::model
