// OdeBackend: PhysicsBackend on the Open Dynamics Engine 0.16 (double precision).
//
// Construction (allocates; throws std::runtime_error naming the URDF and the
// element on any problem):
//  - Kinematic tree, masses, inertias, joint frames and axes from rpc::model
//    (Model::from_urdf); collision geometry from the URDF's <collision>
//    elements (urdfdom; <visual> is never used): box / cylinder / sphere
//    primitives, and <mesh> (STL, OBJ, DAE, path resolution in urdf_mesh.hpp)
//    as an ODE trimesh. Links merged by fixed joints bring their geoms to their
//    parent body. A massless body (a link between two joints, allowed by
//    rpc::model) gets kMasslessBodyMass * total mass, radius of gyration 1 cm.
//  - One ODE body per rpc::model body. The ODE body frame sits at the body's
//    CoM with the LINK's axes (so the URDF inertia about the CoM is used as-is);
//    the link origin is p_link = p_com - R_WB com_B.
//  - Revolute/continuous joints -> dHinge, prismatic -> dSlider, created at
//    q = 0, so ODE's angle/position zero is the URDF zero, except for a hinge
//    whose range reaches beyond ODE's (-pi, pi] angle: its ODE zero is put at
//    the middle of the range, so its stops are exact for ranges below 2 pi.
//    Joint stops at the URDF limits (finite limits only, not on passive
//    coupled joints). Fixed base: the root is welded to the world by
//    construction: it is NOT an ODE body and its children's joints attach to
//    the static world (exact, no fixed-joint drift); its geoms do not collide.
//  - Viscous joint damping d (spec.joint_damping) and armature a
//    (spec.joint_armature, reflected rotor inertia) share the joint's motor
//    row: before each step its target velocity is a qd / (a + h d) and its CFM
//    h / (a + h d), so the row force is -a (qd+ - qd) / h - d qd+ (qd+ the
//    rate after the step). The step then solves (M + diag(a) + h diag(d))
//    (v+ - v) / h = ..., as MuJoCo's Euler step with dof_armature and
//    dof_damping does: both engines simulate the same rotor inertia, and the
//    damping is implicit (unconditionally stable). Without armature the row is
//    static (target 0, CFM 1/d). Every joint, passive ones included. The row
//    is off while the joint is at a stop (ODE would apply its full FMax
//    explicitly there); the stop row holds the joint.
//  - Couplings q_slave = ratio q_master + offset (URDF <mimic> and
//    spec.coupled, see physics_backend.hpp): one ODE transmission joint each,
//    a hard velocity constraint solved with the other constraints, with ODE's
//    phase-error correction holding the position relation it was built at.
//    Two revolute joints with parallel axes are supported when their bodies
//    are siblings (the transmission joins the two child bodies) or consecutive
//    (the rolling knee: the slave's parent and the master's child): meshing
//    gears centred on the two axes with radii r_master / r_slave = |ratio| when
//    the gears turn opposite ways, a chain drive when they turn the same way.
//    Anything else (prismatic joints, skew axes, joints apart in the tree) is
//    refused at construction with the reason: ODE's joints connect two bodies,
//    and e.g. two parallel prismatic fingers need three.
//  - Ground: plane z = 0, plus spec.terrain's static boxes. Robot geoms collide only with the
//    ground and the terrain (no self-collision), dCollide with up to kMaxContactsPerGeom points
//    per geom and ground piece (terrain boxes whose bounding box the geom's misses are skipped).
//    Contacts: friction pyramid (dContactApprox1), mu = spec.ground_friction,
//    soft normal: spring kContactStiffness per point, damper kContactDamping
//    per point, turned into ERP/CFM for spec.timestep (contact_erp/cfm below).
//  - After construction the robot is in its neutral posture (joints 0 clamped
//    into their limits) with the base at the world origin: call set_state()
//    to place it before stepping. Units SI, frames as in physics_backend.hpp.
//
// Stepping: dWorldStep (direct Dantzig LCP). dWorldQuickStep (PGS) was tried
// and rejected: with these robots' mass ratios (~190:1) and stiff joint PD it
// diverges, and it trips the transmission joint's phase assertion.
// Readings (valid after set_state or step):
//  - joint_state: hinge angle (ODE's (-pi, pi] angle unwrapped step by step,
//    so continuous joints and limits beyond pi work) / rate; slider position /
//    rate (rate computed from the bodies: dJointGetSliderPositionRate ignores
//    the pair's rotation). Hinge stops of ranges wider than 2 pi are clamped.
//  - base_state: root link origin pose and twist (world frame).
//  - imu: accelerometer = R_WI^T (a_W - g_W) with a_W the finite difference of
//    the IMU point's world velocity over the last step (first order in dt);
//    right after set_state a_W = 0 is assumed. Without an IMU frame in the URDF
//    a fixed-base robot uses its root link frame (floating base: throws).
//  - feet: contact = at least one ground contact point on the foot's body;
//    wrench from the contact joints' dJointFeedback (the constraint forces of
//    the last step), summed about the sole origin, in the sole frame.
// Threading: one backend per thread; construct, step and destroy on the same
// thread (ODE keeps per-thread collision data). Construction/destruction of
// backends must not race (dInitODE2/dCloseODE: ODE 0.16 counts nested calls).
// Real-time safety: step() and the readings do not allocate (a test proves
// it) provided the output vectors are pre-sized: joint_state() q/qd to
// num_joints(), feet() `out` to foot_frames.size() (otherwise they are resized
// once). set_state() re-creates the transmission joints (allocates).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "rpc/model/data.hpp"
#include "rpc/model/model.hpp"
#include "rpc/sim/physics_backend.hpp"

// Opaque ODE handles (ODE's dWorldID etc. are pointers to these structs).
struct dxWorld;
struct dxBody;
struct dxJoint;
struct dxJointGroup;
struct dxGeom;

namespace rpc::sim {

class OdeBackend final : public PhysicsBackend {
 public:
  /// World ERP/CFM used by every joint row (hinges, sliders, stops,
  /// transmissions): ODE's classic 0.2 and a near-rigid CFM.
  static constexpr double kJointErp = 0.2;
  static constexpr double kJointCfm = 1.0e-10;
  /// Contact points generated per geom/ground pair (box-plane gives up to 4).
  static constexpr int kMaxContactsPerGeom = 4;
  /// Normal contact spring per contact point [N/m] and damper [N s/m].
  static constexpr double kContactStiffness = 2.0e5;
  static constexpr double kContactDamping = 2.0e3;
  /// ERP and CFM of every contact point for a timestep h (ODE's spring-damper
  /// mapping: ERP = h k / (h k + c), CFM = 1 / (h k + c)).
  static double contact_erp(double h) {
    return h * kContactStiffness / (h * kContactStiffness + kContactDamping);
  }
  static double contact_cfm(double h) { return 1.0 / (h * kContactStiffness + kContactDamping); }

  explicit OdeBackend(const SimRobotSpec& spec);
  ~OdeBackend() override;
  OdeBackend(const OdeBackend&) = delete;
  OdeBackend& operator=(const OdeBackend&) = delete;

  const char* engine_name() const override { return "ode"; }
  const std::vector<std::string>& joint_names() const override { return joint_names_; }
  double timestep() const override { return spec_.timestep; }
  double time() const override { return time_; }

  /// Precondition: q_slave = ratio q_master + offset for every coupling.
  void set_state(const BaseState& base, const Eigen::VectorXd& q,
                 const Eigen::VectorXd& qd) override;
  void step(const Eigen::VectorXd& tau) override;

  void joint_state(Eigen::VectorXd& q, Eigen::VectorXd& qd) const override;
  void base_state(BaseState& out) const override;
  void imu(ImuReading& out) const override;
  void feet(std::vector<FootReading>& out) const override;
  int non_foot_ground_contacts() const override { return non_foot_contacts_; }
  void com(Eigen::Vector3d& com_W, Eigen::Vector3d& vcom_W) const override;

  /// rpc::model body index of the body carrying `link` (merged links -> parent).
  int body_index(const std::string& link) const override;
  /// Wrenches on a fixed-base robot's welded root are ignored (it cannot move).
  void set_external_wrench(int body, const Eigen::Vector3d& force_W,
                           const Eigen::Vector3d& torque_W) override;

  const rpc::model::Model& model() const { return model_; }
  /// Ground contact points of the last step (all bodies).
  int num_contacts() const { return num_contacts_; }

 private:
  struct BodySlot;     // one rpc::model body (ODE body or welded root)
  struct JointSlot;    // one 1-DoF joint
  struct GeomSlot;     // one collision primitive
  struct FootSlot;     // one sole frame
  struct ContactPool;  // preallocated contacts and their feedback
  struct CouplingSlot;  // one coupling (transmission joint)

 public:
  struct MeshData;  // trimesh arrays (private to the implementation)
  /// Mass of a massless body, relative to the robot's total mass.
  static constexpr double kMasslessBodyMass = 1e-3;

 private:

  void release();
  void build_bodies();
  void build_joints();
  void build_geoms();
  void plan_couplings();
  void build_couplings();
  void destroy_couplings();
  void setup_feet_and_imu();
  void collide_with_ground();
  void apply_joint_torques(const Eigen::VectorXd& tau);
  void update_passive_rows();
  void apply_external_wrenches();
  void update_contact_readings();
  void unwrap_hinge_angles();
  Eigen::Vector3d imu_point_velocity() const;
  rpc::model::SE3 link_pose(int body) const;  ///< X_WB of the link frame of a model body

  SimRobotSpec spec_;
  rpc::model::Model model_;
  rpc::model::Data data_;
  std::vector<std::string> joint_names_;

  dxWorld* world_ = nullptr;
  dxJointGroup* contact_group_ = nullptr;
  dxGeom* ground_ = nullptr;
  std::vector<dxGeom*> terrain_;         ///< static terrain boxes (no body)
  std::vector<std::array<double, 6>> terrain_aabb_;
  std::vector<BodySlot> bodies_;
  std::vector<JointSlot> joints_;
  std::vector<GeomSlot> geoms_;
  std::vector<FootSlot> feet_;
  std::vector<dxJoint*> couplings_;
  std::vector<CouplingSlot> coupling_slots_;
  std::unique_ptr<ContactPool> contacts_;

  // external wrenches per rpc::model body (world frame, at the link origin)
  std::vector<Eigen::Vector3d> ext_force_W_;
  std::vector<Eigen::Vector3d> ext_torque_W_;
  std::vector<char> ext_active_;

  // imu
  int imu_body_ = 0;
  rpc::model::SE3 X_BI_;
  Eigen::Vector3d imu_vel_prev_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d imu_acc_W_ = Eigen::Vector3d::Zero();

  // state-derived caches and work vectors (sized in the constructor)
  Eigen::VectorXd q_model_;
  Eigen::VectorXd q_joint_;  ///< joint positions, hinge angles unwrapped (see step())
  Eigen::VectorXd v_model_;
  std::vector<FootReading> foot_readings_;
  int num_contacts_ = 0;
  int non_foot_contacts_ = 0;
  double time_ = 0.0;
};

}  // namespace rpc::sim
