// `rpc robot new NAME --urdf PATH --kind humanoid|quadruped|arm`: onboard a URDF in one command.
//
// derive_robot() loads the URDF through rpc::model (Model::from_urdf) and urdfdom (collision
// geometry) and derives what the robot file and the process configs need:
//   * feet (legged kinds): the leaf links on moving bodies lowest in the zero posture (2 for a
//     humanoid, 4 for a quadruped), all at one height and clearly below every other leaf, one per
//     leg; ordered front-left, front-right, hind-left, hind-right (humanoid: left, right). A
//     collision sphere centred on the foot frame makes it a point foot touching at its radius; a
//     box under the frame a sole (surface foot). Ambiguous -> an error asking for --feet a,b,...
//   * the nominal posture: each leg's pitch joints (axis along y in the zero posture) bend it to
//     `crouch` of its straight hip-to-foot height, foot under where it was (humanoid: sole level),
//     by Gauss-Newton on our forward kinematics; the knee bends toward the side of its limits with
//     more range (a tie: the knee ahead of the hip). Arm: zero moved inside the joint limits.
//   * heights: base origin over the ground and CoM over the foot frames (the controller's
//     com_height: StandUp puts the CoM that high over the contact frames' centre) in the nominal
//     posture (the sim places the robot with base_height: auto).
//   * mass-scaled numbers: bridge PD gains, damping, contact force limits and thresholds
//     (KindPolicy in robot_new.cpp, the one place these rules live); the static stance torques
//     are checked against the effort limits.
//   * couplings: a passive joint (effort 0) without <mimic> followed by a parallel actuated joint
//     is a rolling joint, coupled 1:1 (robot.yaml `couplings`); any other passive joint: an error.
//   * IMU and torso frame = the base (root) link; arm end effector = the leaf reached through the
//     most revolute joints (--ee overrides), gripper = a prismatic joint of a leaf.
// generate_robot() fills config/templates/*.yaml with them, refuses to overwrite an existing file
// without `force`, writes config/robots/NAME/{robot.yaml, NAME.urdf}, config/sim/NAME_{mujoco,ode}
// .yaml, config/estimator/NAME.yaml (legged), config/controller/NAME.yaml, config/planner/NAME.yaml
// (humanoid) and config/launch/NAME_{mujoco,ode}.yaml under `config_root`, then loads every
// generated file back through the processes' own loaders (errors name the file and the key).
// Configuration-time tool (allocates, throws RobotNewError).
#pragma once

#include <Eigen/Core>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rpc/model/joint_coupling.hpp"

namespace rpc::tools {

class RobotNewError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class RobotKind { kHumanoid, kQuadruped, kArm };

/// "humanoid" | "quadruped" | "arm"; throws RobotNewError naming --kind otherwise.
RobotKind parse_kind(const std::string& kind);
const char* to_string(RobotKind kind);

struct RobotNewOptions {
  std::string name;
  std::string urdf;
  std::string kind;                 ///< humanoid | quadruped | arm
  std::string config_root;          ///< files go to <config_root>/config/...; "": RPC_SOURCE_DIR
  std::string template_dir;         ///< "": <RPC_SOURCE_DIR>/config/templates
  std::vector<std::string> feet;    ///< --feet: the foot links (legged), in the order to use
  std::string ee;                   ///< --ee: the arm's end-effector frame
  double crouch = 0.0;              ///< --crouch: leg height / straight height (0: the kind's)
  bool force = false;               ///< --force: overwrite existing files
  bool reference_urdf = false;      ///< --reference-urdf: name the URDF where it is (no copy)
  bool validate = true;             ///< load every generated file back through its loader
};

struct DerivedFoot {
  std::string frame;
  bool point = true;
  std::string side;            ///< "left" | "right" | "" (quadruped)
  double ground_height = 0.0;  ///< frame height over the ground in contact [m]
  double half_length = 0.0, half_width = 0.0;
  Eigen::Vector3d pos_nominal = Eigen::Vector3d::Zero();  ///< base at the origin
};

struct DerivedRobot {
  RobotKind kind = RobotKind::kQuadruped;
  std::string urdf;  ///< absolute path
  std::string base_link;
  double mass = 0.0;
  int num_joints = 0;
  std::vector<DerivedFoot> feet;
  std::string feet_rule;  ///< how the feet were chosen (for the header comment)
  double crouch = 1.0;
  std::vector<std::pair<std::string, double>> nominal_posture;  ///< non-zero joints, model order
  double base_height = 0.0;  ///< base origin over the ground, nominal posture [m]
  double com_height = 0.0;   ///< CoM over the foot frames (soles, point-foot centres), nominal posture [m]
  std::vector<rpc::model::JointCoupling> couplings;  ///< rolling joints found (beyond the URDF's <mimic>s)
  std::string ee_frame;
  std::string gripper_joint;
  double gripper_open = 0.0, gripper_closed = 0.0;
  double joint_kp = 0.0, joint_kd = 0.0, damping_kd = 0.0;
  double max_fz = 0.0, force_on = 0.0, force_off = 0.0, contact_threshold = 0.0;
  double worst_effort_ratio = 0.0;  ///< max over joints of |static stance torque| / effort limit
  std::string worst_effort_joint;
  std::vector<std::string> notes;  ///< printed warnings
};

/// Throws RobotNewError with the file / option / link concerned and the fix.
DerivedRobot derive_robot(const RobotNewOptions& options);

struct GeneratedRobot {
  DerivedRobot derived;
  std::vector<std::string> files;  ///< written, absolute paths
};

/// derive_robot(), then the files. Prints a summary to `out`.
GeneratedRobot generate_robot(const RobotNewOptions& options, std::ostream& out);

/// Fills `{{key}}` placeholders; a placeholder alone on its line is a block whose lines take its
/// indentation (an empty value removes the line). Throws RobotNewError naming `name` and the key.
std::string render_template(const std::string& text, const std::vector<std::pair<std::string, std::string>>& values,
                            const std::string& name);

}  // namespace rpc::tools
