#include "rpc/controller/mpc_model.hpp"

#include <stdexcept>

#include "rpc/config/config.hpp"
#include "rpc/model/kinematics.hpp"

namespace rpc::controller {

using rpc::config::ConfigError;

rpc::mpc::GaitTable make_mpc_gait(const MpcLocomotionConfig& cfg) {
  if (cfg.gait == "stand") return make_stand_gait(cfg);
  if (cfg.gait == "biped_walk") {
    return rpc::mpc::GaitTable::biped_walk(cfg.gait_period / 2.0 - cfg.double_support, cfg.double_support);
  }
  return rpc::mpc::GaitTable::quadruped(cfg.gait, cfg.gait_period);
}

rpc::mpc::GaitTable make_stand_gait(const MpcLocomotionConfig& cfg) {
  return rpc::mpc::GaitTable::stand(static_cast<int>(cfg.feet.size()), cfg.gait_period);
}

std::unique_ptr<rpc::model::RobotSystem> make_mpc_robot(const ControllerConfig& cc) {
  std::vector<std::string> frames;
  for (const ContactSpec& c : cc.contacts) frames.push_back(c.frame);
  rpc::model::Model model = cc.model ? rpc::model::Model(*cc.model)
                                     : rpc::model::Model::from_urdf(cc.urdf, cc.floating_base ? rpc::model::BaseType::kFloating
                                                                                             : rpc::model::BaseType::kFixed);
  return std::make_unique<rpc::model::RobotSystem>(std::move(model), frames);
}

MpcModel make_mpc_model(const ControllerConfig& cc, const MpcLocomotionConfig& cfg, rpc::model::RobotSystem& robot) {
  const std::string where = cc.file + ": mpc";
  MpcModel m;
  m.height = cfg.height > 0.0 ? cfg.height : cc.com_height;
  if (!(m.height > 0.0)) throw ConfigError(where + ".height: 0 and the robot file has no com_height");
  for (const MpcFootSpec& f : cfg.feet) {
    int i = -1;
    for (std::size_t k = 0; k < cc.contacts.size(); ++k) {
      if (cc.contacts[k].name == f.contact) i = static_cast<int>(k);
    }
    if (i < 0) throw ConfigError(where + ".feet: '" + f.contact + "' is not among contacts:");
    m.contact_index.push_back(i);
    m.frame_index.push_back(robot.tracked_index(cc.contacts[static_cast<std::size_t>(i)].frame));
  }
  // The single rigid body and the nominal footholds of the standing robot (nominal posture,
  // base at the origin, level).
  const auto& model = robot.model();
  Eigen::VectorXd q = rpc::model::neutral_configuration(model);
  for (const auto& [name, value] : cc.nominal_posture) {
    q[model.joints()[static_cast<std::size_t>(model.joint_index(name))].idx_q] = value;
  }
  robot.update(q, Eigen::VectorXd::Zero(model.nv()));
  const Eigen::Vector3d com = robot.com();
  rpc::mpc::LocomotionMpcConfig& lc = m.config;
  lc.mpc.horizon = cfg.horizon;
  lc.mpc.dt = cfg.dt;
  lc.mpc.mass = robot.data().mass;
  lc.mpc.body_inertia = robot.centroidal_inertia().bottomRightCorner<3, 3>();
  lc.mpc.gravity = Eigen::Vector3d(0.0, 0.0, -cc.gravity);
  lc.mpc.state_weight = cfg.state_weight;
  lc.mpc.terminal_weight_scale = cfg.terminal_weight_scale;
  lc.mpc.input_weight.setConstant(cfg.input_weight);
  for (std::size_t c = 0; c < cfg.feet.size(); ++c) {
    const ContactSpec& k = cc.contacts[static_cast<std::size_t>(m.contact_index[c])];
    rpc::mpc::ContactSpec s;
    s.name = k.name;
    s.type = k.type == "surface" ? rpc::mpc::ContactType::Surface : rpc::mpc::ContactType::Point;
    s.mu = k.mu;
    s.fz_max = k.max_fz;
    s.half_length = k.half_length;
    s.half_width = k.half_width;
    lc.mpc.contacts.push_back(s);
    const MpcFootSpec& fs = cfg.feet[c];
    const Eigen::Vector3d p = robot.frame_pose(m.frame_index[c]).p;
    if (fs.has_foothold) {
      lc.hip_H.emplace_back(fs.foothold.x(), fs.foothold.y(), 0.0);
    } else {
      lc.hip_H.emplace_back(p.x() - com.x(), p.y() - com.y(), 0.0);
    }
  }
  lc.height = m.height;
  lc.foot_placement = cfg.foot_placement;
  lc.foot_placement.height = m.height;
  lc.foot_placement.gravity = cc.gravity;
  lc.contact_events = cfg.contact_events;
  try {
    lc.validate();
    if (make_mpc_gait(cfg).num_feet() != static_cast<int>(cfg.feet.size())) {
      throw std::invalid_argument("gait '" + cfg.gait + "' does not have one entry per foot");
    }
  } catch (const std::invalid_argument& e) {
    throw ConfigError(where + ": " + e.what());
  }
  return m;
}

}  // namespace rpc::controller
