#include "rpc/sim_bridge/sim_config.hpp"

namespace rpc::sim_bridge {

using rpc::config::Config;
using rpc::config::ConfigError;

namespace {

void load_initial(const Config& c, SimConfig& s) {
  c.check_keys({"base_xy", "base_yaw", "base_height", "sole_clearance", "joints"});
  if (c.has("base_xy")) s.base_xy = c.get_eigen("base_xy", 2);
  s.base_yaw = c.get_or<double>("base_yaw", 0.0);
  if (c.has("base_height")) {
    const std::string h = c.get<std::string>("base_height");
    s.base_height_auto = h == "auto";
    if (!s.base_height_auto) s.base_height = c.get<double>("base_height");
  }
  s.sole_clearance = c.get_or<double>("sole_clearance", 0.0);
  if (c.has("joints")) {
    const Config j = c.child("joints");
    for (const auto& k : j.keys()) s.initial_joints[k] = j.get<double>(k);
  }
}

void load_noise(const Config& c, NoiseConfig& n) {
  c.check_keys({"seed", "gyro_std", "gyro_bias", "accel_std", "accel_bias", "joint_pos_std", "joint_vel_std"});
  n.seed = static_cast<unsigned>(c.get_or<int>("seed", 1));
  n.gyro_std = c.get_or<double>("gyro_std", 0.0);
  n.accel_std = c.get_or<double>("accel_std", 0.0);
  n.joint_pos_std = c.get_or<double>("joint_pos_std", 0.0);
  n.joint_vel_std = c.get_or<double>("joint_vel_std", 0.0);
  if (c.has("gyro_bias")) n.gyro_bias = c.get_eigen("gyro_bias", 3);
  if (c.has("accel_bias")) n.accel_bias = c.get_eigen("accel_bias", 3);
}

}  // namespace

SimConfig load_sim_config(const std::string& path) {
  const Config c = Config::load(path);
  c.check_keys({"robot", "urdf", "floating_base", "engine", "mode", "servo_dt", "physics_substeps",
                "lockstep_timeout", "command_timeout", "damping_kd", "foot_frames", "foot_contact_threshold",
                "imu_frame", "coupled_joints", "ground_friction", "joint_damping", "joint_armature", "initial",
                "fixture", "noise"});
  SimConfig s;
  s.file = path;
  s.robot = c.get<std::string>("robot");
  s.spec.urdf_path = c.get<std::string>("urdf");
  s.spec.floating_base = c.get<bool>("floating_base");
  s.engine = c.get<std::string>("engine");
  if (s.engine != "mujoco" && s.engine != "ode") {
    throw ConfigError(c.where("engine", "expected mujoco or ode, got '" + s.engine + "'"));
  }
  const std::string mode = c.get_or<std::string>("mode", "lockstep");
  if (mode != "lockstep" && mode != "realtime") {
    throw ConfigError(c.where("mode", "expected lockstep or realtime, got '" + mode + "'"));
  }
  s.lockstep = mode == "lockstep";
  s.servo_dt = c.get<double>("servo_dt");
  if (!(s.servo_dt > 0.0 && s.servo_dt <= 0.02)) throw ConfigError(c.where("servo_dt", "must be in (0, 0.02]"));
  s.substeps = c.get_or<int>("physics_substeps", 1);
  if (s.substeps < 1) throw ConfigError(c.where("physics_substeps", "must be >= 1"));
  s.spec.timestep = s.servo_dt / s.substeps;
  s.lockstep_timeout_s = c.get_or<double>("lockstep_timeout", 1.0);
  s.command_timeout_s = c.get_or<double>("command_timeout", 0.05);
  s.damping_kd = c.get_or<double>("damping_kd", 2.0);
  s.spec.foot_frames = c.has("foot_frames") ? c.get_vector<std::string>("foot_frames") : std::vector<std::string>{};
  s.foot_contact_threshold = c.get_or<double>("foot_contact_threshold", 5.0);
  s.spec.imu_frame = c.get<std::string>("imu_frame");
  if (c.has("coupled_joints")) {
    const YAML::Node pairs = c.node()["coupled_joints"];
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (!pairs[i].IsSequence() || pairs[i].size() != 2) {
        throw ConfigError(c.where("coupled_joints[" + std::to_string(i) + "]", "expected [passive, driver]"));
      }
      s.spec.coupled.emplace_back(pairs[i][0].as<std::string>(), pairs[i][1].as<std::string>());
    }
  }
  s.spec.ground_friction = c.get_or<double>("ground_friction", 1.0);
  s.spec.joint_damping = c.get_or<double>("joint_damping", 0.0);
  s.spec.joint_armature = c.get_or<double>("joint_armature", 0.0);
  if (c.has("initial")) load_initial(c.child("initial"), s);
  if (c.has("fixture")) {
    const Config f = c.child("fixture");
    f.check_keys({"enabled", "kp", "kd", "release_after"});
    s.fixture.enabled = f.get_or<bool>("enabled", false);
    s.fixture.kp = f.get_or<double>("kp", s.fixture.kp);
    s.fixture.kd = f.get_or<double>("kd", s.fixture.kd);
    s.fixture.release_after = f.get_or<double>("release_after", 0.0);
  }
  if (c.has("noise")) load_noise(c.child("noise"), s.noise);
  return s;
}

}  // namespace rpc::sim_bridge
