#include "rpc/sim/sim_robot.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rpc/model/data.hpp"
#include "rpc/model/kinematics.hpp"
#include "rpc/sim/make_backend.hpp"

namespace rpc::sim {

using rpc::config::Config;
using rpc::config::ConfigError;

namespace {

void load_initial(const Config& c, const rpc::robot::RobotDescription& robot, SimConfig& s) {
  c.check_keys({"base_xy", "base_yaw", "base_height", "joints"});
  if (c.has("base_xy")) s.base_xy = c.get_eigen("base_xy", 2);
  s.base_yaw = c.get_or<double>("base_yaw", 0.0);
  if (c.has("base_height")) {
    const std::string h = c.get<std::string>("base_height");
    s.base_height_auto = h == "auto";
    if (!s.base_height_auto) s.base_height = c.get<double>("base_height");
  }
  if (c.has("joints")) {
    for (const auto& [name, q] : c.get_map<double>("joints")) {
      int j = -1;
      for (int i = 0; i < robot.num_joints(); ++i) {
        if (robot.joint_names[static_cast<std::size_t>(i)] == name) j = i;
      }
      if (j < 0) c.fail("joints." + name, "not a joint of " + robot.urdf);
      s.initial_q[j] = q;
    }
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

void load_terrain(const Config& c, TerrainProfile& t) {
  c.check_keys({"profile", "width", "y", "run_out"});
  for (const auto& [x, z] : c.get_pairs<double>("profile")) t.points.emplace_back(x, z);
  t.width = c.get_or<double>("width", t.width);
  t.y = c.get_or<double>("y", t.y);
  t.run_out = c.get_or<double>("run_out", t.run_out);
  if (!(t.width > 0.0)) c.fail("width", "must be > 0 m");
  if (!(t.run_out >= 0.0)) c.fail("run_out", "must be >= 0 m");
  try {
    validate(t);
  } catch (const std::invalid_argument& e) {
    c.fail("profile", e.what());
  }
}

void load_payload(const Config& c, PayloadConfig& p) {
  c.check_keys({"link", "mass", "offset", "half_size"});
  p.link = c.get<std::string>("link");
  p.mass = c.get<double>("mass");
  if (!(p.mass > 0.0)) c.fail("mass", "must be > 0 kg");
  if (c.has("offset")) p.offset = c.get_eigen("offset", 3);
  p.half_size = c.get_or<double>("half_size", p.half_size);
  if (!(p.half_size > 0.0)) c.fail("half_size", "must be > 0 m");
}

/// Writes text to a new file beside `near` (so relative mesh paths still resolve) and removes it
/// when it goes out of scope.
struct TempFile {
  std::string path;
  TempFile(const std::string& near, const std::string& text) {
    const auto slash = near.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : near.substr(0, slash);
    path = dir + "/.rpc_payload_" + std::to_string(::getpid()) + "_" + std::to_string(reinterpret_cast<std::uintptr_t>(this)) +
           ".urdf";
    std::ofstream f(path);
    f << text;
    if (!f) throw std::runtime_error("SimRobot: cannot write " + path);
  }
  ~TempFile() { std::remove(path.c_str()); }
};

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("SimRobot: cannot read " + path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

std::string urdf_with_payload(const std::string& urdf_text, const PayloadConfig& p) {
  if (urdf_text.find("<link name=\"" + p.link + "\"") == std::string::npos)
    throw std::runtime_error("payload: no link '" + p.link + "' in the URDF");
  const auto end = urdf_text.rfind("</robot>");
  if (end == std::string::npos) throw std::runtime_error("payload: the URDF has no </robot>");
  const double s = 2.0 * p.half_size, I = p.mass * s * s / 6.0;  // solid cube
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "  <link name=\"rpc_payload\">\n"
                "    <inertial><origin xyz=\"0 0 0\"/><mass value=\"%.17g\"/>"
                "<inertia ixx=\"%.17g\" ixy=\"0\" ixz=\"0\" iyy=\"%.17g\" iyz=\"0\" izz=\"%.17g\"/></inertial>\n"
                "    <visual><geometry><box size=\"%.17g %.17g %.17g\"/></geometry></visual>\n"
                "  </link>\n"
                "  <joint name=\"rpc_payload_fixed\" type=\"fixed\"><parent link=\"%s\"/><child link=\"rpc_payload\"/>"
                "<origin xyz=\"%.17g %.17g %.17g\" rpy=\"0 0 0\"/></joint>\n",
                p.mass, I, I, I, s, s, s, p.link.c_str(), p.offset.x(), p.offset.y(), p.offset.z());
  return urdf_text.substr(0, end) + buf + urdf_text.substr(end);
}

SimConfig load_sim_config(const Config& c, const rpc::robot::RobotDescription& robot) {
  c.check_keys({"robot", "engine", "physics_substeps", "foot_contact_threshold", "ground_friction", "joint_damping",
                "joint_armature", "initial", "fixture", "noise", "payload", "terrain", "bridge"});
  SimConfig s;
  s.file = c.file();
  s.engine = c.get<std::string>("engine");
  if (s.engine != "mujoco" && s.engine != "ode") c.fail("engine", "expected mujoco or ode, got '" + s.engine + "'");
  s.substeps = c.get_or<int>("physics_substeps", 1);
  if (s.substeps < 1) c.fail("physics_substeps", "must be >= 1");
  s.spec.urdf_path = robot.urdf;
  s.spec.floating_base = robot.floating_base;
  s.spec.foot_frames = robot.foot_frames();
  s.spec.imu_frame = robot.imu_frame;
  s.spec.coupled = robot.couplings;
  s.spec.timestep = robot.servo_dt / s.substeps;
  s.foot_contact_threshold = c.get_or<double>("foot_contact_threshold", 5.0);
  s.spec.ground_friction = c.get_or<double>("ground_friction", 1.0);
  s.spec.joint_damping = c.get_or<double>("joint_damping", 0.0);
  s.spec.joint_armature = c.get_or<double>("joint_armature", 0.0);
  s.sole_clearance = robot.feet.empty() ? 0.0 : robot.feet.front().ground_height;
  s.initial_q = robot.nominal_q;
  s.effort_limit = robot.effort_max;
  if (c.has("initial")) load_initial(c.child("initial"), robot, s);
  if (c.has("payload")) load_payload(c.child("payload"), s.payload);
  if (c.has("terrain")) {
    load_terrain(c.child("terrain"), s.terrain);
    s.spec.terrain = terrain_boxes(s.terrain);
  }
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

SimRobot::SimRobot(const SimConfig& cfg) : cfg_(cfg), rng_(cfg.noise.seed) {
  SimRobotSpec spec = cfg_.spec;
  std::unique_ptr<TempFile> payload_urdf;  // the robot with its payload, for the engines only
  if (!cfg_.payload.link.empty()) {
    std::string text;
    try {
      text = urdf_with_payload(read_file(spec.urdf_path), cfg_.payload);
    } catch (const std::runtime_error& e) {
      throw ConfigError(cfg_.file + ": payload.link: " + e.what() + " (" + spec.urdf_path + ")");
    }
    payload_urdf = std::make_unique<TempFile>(spec.urdf_path, text);
    spec.urdf_path = payload_urdf->path;
  }
  try {
    backend_ = make_backend(cfg_.engine, spec);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(cfg_.file + ": engine: " + e.what());
  }
  const auto model = rpc::model::Model::from_urdf(
      spec.urdf_path, spec.floating_base ? rpc::model::BaseType::kFloating : rpc::model::BaseType::kFixed);
  if (cfg_.initial_q.size() != backend_->num_joints() || cfg_.effort_limit.size() != backend_->num_joints()) {
    throw std::invalid_argument("SimRobot: initial posture / effort limits do not have one entry per joint");
  }
  compute_initial_state(model);
  backend_->set_state(base0_, q0_, Eigen::VectorXd::Zero(q0_.size()));
  fixture_active_ = cfg_.fixture.enabled && cfg_.spec.floating_base;
  if (cfg_.spec.floating_base) root_body_ = backend_->body_index(model.bodies()[0].name);
  q_.setZero(backend_->num_joints());
  qd_.setZero(backend_->num_joints());
  tau_.setZero(backend_->num_joints());
  feet_.resize(cfg_.spec.foot_frames.size());
  backend_->joint_state(q_, qd_);
}

void SimRobot::compute_initial_state(const rpc::model::Model& model) {
  q0_ = cfg_.initial_q;
  base0_ = BaseState();
  if (!cfg_.spec.floating_base) return;
  base0_.quat_WB = Eigen::Quaterniond(Eigen::AngleAxisd(cfg_.base_yaw, Eigen::Vector3d::UnitZ()));
  base0_.pos_W << cfg_.base_xy.x(), cfg_.base_xy.y(), cfg_.base_height;
  if (cfg_.base_height_auto && !cfg_.spec.foot_frames.empty()) {
    Eigen::VectorXd q = rpc::model::neutral_configuration(model);
    q.segment<4>(3) << base0_.quat_WB.w(), base0_.quat_WB.x(), base0_.quat_WB.y(), base0_.quat_WB.z();
    for (const auto& j : model.joints()) q[j.idx_q] = q0_[model.joint_index(j.name)];
    rpc::model::Data data(model);
    rpc::model::forward_kinematics(model, data, q);
    double lowest = 1e9;
    for (const auto& f : cfg_.spec.foot_frames) {
      lowest = std::min(lowest, data.X_WF[static_cast<std::size_t>(model.frame_index(f))].p.z());
    }
    base0_.pos_W.z() = cfg_.sole_clearance - lowest + terrain_height(cfg_.terrain, cfg_.base_xy.x(), cfg_.base_xy.y());
  }
}

bool SimRobot::push(const Push& p, std::string* error) {
  int body = -1;
  try {
    body = backend_->body_index(p.body);
  } catch (const std::exception& e) {
    if (error != nullptr) *error = e.what();
    return false;
  }
  if (!p.force_W.allFinite() || !p.torque_W.allFinite() || !std::isfinite(p.duration) || p.duration < 0.0) {
    if (error != nullptr) *error = "push with NaN/Inf or a negative duration refused";
    return false;
  }
  ActivePush* slot = &pushes_[0];
  for (ActivePush& a : pushes_) {
    if (a.body < 0) {
      slot = &a;
      break;
    }
    if (a.end < slot->end) slot = &a;
  }
  slot->body = body;
  slot->force = p.force_W;
  slot->torque = p.torque_W;
  slot->start = p.start_utime;
  slot->end = p.start_utime + static_cast<int64_t>(std::llround(p.duration * 1e6));
  return true;
}

void SimRobot::apply_external_wrenches(int64_t utime) {
  num_wrenches_ = 0;
  auto add = [this](int body, const Eigen::Vector3d& f, const Eigen::Vector3d& t) {
    for (int i = 0; i < num_wrenches_; ++i) {
      if (wrenches_[static_cast<std::size_t>(i)].body == body) {
        wrenches_[static_cast<std::size_t>(i)].force += f;
        wrenches_[static_cast<std::size_t>(i)].torque += t;
        return;
      }
    }
    wrenches_[static_cast<std::size_t>(num_wrenches_++)] = Wrench{body, f, t};
  };
  if (fixture_active_) {
    BaseState b;
    backend_->base_state(b);
    const Eigen::AngleAxisd err(base0_.quat_WB * b.quat_WB.conjugate());
    add(root_body_, cfg_.fixture.kp * (base0_.pos_W - b.pos_W) - cfg_.fixture.kd * b.lin_vel_W,
        0.1 * cfg_.fixture.kp * err.angle() * err.axis() - 0.1 * cfg_.fixture.kd * b.ang_vel_W);
  }
  for (ActivePush& a : pushes_) {
    if (a.body < 0) continue;
    if (utime >= a.end) {
      a.body = -1;
      continue;
    }
    if (utime >= a.start) add(a.body, a.force, a.torque);
  }
  for (int i = 0; i < num_last_wrenches_; ++i) {  // clear what is no longer pushed
    const int body = last_wrenches_[static_cast<std::size_t>(i)].body;
    bool still = false;
    for (int k = 0; k < num_wrenches_; ++k) still = still || wrenches_[static_cast<std::size_t>(k)].body == body;
    if (!still) backend_->set_external_wrench(body, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
  for (int i = 0; i < num_wrenches_; ++i) {
    const Wrench& w = wrenches_[static_cast<std::size_t>(i)];
    backend_->set_external_wrench(w.body, w.force, w.torque);
  }
  last_wrenches_ = wrenches_;
  num_last_wrenches_ = num_wrenches_;
}

void SimRobot::step(const rpc::interface::JointTargets& t, int64_t utime) {
  if (fixture_active_ && cfg_.fixture.release_after > 0 && static_cast<double>(utime) * 1e-6 >= cfg_.fixture.release_after) {
    fixture_active_ = false;
  }
  apply_external_wrenches(utime);
  for (int k = 0; k < cfg_.substeps; ++k) {
    backend_->joint_state(q_, qd_);
    tau_ = t.tau_ff + t.kp.cwiseProduct(t.q_des - q_) + t.kd.cwiseProduct(t.qd_des - qd_);
    tau_ = tau_.cwiseMax(-cfg_.effort_limit).cwiseMin(cfg_.effort_limit);
    backend_->step(tau_);
  }
  backend_->joint_state(q_, qd_);
}

void SimRobot::read(rpc::interface::SensorData& out) {
  backend_->joint_state(q_, qd_);
  const NoiseConfig& nz = cfg_.noise;
  const bool noisy = nz.any();
  for (int j = 0; j < num_joints(); ++j) {
    out.q[j] = q_[j] + (noisy ? nz.joint_pos_std * normal_(rng_) : 0.0);
    out.qd[j] = qd_[j] + (noisy ? nz.joint_vel_std * normal_(rng_) : 0.0);
  }
  out.tau = tau_;
  ImuReading imu;
  backend_->imu(imu);
  out.imu_quat_WI = imu.quat_WI;
  for (int k = 0; k < 3; ++k) {
    out.imu_gyro_I[k] = imu.gyro_I[k] + nz.gyro_bias[k] + (noisy ? nz.gyro_std * normal_(rng_) : 0.0);
    out.imu_accel_I[k] = imu.accel_I[k] + nz.accel_bias[k] + (noisy ? nz.accel_std * normal_(rng_) : 0.0);
  }
  backend_->feet(feet_);
  for (std::size_t i = 0; i < feet_.size(); ++i) out.foot_wrench_S.col(static_cast<Eigen::Index>(i)) = feet_[i].wrench_S;
}

void SimRobot::read_truth(rpc::interface::GroundTruth& out) {
  BaseState b;
  backend_->base_state(b);
  out.base_pos_W = b.pos_W;
  out.base_quat_WB = b.quat_WB;
  out.base_lin_vel_W = b.lin_vel_W;
  out.base_ang_vel_W = b.ang_vel_W;
  backend_->com(out.com_W, out.com_vel_W);
  backend_->feet(feet_);
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    out.foot_contact[i] = feet_[i].force_W.z() > cfg_.foot_contact_threshold ? 1 : 0;
    out.foot_force_W.col(static_cast<Eigen::Index>(i)) = feet_[i].force_W;
  }
  out.num_other_contacts = backend_->non_foot_ground_contacts();
}

}  // namespace rpc::sim
