#include "rpc/controller/controller_config.hpp"

#include "rpc/config/config.hpp"

namespace rpc::controller {

using rpc::config::Config;
using rpc::config::ConfigError;

namespace {

Eigen::VectorXd gain(const Config& c, const char* key, double fallback) {
  if (!c.has(key)) return Eigen::VectorXd::Constant(1, fallback);
  if (c.node()[key].IsScalar()) return Eigen::VectorXd::Constant(1, c.get<double>(key));
  return c.get_eigen(key);
}

TaskSpec load_task(const Config& t) {
  t.check_keys({"name", "type", "frame", "joints", "kp", "kd", "weight"});
  TaskSpec s;
  s.name = t.get<std::string>("name");
  s.type = t.get<std::string>("type");
  const bool framed = s.type == "link_pos" || s.type == "link_ori";
  if (s.type != "com" && s.type != "com_xy" && !framed && s.type != "joint" && s.type != "selected_joint" &&
      s.type != "cam" && s.type != "wbo") {
    throw ConfigError(t.where("type", "unknown task type '" + s.type +
                                          "' (com, com_xy, link_pos, link_ori, joint, selected_joint, cam, wbo)"));
  }
  if (framed) s.frame = t.get<std::string>("frame");
  if (s.type == "selected_joint") s.joints = t.get_vector<std::string>("joints");
  s.kp = gain(t, "kp", 0.0);
  s.kd = gain(t, "kd", 0.0);
  s.weight = gain(t, "weight", 1.0);
  return s;
}

ContactSpec load_contact(const Config& c) {
  c.check_keys({"name", "type", "frame", "mu", "half_length", "half_width", "max_fz"});
  ContactSpec s;
  s.name = c.get<std::string>("name");
  s.type = c.get<std::string>("type");
  if (s.type != "surface" && s.type != "point") {
    throw ConfigError(c.where("type", "expected surface or point, got '" + s.type + "'"));
  }
  s.frame = c.get<std::string>("frame");
  s.mu = c.get<double>("mu");
  s.max_fz = c.get<double>("max_fz");
  if (s.type == "surface") {
    s.half_length = c.get<double>("half_length");
    s.half_width = c.get<double>("half_width");
  }
  if (!(s.mu > 0.0)) throw ConfigError(c.where("mu", "must be > 0"));
  return s;
}

void load_locomotion(const Config& l, ControllerConfig& cfg) {
  l.check_keys({"initialize_duration", "stand_up_duration", "sway_amplitude", "sway_frequency",
                "contact_ramp_duration"});
  cfg.initialize_duration = l.get_or<double>("initialize_duration", cfg.initialize_duration);
  cfg.stand_up_duration = l.get_or<double>("stand_up_duration", cfg.stand_up_duration);
  cfg.contact_ramp_duration = l.get_or<double>("contact_ramp_duration", cfg.contact_ramp_duration);
  if (l.has("sway_amplitude")) cfg.sway_amplitude = l.get_eigen("sway_amplitude", 3);
  cfg.sway_frequency = l.get_or<double>("sway_frequency", cfg.sway_frequency);
}

void load_manipulation(const Config& m, ControllerConfig& cfg) {
  m.check_keys({"hands", "gripper_joint", "gripper_open", "gripper_closed"});
  if (m.has("hands")) {
    for (const Config& h : m.list("hands")) {
      h.check_keys({"name", "pos_task", "ori_task", "reference", "duration"});
      HandSpec s;
      s.name = h.get<std::string>("name");
      s.pos_task = h.get<std::string>("pos_task");
      s.ori_task = h.get<std::string>("ori_task");
      s.reference = h.get_or<std::string>("reference", "world");
      if (s.reference != "world" && s.reference != "torso") {
        throw ConfigError(h.where("reference", "expected world or torso"));
      }
      s.duration = h.get_or<double>("duration", 2.0);
      cfg.hands.push_back(s);
    }
  }
  cfg.gripper_joint = m.get_or<std::string>("gripper_joint", "");
  cfg.gripper_open = m.get_or<double>("gripper_open", 0.0);
  cfg.gripper_closed = m.get_or<double>("gripper_closed", 0.0);
}

void load_wbc(const Config& c, ControllerConfig& cfg) {
  if (c.has("ihwbc")) {
    const Config w = c.child("ihwbc");
    w.check_keys({"lambda_qddot", "lambda_rf", "w_contact", "torque_limits", "integrator"});
    cfg.ihwbc.lambda_qddot = w.get_or<double>("lambda_qddot", cfg.ihwbc.lambda_qddot);
    cfg.ihwbc.lambda_rf = w.get_or<double>("lambda_rf", cfg.ihwbc.lambda_rf);
    cfg.ihwbc.w_contact = w.get_or<double>("w_contact", cfg.ihwbc.w_contact);
    cfg.ihwbc.torque_limits = w.get_or<bool>("torque_limits", false);
    if (w.has("integrator")) {
      const Config i = w.child("integrator");
      i.check_keys({"vel_cutoff_hz", "pos_cutoff_hz", "max_pos_err"});
      cfg.ihwbc.integrator.vel_cutoff_hz = i.get_or<double>("vel_cutoff_hz", cfg.ihwbc.integrator.vel_cutoff_hz);
      cfg.ihwbc.integrator.pos_cutoff_hz = i.get_or<double>("pos_cutoff_hz", cfg.ihwbc.integrator.pos_cutoff_hz);
      cfg.ihwbc.integrator.max_pos_err = i.get_or<double>("max_pos_err", cfg.ihwbc.integrator.max_pos_err);
    }
  }
  cfg.ihwbc.integrator.dt = cfg.servo_dt;
  if (c.has("wbic")) {
    const Config w = c.child("wbic");
    w.check_keys({"w_floating", "w_rf"});
    cfg.wbic.w_floating = w.get_or<double>("w_floating", cfg.wbic.w_floating);
    cfg.wbic.w_rf = w.get_or<double>("w_rf", cfg.wbic.w_rf);
  }
}

}  // namespace

ControllerConfig load_controller_config(const std::string& path) {
  const Config c = Config::load(path);
  c.check_keys({"robot", "urdf", "floating_base", "wbc", "servo_dt", "joint_gains", "nominal_posture", "torso_frame",
                "com_height", "rolling_joints", "contacts", "tasks", "locomotion", "manipulation", "ihwbc", "wbic", "walking"});
  ControllerConfig cfg;
  cfg.file = path;
  cfg.robot = c.get<std::string>("robot");
  cfg.urdf = c.get<std::string>("urdf");
  cfg.floating_base = c.get<bool>("floating_base");
  cfg.wbc = c.get<std::string>("wbc");
  if (cfg.wbc != "ihwbc" && cfg.wbc != "wbic") throw ConfigError(c.where("wbc", "expected ihwbc or wbic, got '" + cfg.wbc + "'"));
  cfg.servo_dt = c.get<double>("servo_dt");
  const Config g = c.child("joint_gains");
  g.check_keys({"kp", "kd", "overrides"});
  cfg.joint_kp = g.get<double>("kp");
  cfg.joint_kd = g.get<double>("kd");
  if (g.has("overrides")) {
    const Config o = g.child("overrides");
    for (const auto& j : o.keys()) {
      const Config jo = o.child(j);
      jo.check_keys({"kp", "kd"});
      cfg.joint_gain_overrides[j] = {jo.get<double>("kp"), jo.get<double>("kd")};
    }
  }
  if (c.has("nominal_posture")) {
    const Config n = c.child("nominal_posture");
    for (const auto& j : n.keys()) cfg.nominal_posture[j] = n.get<double>(j);
  }
  cfg.torso_frame = c.get_or<std::string>("torso_frame", "");
  cfg.com_height = c.get_or<double>("com_height", 0.0);
  if (c.has("rolling_joints")) {
    const YAML::Node pairs = c.node()["rolling_joints"];
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (!pairs[i].IsSequence() || pairs[i].size() != 2) {
        throw ConfigError(c.where("rolling_joints[" + std::to_string(i) + "]", "expected [proximal, distal]"));
      }
      cfg.rolling_joints.emplace_back(pairs[i][0].as<std::string>(), pairs[i][1].as<std::string>());
    }
  }
  if (c.has("contacts")) {
    for (const Config& k : c.list("contacts")) cfg.contacts.push_back(load_contact(k));
  }
  for (const Config& t : c.list("tasks")) cfg.tasks.push_back(load_task(t));
  if (c.has("locomotion")) load_locomotion(c.child("locomotion"), cfg);
  if (c.has("manipulation")) load_manipulation(c.child("manipulation"), cfg);
  load_wbc(c, cfg);
  if (c.has("walking")) load_walking_config(c.child("walking"), cfg.walking);
  return cfg;
}

}  // namespace rpc::controller
