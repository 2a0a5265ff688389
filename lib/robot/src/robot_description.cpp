#include "rpc/robot/robot_description.hpp"

#include <sys/stat.h>

#include <cmath>
#include <limits>
#include <set>

namespace rpc::robot {
namespace {

using rpc::config::Config;
using rpc::config::ConfigError;

bool exists(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0;
}

FootSpec load_foot(const Config& c, const rpc::model::Model& model) {
  c.check_keys({"name", "frame", "side", "type", "half_length", "half_width", "ground_height"});
  FootSpec f;
  f.name = c.get<std::string>("name");
  f.frame = c.get<std::string>("frame");
  try {
    model.frame_index(f.frame);
  } catch (const std::exception& e) {
    c.fail("frame", e.what());
  }
  const std::string side = c.get_or<std::string>("side", "none");
  if (side == "left") {
    f.side = Side::kLeft;
  } else if (side == "right") {
    f.side = Side::kRight;
  } else if (side != "none") {
    c.fail("side", "expected left, right or none, got '" + side + "'");
  }
  const std::string type = c.get<std::string>("type");
  if (type == "surface") {
    f.type = FootType::kSurface;
    f.half_length = c.get<double>("half_length");
    f.half_width = c.get<double>("half_width");
    if (!(f.half_length > 0.0)) c.fail("half_length", "must be > 0");
    if (!(f.half_width > 0.0)) c.fail("half_width", "must be > 0");
  } else if (type == "point") {
    f.type = FootType::kPoint;
  } else {
    c.fail("type", "expected surface or point, got '" + type + "'");
  }
  f.ground_height = c.get_or<double>("ground_height", 0.0);
  if (f.ground_height < 0.0) c.fail("ground_height", "must be >= 0");
  return f;
}

int joint_of(const Config& c, const std::string& key, const std::string& name, const rpc::model::Model& model) {
  try {
    return model.joint_index(name);
  } catch (const std::exception& e) {
    c.fail(key, e.what());
  }
}

void load_safety(const Config& c, RobotDescription& d) {
  SafetySpec& s = d.safety;
  s.damping_kd.setConstant(d.num_joints(), 2.0);
  if (!c.has("safety")) return;
  const Config sc = c.child("safety");
  sc.check_keys({"command_timeout", "hold_time", "gain_ramp_time", "shutdown_damping_time", "damping_kd"});
  s.command_timeout = sc.get_or<double>("command_timeout", s.command_timeout);
  s.hold_time = sc.get_or<double>("hold_time", s.hold_time);
  s.gain_ramp_time = sc.get_or<double>("gain_ramp_time", s.gain_ramp_time);
  s.shutdown_damping_time = sc.get_or<double>("shutdown_damping_time", s.shutdown_damping_time);
  if (!(s.shutdown_damping_time >= 0.0 && s.shutdown_damping_time <= 10.0)) {
    sc.fail("shutdown_damping_time", "must be in [0, 10] s");
  }
  if (!(s.command_timeout > 0.0)) sc.fail("command_timeout", "must be > 0");
  if (!(s.hold_time >= 0.0)) sc.fail("hold_time", "must be >= 0");
  if (!(s.gain_ramp_time >= 0.0)) sc.fail("gain_ramp_time", "must be >= 0");
  if (sc.has("damping_kd") && sc.node()["damping_kd"].IsMap()) {
    const Config dk = sc.child("damping_kd");
    s.damping_kd.setConstant(dk.get<double>("default"));
    for (const std::string& joint : dk.keys()) {
      if (joint == "default") continue;
      s.damping_kd[joint_of(dk, joint, joint, *d.model)] = dk.get<double>(joint);
    }
  } else if (sc.has("damping_kd")) {
    s.damping_kd.setConstant(sc.get<double>("damping_kd"));
  }
  if ((s.damping_kd.array() < 0.0).any()) sc.fail("damping_kd", "must be >= 0");
}

}  // namespace

std::vector<std::string> RobotDescription::foot_frames() const {
  std::vector<std::string> out;
  for (const auto& f : feet) out.push_back(f.frame);
  return out;
}


int RobotDescription::foot_index(const std::string& n) const {
  for (std::size_t i = 0; i < feet.size(); ++i) {
    if (feet[i].name == n) return static_cast<int>(i);
  }
  return -1;
}

double RobotDescription::omega() const { return com_height > 0.0 ? std::sqrt(gravity() / com_height) : 0.0; }

std::string robot_file(const std::string& robot) {
  if (robot.size() > 5 && robot.compare(robot.size() - 5, 5, ".yaml") == 0) return robot;
  const std::string rel = "config/robots/" + robot + "/robot.yaml";
  if (exists(rel)) return rel;
  const std::string abs = std::string(RPC_SOURCE_DIR) + "/" + rel;
  return exists(abs) ? abs : rel;
}

RobotDescription load_robot(const std::string& robot) {
  const std::string file = robot_file(robot);
  const Config c = Config::load(file);
  c.check_keys({"name", "urdf", "base", "servo_dt", "imu_frame", "torso_frame", "feet", "couplings",
                "nominal_posture", "com_height", "joint_limits", "safety"});
  RobotDescription d;
  d.file = file;
  d.name = c.get<std::string>("name");
  d.urdf = rpc::config::resolve_path(c.get<std::string>("urdf"), file);
  const std::string base = c.get<std::string>("base");
  if (base != "floating" && base != "fixed") c.fail("base", "expected floating or fixed, got '" + base + "'");
  d.floating_base = base == "floating";
  d.servo_dt = c.get<double>("servo_dt");
  if (!(d.servo_dt > 0.0 && d.servo_dt <= 0.1)) c.fail("servo_dt", "must be in (0, 0.1] s");
  try {
    d.model = std::make_shared<const rpc::model::Model>(rpc::model::Model::from_urdf(
        d.urdf, d.floating_base ? rpc::model::BaseType::kFloating : rpc::model::BaseType::kFixed));
  } catch (const std::exception& e) {
    c.fail("urdf", e.what());
  }
  const auto& model = *d.model;
  d.imu_frame = c.get<std::string>("imu_frame");
  try {
    model.frame_index(d.imu_frame);
  } catch (const std::exception& e) {
    c.fail("imu_frame", e.what());
  }
  d.torso_frame = c.get_or<std::string>("torso_frame", "");
  if (!d.torso_frame.empty()) {
    try {
      model.frame_index(d.torso_frame);
    } catch (const std::exception& e) {
      c.fail("torso_frame", e.what());
    }
  }
  if (c.has("feet")) {
    std::set<std::string> names;
    for (const Config& f : c.list("feet")) {
      d.feet.push_back(load_foot(f, model));
      if (!names.insert(d.feet.back().name).second) f.fail("name", "duplicate foot '" + d.feet.back().name + "'");
    }
  }
  if (d.floating_base && d.feet.empty()) c.fail("feet", "a floating-base robot needs its feet");
  const int nj = static_cast<int>(model.joints().size());
  for (const auto& j : model.joints()) d.joint_names.push_back(j.name);
  d.nominal_q.setZero(nj);
  d.q_min.resize(nj);
  d.q_max.resize(nj);
  d.qd_max.resize(nj);
  d.effort_max.resize(nj);
  for (int i = 0; i < nj; ++i) {
    const auto& j = model.joints()[static_cast<std::size_t>(i)];
    d.q_min[i] = j.lower;
    d.q_max[i] = j.upper;
    d.qd_max[i] = j.velocity_limit;
    d.effort_max[i] = j.effort_limit;
  }
  std::vector<rpc::model::JointCoupling> extra;
  if (c.has("couplings")) {
    for (const Config& cc : c.list("couplings")) {
      cc.check_keys({"joint", "master", "ratio", "offset"});
      rpc::model::JointCoupling s(cc.get<std::string>("joint"), cc.get<std::string>("master"),
                                  cc.get_or<double>("ratio", 1.0), cc.get_or<double>("offset", 0.0));
      const int ij = joint_of(cc, "joint", s.slave, model);
      joint_of(cc, "master", s.master, model);
      if (s.slave == s.master) cc.fail("master", "a joint cannot drive itself");
      if (d.effort_max[ij] != 0.0) {
        cc.fail("joint", "'" + s.slave + "' has an effort limit in the URDF: a coupled (driven) joint is passive (effort 0)");
      }
      extra.push_back(s);
    }
  }
  try {
    d.couplings = rpc::model::merge_couplings(model, extra);
  } catch (const std::exception& e) {
    c.fail("couplings", e.what());
  }
  if (c.has("nominal_posture")) {
    for (const auto& [name, q] : c.get_map<double>("nominal_posture")) {
      const int i = joint_of(c, "nominal_posture." + name, name, model);
      d.nominal_q[i] = q;
    }
  }
  for (const auto& cp : d.couplings) {  // the posture satisfies the couplings
    const int ij = model.joint_index(cp.slave), im = model.joint_index(cp.master);
    const double want = cp.ratio * d.nominal_q[im] + cp.offset;
    if (std::abs(d.nominal_q[ij] - want) > 1e-9) {
      if (d.nominal_q[ij] != 0.0) {
        c.fail("nominal_posture." + cp.slave, "violates its coupling to " + cp.master + " (expected " +
                                                  std::to_string(want) + ")");
      }
      d.nominal_q[ij] = want;
    }
  }
  d.com_height = d.floating_base ? c.get<double>("com_height") : c.get_or<double>("com_height", 0.0);
  if (d.floating_base && !(d.com_height > 0.0)) c.fail("com_height", "must be > 0 for a floating-base robot");
  if (c.has("joint_limits")) {
    const Config lim = c.child("joint_limits");
    for (const std::string& name : lim.keys()) {
      const int i = joint_of(lim, name, name, model);
      const Config jl = lim.child(name);
      jl.check_keys({"q", "velocity", "effort"});
      if (jl.has("q")) {
        const auto [lo, hi] = jl.get_range("q");
        if (lo < d.q_min[i] - 1e-12 || hi > d.q_max[i] + 1e-12) {
          jl.fail("q", "wider than the URDF's [" + std::to_string(d.q_min[i]) + ", " + std::to_string(d.q_max[i]) + "]");
        }
        d.q_min[i] = lo;
        d.q_max[i] = hi;
      }
      if (jl.has("velocity")) d.qd_max[i] = jl.get<double>("velocity");
      if (jl.has("effort")) {
        const double e = jl.get<double>("effort");
        if (e < 0.0 || e > d.effort_max[i]) jl.fail("effort", "must be in [0, the URDF's " + std::to_string(d.effort_max[i]) + "]");
        d.effort_max[i] = e;
      }
    }
  }
  load_safety(c, d);
  for (int i = 0; i < nj; ++i) {
    if (d.nominal_q[i] < d.q_min[i] - 1e-9 || d.nominal_q[i] > d.q_max[i] + 1e-9) {
      c.fail("nominal_posture." + d.joint_names[static_cast<std::size_t>(i)], "outside the joint's limits");
    }
  }
  return d;
}

RobotDescription load_robot_of(const Config& cfg, const std::string& key) {
  const std::string robot = cfg.get<std::string>(key);
  const std::string file = robot_file(robot);
  if (!exists(file)) cfg.fail(key, "no robot file " + file + " (config/robots/<robot>/robot.yaml or a path)");
  return load_robot(robot);
}

}  // namespace rpc::robot
