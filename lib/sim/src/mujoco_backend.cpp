#include "rpc/sim/mujoco_backend.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rpc::sim {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Inserts a site into the body named `body` of a MuJoCo-written MJCF text.
void add_imu_site(std::string& xml, const std::string& body) {
  const std::string open = "<body name=\"" + body + "\"";
  const std::size_t at = xml.find(open);
  if (at == std::string::npos) throw std::runtime_error("sim: MuJoCo model has no body '" + body + "' for the IMU");
  const std::size_t close = xml.find('>', at);
  const std::string site = "<site name=\"rpc_imu\"/>";
  if (xml[close - 1] == '/') {  // <body .../>  ->  <body ...><site/></body>
    xml.replace(close - 1, 2, ">" + site + "</body>");
  } else {
    xml.insert(close + 1, site);
  }
}

std::string extension_xml(const rpc::model::Model& model, const SimRobotSpec& spec,
                          const std::vector<rpc::model::JointCoupling>& couplings) {
  std::ostringstream x;
  x.precision(17);
  x << "  <actuator>\n";
  for (const auto& j : model.joints()) {
    if (j.effort_limit <= 0.0) continue;  // passive joint
    const auto is_slave = [&](const rpc::model::JointCoupling& c) { return c.slave == j.name; };
    if (std::any_of(couplings.begin(), couplings.end(), is_slave)) continue;  // driven by its master
    x << "    <motor name=\"rpc_m_" << j.name << "\" joint=\"" << j.name << "\" gear=\"1\" ctrlrange=\""
      << -j.effort_limit << " " << j.effort_limit << "\"/>\n";
  }
  x << "  </actuator>\n";
  x << rpc::sim::joint_equalities_xml(couplings, 2.0 * spec.timestep);
  x << "  <sensor>\n"
    << "    <accelerometer name=\"rpc_accel\" site=\"rpc_imu\"/>\n"
    << "    <gyro name=\"rpc_gyro\" site=\"rpc_imu\"/>\n"
    << "    <framequat name=\"rpc_quat\" objtype=\"site\" objname=\"rpc_imu\"/>\n"
    << "  </sensor>\n";
  return x.str();
}

int sensor_adr(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_SENSOR, name);
  if (id < 0) throw std::runtime_error(std::string("sim: generated sensor missing: ") + name);
  return m->sensor_adr[id];
}

}  // namespace

MujocoBackend::MujocoBackend(const SimRobotSpec& spec)
    : spec_(spec),
      model_(rpc::model::Model::from_urdf(spec.urdf_path, spec.floating_base ? rpc::model::BaseType::kFloating
                                                                             : rpc::model::BaseType::kFixed)) {
  for (const auto& j : model_.joints()) joint_names_.push_back(j.name);
  build_model();
  map_indices();
  d_.reset(mj_makeData(m_.get()));
  feet_.resize(spec_.foot_frames.size());
  mj_forward(m_.get(), d_.get());
  collect_contacts();
}

MujocoBackend::~MujocoBackend() = default;

void MujocoBackend::build_model() {
  rpc::sim::MujocoModelOptions opt;
  opt.floating_base = spec_.floating_base;
  opt.fuse_static_bodies = false;
  opt.add_ground = true;
  opt.terrain = spec_.terrain;
  opt.timestep = spec_.timestep;
  opt.mimic_equalities = false;  // all couplings are added below, with this step's solref
  rpc::sim::MjModelPtr base = rpc::sim::load_mujoco_model(spec_.urdf_path, opt);

  char tmpl[] = "/tmp/rpc_sim_XXXXXX.xml";
  const int fd = mkstemps(tmpl, 4);
  if (fd < 0) throw std::runtime_error("sim: cannot create a temporary MJCF file");
  ::close(fd);
  const std::string path = tmpl;
  char err[1024] = "";
  if (!mj_saveLastXML(path.c_str(), base.get(), err, sizeof(err))) {
    std::remove(path.c_str());
    throw std::runtime_error("sim: mj_saveLastXML failed: " + std::string(err));
  }
  std::string xml = read_file(path);
  add_imu_site(xml, spec_.imu_frame);
  const std::size_t end = xml.rfind("</mujoco>");
  xml.insert(end, extension_xml(model_, spec_, rpc::model::merge_couplings(model_, spec_.coupled)));
  {
    std::ofstream out(path);
    out << xml;
  }
  m_.reset(mj_loadXML(path.c_str(), nullptr, err, sizeof(err)));
  std::remove(path.c_str());
  if (!m_) throw std::runtime_error("sim: MuJoCo rejected the generated model of '" + spec_.urdf_path + "': " + err);
  rpc::sim::restore_precision(base.get(), m_.get());  // MJCF keeps 6 digits; copy the exact values back
  m_->opt.timestep = spec_.timestep;
  for (int k = 0; k < 3; ++k) m_->opt.gravity[k] = model_.gravity()[k];  // one gravity: the model's
  for (int g = 0; g < m_->ngeom; ++g) {
    m_->geom_friction[3 * g] = spec_.ground_friction;
    if (m_->geom_bodyid[g] == 0) {  // the ground box and the terrain boxes
      m_->geom_contype[g] = 1;
      m_->geom_conaffinity[g] = 1;
    } else {  // robot geoms touch the ground only
      m_->geom_contype[g] = 0;
      m_->geom_conaffinity[g] = 1;
    }
  }
  for (int v = 0; v < m_->nv; ++v) {
    if (spec_.floating_base && v < 6) continue;
    m_->dof_damping[v] = spec_.joint_damping;
    m_->dof_armature[v] = spec_.joint_armature;
  }
}

void MujocoBackend::map_indices() {
  const mjModel* m = m_.get();
  for (const auto& j : model_.joints()) {
    const int id = mj_name2id(m, mjOBJ_JOINT, j.name.c_str());
    if (id < 0) throw std::runtime_error("sim: MuJoCo model has no joint '" + j.name + "'");
    jnt_qposadr_.push_back(m->jnt_qposadr[id]);
    jnt_dofadr_.push_back(m->jnt_dofadr[id]);
    jnt_actuator_.push_back(mj_name2id(m, mjOBJ_ACTUATOR, ("rpc_m_" + j.name).c_str()));
  }
  root_body_ = mj_name2id(m, mjOBJ_BODY, model_.bodies()[0].name.c_str());
  if (spec_.floating_base) {
    free_qposadr_ = m->jnt_qposadr[m->body_jntadr[root_body_]];
    free_dofadr_ = m->jnt_dofadr[m->body_jntadr[root_body_]];
  }
  imu_site_ = mj_name2id(m, mjOBJ_SITE, "rpc_imu");
  accel_adr_ = sensor_adr(m, "rpc_accel");
  gyro_adr_ = sensor_adr(m, "rpc_gyro");
  quat_adr_ = sensor_adr(m, "rpc_quat");
  body_is_foot_.assign(static_cast<std::size_t>(m->nbody), 0);
  for (std::size_t i = 0; i < spec_.foot_frames.size(); ++i) {
    const int frame = model_.frame_index(spec_.foot_frames[i]);
    const int rpc_body = model_.frames()[frame].body;
    sole_body_.push_back(mj_name2id(m, mjOBJ_BODY, spec_.foot_frames[i].c_str()));
    foot_body_.push_back(mj_name2id(m, mjOBJ_BODY, model_.bodies()[rpc_body].name.c_str()));
    for (const auto& f : model_.frames()) {
      if (f.body != rpc_body) continue;
      const int b = mj_name2id(m, mjOBJ_BODY, f.name.c_str());
      if (b >= 0) body_is_foot_[static_cast<std::size_t>(b)] = static_cast<char>(i + 1);
    }
    if (sole_body_.back() < 0 || foot_body_.back() < 0) {
      throw std::runtime_error("sim: foot frame '" + spec_.foot_frames[i] + "' not found in MuJoCo model");
    }
  }
}

void MujocoBackend::set_state(const BaseState& base, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  mjData* d = d_.get();
  mj_resetData(m_.get(), d);
  if (free_qposadr_ >= 0) {
    for (int k = 0; k < 3; ++k) d->qpos[free_qposadr_ + k] = base.pos_W[k];
    const Eigen::Quaterniond qn = base.quat_WB.normalized();
    d->qpos[free_qposadr_ + 3] = qn.w();
    d->qpos[free_qposadr_ + 4] = qn.x();
    d->qpos[free_qposadr_ + 5] = qn.y();
    d->qpos[free_qposadr_ + 6] = qn.z();
    const Eigen::Vector3d w_B = qn.toRotationMatrix().transpose() * base.ang_vel_W;
    for (int k = 0; k < 3; ++k) {
      d->qvel[free_dofadr_ + k] = base.lin_vel_W[k];
      d->qvel[free_dofadr_ + 3 + k] = w_B[k];
    }
  }
  for (std::size_t j = 0; j < jnt_qposadr_.size(); ++j) {
    d->qpos[jnt_qposadr_[j]] = q[static_cast<Eigen::Index>(j)];
    d->qvel[jnt_dofadr_[j]] = qd[static_cast<Eigen::Index>(j)];
  }
  mj_forward(m_.get(), d);
  collect_contacts();
}

void MujocoBackend::step(const Eigen::VectorXd& tau) {
  mjData* d = d_.get();
  for (std::size_t j = 0; j < jnt_actuator_.size(); ++j) {
    if (jnt_actuator_[j] >= 0) d->ctrl[jnt_actuator_[j]] = tau[static_cast<Eigen::Index>(j)];
  }
  mj_step2(m_.get(), d);
  collect_contacts();
  mj_step1(m_.get(), d);
}

void MujocoBackend::collect_contacts() {
  const mjModel* m = m_.get();
  const mjData* d = d_.get();
  for (auto& f : feet_) {
    f.contact = false;
    f.wrench_S.setZero();
    f.force_W.setZero();
  }
  // Accumulate world force and moment about each sole origin.
  Eigen::Matrix<double, 3, 8> moment_W = Eigen::Matrix<double, 3, 8>::Zero();
  non_foot_contacts_ = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool g1 = m->geom_bodyid[c.geom1] == 0;  // world geoms: the ground and the terrain
    const bool g2 = m->geom_bodyid[c.geom2] == 0;
    if (g1 == g2) continue;
    const int robot_geom = g1 ? c.geom2 : c.geom1;
    const int body = m->geom_bodyid[robot_geom];
    const int foot = body_is_foot_[static_cast<std::size_t>(body)] - 1;
    if (foot < 0) {
      ++non_foot_contacts_;
      continue;
    }
    mjtNum f6[6];
    mj_contactForce(m, d, i, f6);
    // The contact frame's first axis points from geom1 to geom2; f6 acts on geom2.
    Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      f_W += f6[k] * Eigen::Vector3d(c.frame[3 * k], c.frame[3 * k + 1], c.frame[3 * k + 2]);
    }
    if (!g1) f_W = -f_W;  // robot geom is geom1: the ground pushes it the other way
    const int sb = sole_body_[static_cast<std::size_t>(foot)];
    const Eigen::Vector3d r = Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]) -
                              Eigen::Vector3d(d->xpos[3 * sb], d->xpos[3 * sb + 1], d->xpos[3 * sb + 2]);
    FootReading& fr = feet_[static_cast<std::size_t>(foot)];
    fr.contact = true;
    fr.force_W += f_W;
    if (foot < 8) moment_W.col(foot) += r.cross(f_W);
  }
  for (std::size_t i = 0; i < feet_.size() && i < 8; ++i) {
    const int sb = sole_body_[i];
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WS(d->xmat + 9 * sb);
    feet_[i].wrench_S.head<3>() = R_WS.transpose() * feet_[i].force_W;
    feet_[i].wrench_S.tail<3>() = R_WS.transpose() * moment_W.col(static_cast<Eigen::Index>(i));
  }
}

void MujocoBackend::joint_state(Eigen::VectorXd& q, Eigen::VectorXd& qd) const {
  for (std::size_t j = 0; j < jnt_qposadr_.size(); ++j) {
    q[static_cast<Eigen::Index>(j)] = d_->qpos[jnt_qposadr_[j]];
    qd[static_cast<Eigen::Index>(j)] = d_->qvel[jnt_dofadr_[j]];
  }
}

void MujocoBackend::base_state(BaseState& out) const {
  const mjData* d = d_.get();
  if (free_qposadr_ < 0) {
    out = BaseState();
    return;
  }
  const double* p = d->qpos + free_qposadr_;
  out.pos_W = Eigen::Vector3d(p[0], p[1], p[2]);
  out.quat_WB = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized();
  const double* v = d->qvel + free_dofadr_;
  out.lin_vel_W = Eigen::Vector3d(v[0], v[1], v[2]);
  out.ang_vel_W = out.quat_WB.toRotationMatrix() * Eigen::Vector3d(v[3], v[4], v[5]);
}

void MujocoBackend::imu(ImuReading& out) const {
  const mjtNum* s = d_->sensordata;
  out.quat_WI = Eigen::Quaterniond(s[quat_adr_], s[quat_adr_ + 1], s[quat_adr_ + 2], s[quat_adr_ + 3]);
  out.gyro_I = Eigen::Vector3d(s[gyro_adr_], s[gyro_adr_ + 1], s[gyro_adr_ + 2]);
  out.accel_I = Eigen::Vector3d(s[accel_adr_], s[accel_adr_ + 1], s[accel_adr_ + 2]);
}

void MujocoBackend::feet(std::vector<FootReading>& out) const {
  for (std::size_t i = 0; i < out.size() && i < feet_.size(); ++i) out[i] = feet_[i];
}

void MujocoBackend::com(Eigen::Vector3d& com_W, Eigen::Vector3d& vcom_W) const {
  const mjModel* m = m_.get();
  const mjData* d = d_.get();
  com_W = Eigen::Vector3d(d->subtree_com[3 * root_body_], d->subtree_com[3 * root_body_ + 1],
                          d->subtree_com[3 * root_body_ + 2]);
  // cvel is [angular; linear] at subtree_com of the body's root.
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    const int root = m->body_rootid[b];
    const Eigen::Vector3d w(d->cvel[6 * b], d->cvel[6 * b + 1], d->cvel[6 * b + 2]);
    const Eigen::Vector3d v(d->cvel[6 * b + 3], d->cvel[6 * b + 4], d->cvel[6 * b + 5]);
    const Eigen::Vector3d r = Eigen::Vector3d(d->xipos[3 * b], d->xipos[3 * b + 1], d->xipos[3 * b + 2]) -
                              Eigen::Vector3d(d->subtree_com[3 * root], d->subtree_com[3 * root + 1],
                                              d->subtree_com[3 * root + 2]);
    momentum += m->body_mass[b] * (v + w.cross(r));
    mass += m->body_mass[b];
  }
  vcom_W = mass > 0.0 ? Eigen::Vector3d(momentum / mass) : Eigen::Vector3d::Zero();
}

int MujocoBackend::body_index(const std::string& link) const {
  const int id = mj_name2id(m_.get(), mjOBJ_BODY, link.c_str());
  if (id < 0) throw std::runtime_error("sim: no body named '" + link + "' in " + spec_.urdf_path);
  return id;
}

void MujocoBackend::set_external_wrench(int body, const Eigen::Vector3d& force_W, const Eigen::Vector3d& torque_W) {
  mjData* d = d_.get();
  // xfrc_applied acts at the body CoM; move the moment from the link origin.
  const Eigen::Vector3d r = Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]) -
                            Eigen::Vector3d(d->xipos[3 * body], d->xipos[3 * body + 1], d->xipos[3 * body + 2]);
  const Eigen::Vector3d t = torque_W + r.cross(force_W);
  for (int k = 0; k < 3; ++k) {
    d->xfrc_applied[6 * body + k] = force_W[k];
    d->xfrc_applied[6 * body + 3 + k] = t[k];
  }
}

}  // namespace rpc::sim
