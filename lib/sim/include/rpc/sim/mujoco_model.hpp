// Loading a project URDF into MuJoCo 2.2.2, and mapping MuJoCo's indices to
// rpc::model's BY NAME.
//
// load_mujoco_model() reads the URDF (the single source of truth), writes a
// temporary copy with MuJoCo-only additions, and loads that with mj_loadXML:
//   * floating base: a URDF link named "world" (MuJoCo maps it to its world
//     body) and a `floating` joint world -> root link; MuJoCo turns it into a
//     free joint named options.free_joint_name. MuJoCo's free-joint qpos is
//     [p_W, quat w,x,y,z] and qvel [v_W (world), w_B (body)] = rpc::model's layout.
//   * fixed base: the root link is welded to the world (MuJoCo's default).
//   * <mujoco><compiler fusestatic=.. discardvisual="true"/></mujoco>: with
//     fuse_static_bodies = false every fixed-joint child link (the named frames:
//     soles, hands, imu, ee) stays a MuJoCo body that can be looked up by name.
//   * optional ground: a 100 x 100 x 0.1 m box on the world body, top face at z = 0
//     (URDF has no plane primitive).
//   * massless moving links (allowed by rpc::model when a descendant has mass;
//     MuJoCo refuses them) get a 1e-12 kg, 1e-12 kg m^2 inertial, which changes
//     M by ~1e-12 relative;
//   * <mimic> couplings become joint equalities (options.mimic_equalities).
// The URDF must not contain its own <mujoco> element (options live here).
//
// MJCF stage (options.mjcf_extra non-empty), for what URDF cannot express
// (actuators, sensors, equality constraints such as the rolling-knee coupling
// <equality><joint joint1="l_knee_proximal" joint2="l_knee_distal"/></equality>):
// the URDF-loaded model is saved with mj_saveLastXML, mjcf_extra is inserted
// before the closing </mujoco>, and the result is reloaded. MuJoCo 2.2.2 writes
// only 6 significant digits, so afterwards every kinematic/inertial number
// (body pos/quat/ipos/iquat/mass/inertia, joint pos/axis/range, geom
// pos/quat/size) is copied back BY NAME from the full-precision URDF-loaded
// model and mj_setConst() recomputes the derived constants; the dynamics then
// still agree with rpc::model to ~1e-15 (tested).
// Not thread-safe: mj_saveLastXML uses MuJoCo's global last-loaded model, so
// load models from one thread at a time (configuration time only anyway).
// Extending (sim_bridge): add fields to MujocoModelOptions and handle them in
// make_mujoco_urdf() (URDF level) or via mjcf_extra (MJCF level).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "rpc/model/model.hpp"
#include "rpc/sim/terrain.hpp"

namespace rpc::sim {

struct MujocoModelOptions {
  bool floating_base = true;             ///< add a free joint to the root link
  std::string free_joint_name = "root";  ///< MuJoCo name of that free joint
  bool fuse_static_bodies = false;       ///< MuJoCo fusestatic (false keeps frame links)
  bool add_ground = false;               ///< ground box, top at z = 0
  std::vector<TerrainBox> terrain;       ///< static boxes on the world body (with add_ground)
  double timestep = 0.001;               ///< mjOption.timestep [s]
  std::string mjcf_extra;                ///< MJCF elements appended inside <mujoco> (see above)
  /// One <equality><joint> per URDF <mimic> (q_slave = ratio q_master + offset,
  /// solref 2 timesteps), added in the MJCF stage. MuJoCo 2.2.2 ignores <mimic>.
  bool mimic_equalities = true;
};

/// <equality> block with one joint equality per coupling (joint1 = slave,
/// polycoef = "offset ratio 0 0 0"), solref "solref_time 1", stiff solimp;
/// empty string for no couplings.
std::string joint_equalities_xml(const std::vector<rpc::model::JointCoupling>& couplings,
                                 double solref_time);

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// The URDF text actually given to MuJoCo (exposed for tests and debugging).
/// Throws std::runtime_error naming the file if it cannot be read or parsed.
std::string make_mujoco_urdf(const std::string& urdf_path, const MujocoModelOptions& options);

/// Loads the URDF into MuJoCo. Throws std::runtime_error with MuJoCo's message
/// and the file name on failure. Not real-time (configuration time only).
MjModelPtr load_mujoco_model(const std::string& urdf_path, const MujocoModelOptions& options = {});

/// Copies the kinematic and inertial numbers of `src` into `dst` for every body,
/// joint and geom that both have (bodies and joints by name, geoms by order within
/// their body and matching type), then calls mj_setConst(dst). Used by the MJCF
/// stage to undo the 6-digit rounding of mj_saveLastXML.
void restore_precision(const mjModel* src, mjModel* dst);

/// rpc::model <-> MuJoCo index map, built by name. Throws naming any joint or
/// body of the rpc model that MuJoCo does not have.
struct MujocoIndexMap {
  MujocoIndexMap(const rpc::model::Model& model, const mjModel* m);

  std::vector<int> joint_idx_q;    ///< per rpc joint: rpc q index
  std::vector<int> joint_idx_v;    ///< per rpc joint: rpc v index
  std::vector<int> joint_qposadr;  ///< per rpc joint: MuJoCo qpos address
  std::vector<int> joint_dofadr;   ///< per rpc joint: MuJoCo dof address
  std::vector<int> body_id;        ///< per rpc body: MuJoCo body id (a welded root
                                   ///< fused into the world maps to body 0)
  std::vector<int> frame_body_id;  ///< per rpc frame: MuJoCo body of that name, or -1 (fused)
  int free_qposadr = -1;           ///< MuJoCo free joint qpos address (floating base)
  int free_dofadr = -1;
  std::vector<int> v_to_dof;  ///< rpc v index -> MuJoCo dof index (size nv)

  /// qpos/qvel (MuJoCo sizes nq/nv) from rpc q/v. No allocation.
  void to_mujoco(const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& v, mjtNum* qpos, mjtNum* qvel) const;
};

}  // namespace rpc::sim
