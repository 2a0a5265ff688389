// Private parts of OdeBackend shared by ode_backend.cpp (runtime) and
// ode_backend_build.cpp (construction). Not installed, not a public header.
#pragma once

#include <ode/ode.h>

#include <memory>
#include <type_traits>
#include <vector>

#include "rpc/sim/ode_backend.hpp"

static_assert(std::is_same<dReal, double>::value,
              "OdeBackend needs ODE built in double precision (dDOUBLE)");

namespace rpc::sim {

namespace ode_detail {

inline Eigen::Vector3d to_eigen(const dReal* v) { return {v[0], v[1], v[2]}; }

/// ODE 3x4 row-major rotation (dMatrix3) -> Eigen.
inline Eigen::Matrix3d to_eigen_rotation(const dReal* R) {
  Eigen::Matrix3d out;
  out << R[0], R[1], R[2], R[4], R[5], R[6], R[8], R[9], R[10];
  return out;
}

inline void to_ode_rotation(const Eigen::Matrix3d& R, dMatrix3 out) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[4 * r + c] = R(r, c);
    out[4 * r + 3] = 0.0;
  }
}

/// Rate of a slider joint: the child CoM velocity relative to the parent's
/// motion field, along the axis. (dJointGetSliderPositionRate differences
/// the two CoM velocities, which is wrong once the pair rotates.)
inline double slider_rate(dJointID joint) {
  dVector3 axis;
  dJointGetSliderAxis(joint, axis);
  dBodyID child = dJointGetBody(joint, 0);
  dBodyID parent = dJointGetBody(joint, 1);
  Eigen::Vector3d v = to_eigen(dBodyGetLinearVel(child));
  if (parent != nullptr) {
    const Eigen::Vector3d r =
        to_eigen(dBodyGetPosition(child)) - to_eigen(dBodyGetPosition(parent));
    v -= to_eigen(dBodyGetLinearVel(parent)) + to_eigen(dBodyGetAngularVel(parent)).cross(r);
  }
  return to_eigen(axis).dot(v);
}

}  // namespace ode_detail

struct OdeBackend::BodySlot {
  dBodyID id = nullptr;  ///< nullptr for a fixed-base robot's welded root
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();  ///< CoM in the link frame
  double mass = 0.0;
  int foot = -1;  ///< index into feet_ if this body carries a sole frame
};

struct OdeBackend::JointSlot {
  dJointID id = nullptr;
  bool prismatic = false;
  bool has_stops = false;  ///< ODE stop rows at [lo_stop, hi_stop] (ODE's coordinate)
  double lo_stop = 0.0;
  double hi_stop = 0.0;
  double angle_offset = 0.0;  ///< hinge: q = ODE angle + angle_offset (mod 2 pi)

  void set_param(int param, double value) const {
    if (prismatic) {
      dJointSetSliderParam(id, param, value);
    } else {
      dJointSetHingeParam(id, param, value);
    }
  }
  /// ODE's own coordinate: slider position, or hinge angle in (-pi, pi].
  double ode_position() const {
    return prismatic ? dJointGetSliderPosition(id) : dJointGetHingeAngle(id);
  }
  double rate() const { return prismatic ? ode_detail::slider_rate(id) : dJointGetHingeAngleRate(id); }
  bool at_stop() const {
    if (!has_stops) return false;
    const double pos = ode_position();
    return pos <= lo_stop || pos >= hi_stop;
  }
};

/// Bound of the passive (damping + armature) motor row [N m or N]: never
/// reached in practice.
constexpr double kPassiveRowMaxEffort = 1.0e4;

/// Triangles of a mesh geom; ODE keeps pointers into the arrays.
struct OdeBackend::MeshData {
  std::vector<double> vertices;
  std::vector<dTriIndex> indices;
  dTriMeshDataID data = nullptr;
  MeshData() = default;
  MeshData(const MeshData&) = delete;
  MeshData& operator=(const MeshData&) = delete;
  ~MeshData() {
    if (data != nullptr) dGeomTriMeshDataDestroy(data);
  }
};

struct OdeBackend::GeomSlot {
  dGeomID id = nullptr;
  int body = -1;                      ///< rpc::model body index
  std::shared_ptr<MeshData> mesh;     ///< trimesh geoms only (else empty)
};

/// One coupling q_slave = ratio q_master + offset (a transmission joint).
struct OdeBackend::CouplingSlot {
  enum Mode { kSiblings, kConsecutive };
  int slave = -1, master = -1;  ///< joint indices
  double ratio = 1.0;
  Mode mode = kSiblings;
  int body1 = -1, body2 = -1;  ///< rpc::model bodies the transmission connects
};

struct OdeBackend::FootSlot {
  int body = -1;         ///< rpc::model body index
  rpc::model::SE3 X_BS;  ///< sole frame in the link frame of `body`
};

/// Contacts of one step: dContact records (inputs to the contact joints), the
/// model body each belongs to, and the dJointFeedback ODE fills during the step.
struct OdeBackend::ContactPool {
  explicit ContactPool(int capacity) : contact(capacity), body(capacity, -1), feedback(capacity) {}
  int capacity() const { return static_cast<int>(contact.size()); }
  std::vector<dContact> contact;
  std::vector<int> body;
  std::vector<dJointFeedback> feedback;
};

}  // namespace rpc::sim
