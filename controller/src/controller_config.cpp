#include "rpc/controller/controller_config.hpp"

#include <algorithm>

#include "rpc/config/config.hpp"
#include "rpc/robot/robot_description.hpp"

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

// A contact on one of the robot file's feet: its frame, type and sole size come from there.
ContactSpec load_contact(const Config& c, const rpc::robot::RobotDescription& robot) {
  c.check_keys({"foot", "mu", "max_fz"});
  ContactSpec s;
  s.name = c.get<std::string>("foot");
  const int f = robot.foot_index(s.name);
  if (f < 0) c.fail("foot", "'" + s.name + "' is not a foot of " + robot.file);
  const auto& foot = robot.feet[static_cast<std::size_t>(f)];
  s.type = foot.type == rpc::robot::FootType::kSurface ? "surface" : "point";
  s.frame = foot.frame;
  s.half_length = foot.half_length;
  s.half_width = foot.half_width;
  s.mu = c.get<double>("mu");
  s.max_fz = c.get<double>("max_fz");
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
  m.check_keys({"hands", "gripper_joint", "gripper_open", "gripper_closed", "postures"});
  if (m.has("hands")) {
    for (const Config& h : m.list("hands")) {
      h.check_keys({"name", "pos_task", "ori_task", "reference", "duration", "ki", "ki_max_acc"});
      HandSpec s;
      s.name = h.get<std::string>("name");
      s.pos_task = h.get<std::string>("pos_task");
      s.ori_task = h.get<std::string>("ori_task");
      s.reference = h.get_or<std::string>("reference", "world");
      if (s.reference != "world" && s.reference != "torso") {
        throw ConfigError(h.where("reference", "expected world or torso"));
      }
      s.duration = h.get_or<double>("duration", 2.0);
      s.ki = h.get_or<double>("ki", 0.0);
      s.ki_max_acc = h.get_or<double>("ki_max_acc", s.ki_max_acc);
      if (!(s.ki >= 0.0)) throw ConfigError(h.where("ki", "must be >= 0"));
      if (!(s.ki_max_acc > 0.0)) throw ConfigError(h.where("ki_max_acc", "must be > 0"));
      cfg.hands.push_back(s);
    }
  }
  if (m.has("postures")) {
    const Config ps = m.child("postures");
    for (const std::string& name : ps.keys()) {
      const Config p = ps.child(name);
      p.check_keys({"duration", "joints"});
      PostureSpec s;
      s.name = name;
      s.duration = p.get<double>("duration");
      if (!(s.duration > 0.0)) throw ConfigError(p.where("duration", "must be > 0"));
      s.joints = p.get_map<double>("joints");
      if (s.joints.empty()) throw ConfigError(p.where("joints", "no joints"));
      for (const auto& j : s.joints) {
        if (!cfg.model) break;
        const auto& joints = cfg.model->joints();
        const bool known = std::any_of(joints.begin(), joints.end(), [&](const auto& mj) { return mj.name == j.first; });
        if (!known) throw ConfigError(p.child("joints").where(j.first, "not a joint of " + cfg.urdf));
      }
      cfg.postures.push_back(s);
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
  c.check_keys({"robot", "wbc", "joint_gains", "contacts", "tasks", "locomotion", "manipulation", "ihwbc", "wbic",
                "walking", "mpc"});
  ControllerConfig cfg;
  cfg.file = path;
  const rpc::robot::RobotDescription robot = rpc::robot::load_robot_of(c);
  cfg.robot = robot.name;
  cfg.model = robot.model;
  cfg.urdf = robot.urdf;
  cfg.floating_base = robot.floating_base;
  cfg.servo_dt = robot.servo_dt;
  cfg.torso_frame = robot.torso_frame;
  cfg.com_height = robot.com_height;
  cfg.gravity = robot.gravity();
  cfg.couplings = robot.couplings;
  for (int j = 0; j < robot.num_joints(); ++j) {  // the actuated joints' nominal posture
    if (robot.effort_max[j] > 0.0 && robot.nominal_q[j] != 0.0) {
      cfg.nominal_posture[robot.joint_names[static_cast<std::size_t>(j)]] = robot.nominal_q[j];
    }
  }
  cfg.wbc = c.get<std::string>("wbc");
  if (cfg.wbc != "ihwbc" && cfg.wbc != "wbic") throw ConfigError(c.where("wbc", "expected ihwbc or wbic, got '" + cfg.wbc + "'"));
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
  if (c.has("contacts")) {
    for (const Config& k : c.list("contacts")) cfg.contacts.push_back(load_contact(k, robot));
  }
  for (const Config& t : c.list("tasks")) cfg.tasks.push_back(load_task(t));
  if (c.has("locomotion")) load_locomotion(c.child("locomotion"), cfg);
  if (c.has("manipulation")) load_manipulation(c.child("manipulation"), cfg);
  load_wbc(c, cfg);
  if (c.has("walking")) load_walking_config(c.child("walking"), robot, cfg.walking);
  if (c.has("mpc")) {
    const Config m = c.child("mpc");
    load_mpc_locomotion_config(m, robot, cfg.mpc);
    for (const MpcFootSpec& f : cfg.mpc.feet) {
      bool found = false;
      for (const ContactSpec& k : cfg.contacts) found = found || k.name == f.contact;
      if (!found) throw ConfigError(m.where("feet", "'" + f.contact + "' is not among contacts:"));
      bool task = false;
      for (const TaskSpec& t : cfg.tasks) task = task || (t.name == f.pos_task && t.type == "link_pos");
      if (!task) throw ConfigError(m.where("feet", "pos_task '" + f.pos_task + "' is not a link_pos task of tasks:"));
    }
  }
  return cfg;
}

}  // namespace rpc::controller
