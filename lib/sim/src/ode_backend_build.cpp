// OdeBackend construction: bodies, joints, geoms, couplings, feet and IMU.
// See ode_backend.hpp for the modelling choices.
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ode_backend_detail.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/sim/urdf_mesh.hpp"

namespace rpc::sim {

using ode_detail::to_ode_rotation;
using rpc::model::SE3;

namespace {

std::runtime_error build_error(const SimRobotSpec& spec, const std::string& what) {
  return std::runtime_error("OdeBackend(" + spec.urdf_path + "): " + what);
}

SE3 to_se3(const urdf::Pose& pose) {
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return {quat.normalized().toRotationMatrix(),
          Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z)};
}

/// ODE geom for one urdfdom primitive (not yet attached to a body). Meshes
/// become trimeshes whose vertex/index arrays `mesh` keeps alive.
dGeomID create_primitive(const SimRobotSpec& spec, const std::string& link,
                         const urdf::Geometry& g, OdeBackend::MeshData& mesh) {
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(g);
      return dCreateBox(nullptr, box.dim.x, box.dim.y, box.dim.z);
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(g);
      return dCreateCylinder(nullptr, cyl.radius, cyl.length);
    }
    case urdf::Geometry::SPHERE:
      return dCreateSphere(nullptr, static_cast<const urdf::Sphere&>(g).radius);
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      const TriangleMesh tri =
          load_mesh(resolve_mesh_path(spec.urdf_path, link, m.filename),
                    Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z));
      for (const Eigen::Vector3d& v : tri.vertices) mesh.vertices.insert(mesh.vertices.end(), {v.x(), v.y(), v.z()});
      for (const auto& t : tri.triangles) mesh.indices.insert(mesh.indices.end(), {t[0], t[1], t[2]});
      mesh.data = dGeomTriMeshDataCreate();
      dGeomTriMeshDataBuildDouble(mesh.data, mesh.vertices.data(), 3 * sizeof(double),
                                  static_cast<int>(tri.vertices.size()), mesh.indices.data(),
                                  static_cast<int>(mesh.indices.size()), 3 * sizeof(dTriIndex));
      return dCreateTriMesh(nullptr, mesh.data, nullptr, nullptr, nullptr);
    }
    default:
      throw build_error(spec, "link '" + link + "': unsupported <collision> geometry");
  }
}

/// Re-sets a hinge's axis with its child body turned by `offset` about it, so
/// ODE's zero angle sits at q = offset and ODE reports q - offset. ODE records
/// its zero from the bodies' orientations when the axis is set.
/// (dJointSetHingeAxisOffset composes a world-axis rotation with the
/// body-frame relative quaternion, which is wrong for rotated bodies.)
void set_hinge_zero_at(dJointID hinge, dBodyID child, const Eigen::Vector3d& anchor_W,
                       const Eigen::Vector3d& axis_W, double offset) {
  const Eigen::Vector3d p0 = ode_detail::to_eigen(dBodyGetPosition(child));
  dMatrix3 R0;
  std::copy(dBodyGetRotation(child), dBodyGetRotation(child) + 12, R0);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(offset, axis_W).toRotationMatrix();
  const Eigen::Vector3d p1 = anchor_W + turn * (p0 - anchor_W);
  dMatrix3 R1;
  to_ode_rotation(turn * ode_detail::to_eigen_rotation(R0), R1);
  dBodySetPosition(child, p1.x(), p1.y(), p1.z());
  dBodySetRotation(child, R1);
  dJointSetHingeAxis(hinge, axis_W.x(), axis_W.y(), axis_W.z());
  dBodySetPosition(child, p0.x(), p0.y(), p0.z());
  dBodySetRotation(child, R0);
}

}  // namespace

OdeBackend::OdeBackend(const SimRobotSpec& spec)
    : spec_(spec),
      model_(rpc::model::Model::from_urdf(spec.urdf_path, spec.floating_base
                                                              ? rpc::model::BaseType::kFloating
                                                              : rpc::model::BaseType::kFixed)),
      data_(model_) {
  if (!(spec_.timestep > 0.0)) throw build_error(spec_, "timestep must be > 0");
  if (spec_.ground_friction < 0.0) throw build_error(spec_, "ground_friction must be >= 0");
  if (spec_.joint_damping < 0.0) throw build_error(spec_, "joint_damping must be >= 0");
  if (spec_.joint_armature < 0.0) throw build_error(spec_, "joint_armature must be >= 0");
  // ODE 0.16 counts nested dInitODE2/dCloseODE pairs (checked), so every
  // backend owns one pair and no process-wide helper is needed.
  if (dInitODE2(0) == 0 || dAllocateODEDataForThread(dAllocateMaskAll) == 0) {
    throw build_error(spec_, "dInitODE2 failed");
  }
  world_ = dWorldCreate();
  const Eigen::Vector3d& g = model_.gravity();
  dWorldSetGravity(world_, g.x(), g.y(), g.z());
  dWorldSetERP(world_, kJointErp);
  dWorldSetCFM(world_, kJointCfm);
  contact_group_ = dJointGroupCreate(0);
  ground_ = dCreatePlane(nullptr, 0.0, 0.0, 1.0, 0.0);
  for (const TerrainBox& b : spec_.terrain) {
    dxGeom* g = dCreateBox(nullptr, 2.0 * b.half_size.x(), 2.0 * b.half_size.y(), 2.0 * b.half_size.z());
    dGeomSetPosition(g, b.center.x(), b.center.y(), b.center.z());
    dMatrix3 R;
    dRFromAxisAndAngle(R, 0.0, 1.0, 0.0, b.pitch);
    dGeomSetRotation(g, R);
    std::array<double, 6> aabb{};
    dGeomGetAABB(g, aabb.data());
    terrain_.push_back(g);
    terrain_aabb_.push_back(aabb);
  }

  for (const auto& j : model_.joints()) joint_names_.push_back(j.name);
  q_model_ = rpc::model::neutral_configuration(model_);
  v_model_ = Eigen::VectorXd::Zero(model_.nv());
  ext_force_W_.assign(model_.num_bodies(), Eigen::Vector3d::Zero());
  ext_torque_W_.assign(model_.num_bodies(), Eigen::Vector3d::Zero());
  ext_active_.assign(model_.num_bodies(), 0);
  try {
    build_bodies();
    plan_couplings();
    build_joints();
    build_geoms();
    setup_feet_and_imu();
    build_couplings();
  } catch (...) {
    release();
    throw;
  }
  // kMaxContactsPerGeom per geom and ground piece (the plane and each terrain box): never full.
  contacts_ = std::make_unique<ContactPool>(static_cast<int>(geoms_.size() * (1 + terrain_.size())) *
                                            kMaxContactsPerGeom);
  foot_readings_.resize(feet_.size());
  // Start in the neutral posture (joints 0 clamped into their limits), base at
  // the world origin; callers place the robot with set_state() before stepping.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(num_joints());
  Eigen::VectorXd q0(num_joints());
  for (int j = 0; j < num_joints(); ++j) q0[j] = q_model_[model_.joints()[j].idx_q];
  for (const rpc::model::JointCoupling& c : rpc::model::merge_couplings(model_, spec_.coupled)) {
    q0[model_.joint_index(c.slave)] = c.ratio * q0[model_.joint_index(c.master)] + c.offset;
  }
  set_state(BaseState{}, q0, zero);
}

OdeBackend::~OdeBackend() { release(); }

void OdeBackend::release() {
  destroy_couplings();
  for (GeomSlot& g : geoms_) dGeomDestroy(g.id);
  geoms_.clear();
  if (ground_ != nullptr) dGeomDestroy(ground_);
  for (dxGeom* g : terrain_) dGeomDestroy(g);
  terrain_.clear();
  terrain_aabb_.clear();
  if (contact_group_ != nullptr) dJointGroupDestroy(contact_group_);
  if (world_ != nullptr) dWorldDestroy(world_);  // destroys bodies and joints
  ground_ = nullptr;
  contact_group_ = nullptr;
  world_ = nullptr;
  dCloseODE();
}

void OdeBackend::build_bodies() {
  // All bodies are created at q = 0 (base at the identity): joints created
  // there read angle 0 at the URDF zero.
  Eigen::VectorXd q_zero = Eigen::VectorXd::Zero(model_.nq());
  if (model_.floating_base()) q_zero[3] = 1.0;
  rpc::model::forward_kinematics(model_, data_, q_zero);
  bodies_.resize(model_.num_bodies());
  for (int b = 0; b < model_.num_bodies(); ++b) {
    const rpc::model::Body& mb = model_.bodies()[b];
    BodySlot& slot = bodies_[b];
    slot.com_B = mb.com_B;
    slot.mass = mb.mass;
    if (mb.joint_type == rpc::model::JointType::kWeld) continue;  // welded root: the world
    slot.id = dBodyCreate(world_);
    dMass m;
    Eigen::Matrix3d I = mb.I_com_B;
    double mass = mb.mass;
    if (!(mass > 0.0)) {
      // A massless link between two joints (rpc::model allows it when a
      // descendant has mass); ODE needs a positive mass: see kMasslessBodyMass.
      mass = kMasslessBodyMass * model_.total_mass();
      I = mass * 1e-4 * Eigen::Matrix3d::Identity();  // radius of gyration 1 cm
      slot.mass = mass;
    }
    dMassSetParameters(&m, mass, 0.0, 0.0, 0.0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2),
                       I(1, 2));
    if (dMassCheck(&m) == 0)
      throw build_error(spec_, "body '" + mb.name + "' has an invalid inertia");
    dBodySetMass(slot.id, &m);
    const SE3& X_WB = data_.X_WB[b];
    const Eigen::Vector3d c_W = X_WB.act_point(mb.com_B);
    dMatrix3 R;
    to_ode_rotation(X_WB.R, R);
    dBodySetPosition(slot.id, c_W.x(), c_W.y(), c_W.z());
    dBodySetRotation(slot.id, R);
  }
}

void OdeBackend::build_joints() {
  // Precondition: bodies at q = 0 and data_ holds their kinematics (build_bodies).
  std::vector<bool> passive(model_.joints().size(), false);
  for (const CouplingSlot& c : coupling_slots_) passive[c.slave] = true;
  joints_.resize(model_.joints().size());
  for (std::size_t j = 0; j < model_.joints().size(); ++j) {
    const rpc::model::Joint& mj = model_.joints()[j];
    const rpc::model::Body& child = model_.bodies()[mj.body];
    dBodyID b_child = bodies_[mj.body].id;
    dBodyID b_parent = child.parent >= 0 ? bodies_[child.parent].id : nullptr;
    const SE3& X_WJ = data_.X_WB[mj.body];  // joint frame = child link frame at q = 0
    const Eigen::Vector3d axis_W = X_WJ.R * child.axis;
    JointSlot& slot = joints_[j];
    slot.prismatic = mj.type == rpc::model::JointType::kPrismatic;
    // body1 = child, body2 = parent: ODE's angle, rate, torque and force are
    // then those of the child relative to the parent (URDF convention).
    if (slot.prismatic) {
      slot.id = dJointCreateSlider(world_, nullptr);
      dJointAttach(slot.id, b_child, b_parent);
      dJointSetSliderAxis(slot.id, axis_W.x(), axis_W.y(), axis_W.z());
    } else {
      slot.id = dJointCreateHinge(world_, nullptr);
      dJointAttach(slot.id, b_child, b_parent);
      dJointSetHingeAnchor(slot.id, X_WJ.p.x(), X_WJ.p.y(), X_WJ.p.z());
      dJointSetHingeAxis(slot.id, axis_W.x(), axis_W.y(), axis_W.z());
    }
    const bool limited =
        !passive[j] && std::isfinite(mj.lower) && std::isfinite(mj.upper) && mj.lower < mj.upper;
    if (limited && !slot.prismatic && (mj.lower < -M_PI || mj.upper > M_PI)) {
      // ODE's hinge angle and stops live in (-pi, pi]. A range reaching beyond
      // (e.g. the arm's joint6, [-0.0175, 3.7525]) is centred on ODE's zero,
      // so its stops fit whenever the range is below 2 pi (wider ranges are
      // clamped, see below).
      slot.angle_offset = 0.5 * (mj.lower + mj.upper);
      set_hinge_zero_at(slot.id, b_child, X_WJ.p, axis_W, slot.angle_offset);
      // The bodies are at q = 0, so ODE must now report -angle_offset.
      const double angle = dJointGetHingeAngle(slot.id);
      if (std::abs(std::remainder(angle + slot.angle_offset, 2.0 * M_PI)) > 1e-9) {
        throw build_error(spec_, "joint '" + mj.name + "': ODE hinge offset not applied (angle " +
                                     std::to_string(angle) + ")");
      }
    }
    if (limited) {
      const double lim = slot.prismatic ? INFINITY : M_PI;
      slot.has_stops = true;
      slot.lo_stop = std::max(mj.lower - slot.angle_offset, -lim);
      slot.hi_stop = std::min(mj.upper - slot.angle_offset, lim);
      slot.set_param(dParamLoStop, slot.lo_stop);
      slot.set_param(dParamHiStop, slot.hi_stop);
    }
    if (spec_.joint_damping > 0.0 || spec_.joint_armature > 0.0) {
      // The passive motor row (damping and armature, see update_passive_rows):
      // CFM = h / (a + h d) is constant; the target velocity is 0 without
      // armature and follows qd with it.
      slot.set_param(dParamVel, 0.0);
      slot.set_param(dParamFMax, kPassiveRowMaxEffort);
      slot.set_param(dParamCFM,
                     spec_.timestep / (spec_.joint_armature + spec_.timestep * spec_.joint_damping));
    }
  }
}

void OdeBackend::build_geoms() {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(spec_.urdf_path);
  if (!urdf) throw build_error(spec_, "urdfdom could not parse the file");
  std::vector<urdf::LinkSharedPtr> links;
  urdf->getLinks(links);
  for (const urdf::LinkSharedPtr& link : links) {
    const rpc::model::Frame& frame = model_.frames()[model_.frame_index(link->name)];
    const BodySlot& body = bodies_[frame.body];
    for (const urdf::CollisionSharedPtr& col : link->collision_array) {
      if (!col || !col->geometry) continue;
      if (body.id == nullptr) continue;  // welded root: part of the static world
      const SE3 X_BG = frame.X_BF * to_se3(col->origin);
      GeomSlot slot;
      slot.mesh = std::make_shared<MeshData>();
      slot.id = create_primitive(spec_, link->name, *col->geometry, *slot.mesh);
      slot.body = frame.body;
      geoms_.push_back(slot);
      dGeomSetBody(slot.id, body.id);
      // Offsets are relative to the ODE body frame: at the CoM, link axes.
      const Eigen::Vector3d p = X_BG.p - body.com_B;
      dMatrix3 R;
      to_ode_rotation(X_BG.R, R);
      dGeomSetOffsetPosition(slot.id, p.x(), p.y(), p.z());
      dGeomSetOffsetRotation(slot.id, R);
    }
  }
}

void OdeBackend::setup_feet_and_imu() {
  for (const std::string& name : spec_.foot_frames) {
    const rpc::model::Frame& frame = model_.frames()[model_.frame_index(name)];
    FootSlot foot;
    foot.body = frame.body;
    foot.X_BS = frame.X_BF;
    if (bodies_[frame.body].foot < 0) bodies_[frame.body].foot = static_cast<int>(feet_.size());
    feet_.push_back(foot);
  }
  bool has_imu = false;
  for (const rpc::model::Frame& f : model_.frames()) has_imu = has_imu || f.name == spec_.imu_frame;
  if (has_imu) {
    const rpc::model::Frame& frame = model_.frames()[model_.frame_index(spec_.imu_frame)];
    imu_body_ = frame.body;
    X_BI_ = frame.X_BF;
  } else if (model_.floating_base()) {
    throw build_error(spec_, "imu_frame '" + spec_.imu_frame + "' is not a link of the URDF");
  } else {
    imu_body_ = 0;  // fixed base without an IMU link: the root link frame
    X_BI_ = SE3();
  }
}

namespace {
/// +1 / -1: orientation of a joint axis relative to the world axis u.
double sense(const dVector3 axis, const Eigen::Vector3d& u) {
  return ode_detail::to_eigen(axis).dot(u) > 0.0 ? 1.0 : -1.0;
}
}  // namespace

void OdeBackend::plan_couplings() {
  // One transmission joint per coupling, between the two bodies whose relative
  // rotation contains exactly the two joints: siblings (same parent body): the
  // two child bodies; consecutive (slave's child is the master's parent, the
  // rolling knee): the slave's parent and the master's child (and vice versa).
  for (const rpc::model::JointCoupling& c : rpc::model::merge_couplings(model_, spec_.coupled)) {
    CouplingSlot slot;
    slot.slave = model_.joint_index(c.slave);
    slot.master = model_.joint_index(c.master);
    slot.ratio = c.ratio;
    const auto& js = model_.joints()[slot.slave];
    const auto& jm = model_.joints()[slot.master];
    const int ps = model_.bodies()[js.body].parent, pm = model_.bodies()[jm.body].parent;
    const std::string what = "coupling (slave '" + c.slave + "', master '" + c.master +
                             "', ratio " + std::to_string(c.ratio) + "): ";
    const char* supported =
        "ODE couples two revolute joints with parallel axes whose bodies are siblings or "
        "consecutive in the tree (transmission joint); simulate this robot in MuJoCo, or "
        "restructure the URDF";
    if (js.type != rpc::model::JointType::kRevolute || jm.type != rpc::model::JointType::kRevolute) {
      throw build_error(spec_, what + "a prismatic joint; " + supported);
    }
    if (c.ratio == 0.0) throw build_error(spec_, what + "ratio 0: make the slave joint fixed");
    if (ps == pm) {
      slot.mode = CouplingSlot::kSiblings;
      slot.body1 = js.body;
      slot.body2 = jm.body;
    } else if (pm == js.body) {
      slot.mode = CouplingSlot::kConsecutive;
      slot.body1 = ps;
      slot.body2 = jm.body;
    } else if (ps == jm.body) {
      slot.mode = CouplingSlot::kConsecutive;
      slot.body1 = js.body;
      slot.body2 = pm;
    } else {
      throw build_error(spec_, what + "the joints are neither siblings nor consecutive; " +
                                   supported);
    }
    if (slot.body1 < 0 || slot.body2 < 0 || bodies_[slot.body1].id == nullptr ||
        bodies_[slot.body2].id == nullptr) {
      throw build_error(spec_, what + "one of the coupled bodies is the welded root; " + supported);
    }
    coupling_slots_.push_back(slot);
  }
}

void OdeBackend::build_couplings() {
  // Needs the hinges of both joints; anchors and axes are read back from ODE so
  // this works at any configuration (construction and set_state). The
  // transmission keeps its phase from creation, so q_slave = ratio q_master +
  // offset must hold when it is built (set_state's precondition).
  for (const CouplingSlot& c : coupling_slots_) {
    const dJointID hs = joints_[c.slave].id, hm = joints_[c.master].id;
    dVector3 as, am, axis_s, axis_m;
    dJointGetHingeAnchor(hs, as);
    dJointGetHingeAnchor(hm, am);
    dJointGetHingeAxis(hs, axis_s);
    dJointGetHingeAxis(hm, axis_m);
    const Eigen::Vector3d u = ode_detail::to_eigen(axis_s);
    const Eigen::Vector3d d = ode_detail::to_eigen(am) - ode_detail::to_eigen(as);
    if (std::abs(u.dot(ode_detail::to_eigen(axis_m))) < 1.0 - 1e-9 || d.cross(u).norm() < 1e-6) {
      throw build_error(spec_, "coupling (" + joint_names_[c.slave] + ", " +
                                   joint_names_[c.master] +
                                   "): the hinge axes must be parallel and apart (ODE "
                                   "transmission joint)");
    }
    // Rates about u of the two gears relative to the carrier body: siblings
    // (sigma_s qd_s, sigma_m qd_m), consecutive (-sigma_s qd_s, sigma_m qd_m).
    // Meshing gears (contact between the anchors) turn the other way round:
    // w1 r1 = -w2 r2; a chain drive the same way: w1 r1 = w2 r2.
    const double sigma = sense(axis_s, u) * sense(axis_m, u);
    const double same_way = (c.mode == CouplingSlot::kSiblings ? 1.0 : -1.0) * sigma * c.ratio;
    // qd_s / qd_m = ratio  <=>  r_master / r_slave = |ratio| (gear 1 at the slave's axis).
    dJointID t = dJointCreateTransmission(world_, nullptr);
    dJointAttach(t, bodies_[c.body1].id, bodies_[c.body2].id);
    const bool chain = same_way > 0.0;
    dJointSetTransmissionMode(t, chain ? dTransmissionChainDrive : dTransmissionParallelAxes);
    if (chain) {
      const double r1 = 0.25 * d.norm();
      dJointSetTransmissionRadius1(t, r1);
      dJointSetTransmissionRadius2(t, r1 * std::abs(c.ratio));
    } else {
      dJointSetTransmissionRatio(t, 1.0 / std::abs(c.ratio));  // ODE: r1 / r2
    }
    dJointSetTransmissionAnchor1(t, as[0], as[1], as[2]);
    dJointSetTransmissionAnchor2(t, am[0], am[1], am[2]);
    dJointSetTransmissionAxis(t, u.x(), u.y(), u.z());
    dJointSetTransmissionBacklash(t, 0.0);
    couplings_.push_back(t);
  }
}

void OdeBackend::destroy_couplings() {
  for (dJointID t : couplings_) dJointDestroy(t);
  couplings_.clear();
}

}  // namespace rpc::sim
