#include "rpc/sim/mujoco_model.hpp"

#include <sys/stat.h>
#include <tinyxml.h>
#include <unistd.h>
#include <urdf_parser/urdf_parser.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "rpc/sim/urdf_mesh.hpp"

namespace rpc::sim {

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("rpc::sim: cannot open URDF file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A temporary file removed when it goes out of scope.
class TempFile {
 public:
  TempFile(const std::string& contents, const std::string& suffix) {
    std::string pattern = "/tmp/rpc_mujoco_XXXXXX" + suffix;
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = mkstemps(name.data(), static_cast<int>(suffix.size()));
    if (fd < 0) throw std::runtime_error("rpc::sim: cannot create a temporary file");
    path_ = name.data();
    const ssize_t written = write(fd, contents.data(), contents.size());
    close(fd);
    if (written != static_cast<ssize_t>(contents.size())) {
      std::remove(path_.c_str());
      throw std::runtime_error("rpc::sim: cannot write temporary file " + path_);
    }
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string world_link(const MujocoModelOptions& options) {
  std::string s = "  <link name=\"world\">\n";
  if (options.add_ground) {
    s += "    <collision name=\"ground\">\n      <origin xyz=\"0 0 -0.05\" rpy=\"0 0 0\"/>\n"
         "      <geometry><box size=\"100 100 0.1\"/></geometry>\n    </collision>\n";
    char buf[512];
    int k = 0;
    for (const TerrainBox& b : options.terrain) {
      std::snprintf(buf, sizeof buf,
                    "    <collision name=\"terrain_%d\">\n      <origin xyz=\"%.17g %.17g %.17g\" rpy=\"0 %.17g 0\"/>\n"
                    "      <geometry><box size=\"%.17g %.17g %.17g\"/></geometry>\n    </collision>\n",
                    k++, b.center.x(), b.center.y(), b.center.z(), b.pitch, 2.0 * b.half_size.x(),
                    2.0 * b.half_size.y(), 2.0 * b.half_size.z());
      s += buf;
    }
  }
  return s + "  </link>\n";
}

/// The URDF edits MuJoCo needs (see the header): tiny inertials on massless
/// moving links, <visual> removed (discarded anyway), collision mesh files
/// resolved to absolute paths (DAE converted to OBJ).
/// MuJoCo's URDF importer keeps only the file name of a mesh and looks for it
/// in <compiler meshdir>: every collision mesh is copied into one folder per
/// URDF as <link>_<k>.<ext> (unique names), which becomes the meshdir.
std::string copy_mesh_into(const std::string& dir, const std::string& link, int k,
                           const std::string& source) {
  const std::string ext = source.substr(source.find_last_of('.'));
  const std::string name = link + "_" + std::to_string(k) + ext;
  std::ifstream in(source, std::ios::binary);
  std::ofstream out(dir + "/" + name, std::ios::binary);
  out << in.rdbuf();
  if (!in || !out) throw std::runtime_error("rpc::sim: cannot copy mesh '" + source + "' to " + dir);
  return name;
}

std::string prepare_urdf_for_mujoco(const std::string& urdf_path, const std::string& text,
                                    const urdf::ModelInterface& urdf, std::string& meshdir) {
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  TiXmlElement* robot = doc.RootElement();
  if (doc.Error() || robot == nullptr) {
    throw std::runtime_error("rpc::sim: URDF '" + urdf_path + "' is not valid XML");
  }
  for (TiXmlElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    const urdf::LinkConstSharedPtr l = urdf.getLink(name ? name : "");
    if (!l) continue;
    while (TiXmlElement* vis = link->FirstChildElement("visual")) link->RemoveChild(vis);
    const bool moving = l->parent_joint && l->parent_joint->type != urdf::Joint::FIXED;
    if (moving && (!l->inertial || !(l->inertial->mass > 0.0))) {
      if (TiXmlElement* old = link->FirstChildElement("inertial")) link->RemoveChild(old);
      TiXmlDocument tiny;
      tiny.Parse(
          "<inertial><mass value=\"1e-12\"/><inertia ixx=\"1e-12\" iyy=\"1e-12\" "
          "izz=\"1e-12\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>");
      link->InsertEndChild(*tiny.RootElement());
    }
    int k = 0;
    for (TiXmlElement* col = link->FirstChildElement("collision"); col;
         col = col->NextSiblingElement("collision")) {
      TiXmlElement* geom = col->FirstChildElement("geometry");
      TiXmlElement* mesh = geom ? geom->FirstChildElement("mesh") : nullptr;
      if (mesh == nullptr || mesh->Attribute("filename") == nullptr) continue;
      const std::string resolved = resolve_mesh_path(urdf_path, name, mesh->Attribute("filename"));
      if (meshdir.empty()) {
        const char* tmp = std::getenv("TMPDIR");
        meshdir = std::string(tmp && *tmp ? tmp : "/tmp") + "/rpc_mujoco_meshes_" +
                  std::to_string(std::hash<std::string>{}(urdf_path));
        ::mkdir(meshdir.c_str(), 0755);
      }
      mesh->SetAttribute("filename", copy_mesh_into(meshdir, name, k++, mujoco_loadable_mesh(resolved)));
    }
  }
  TiXmlPrinter printer;
  doc.Accept(&printer);
  return printer.CStr();
}

/// The MJCF stage: save, insert `extra` before </mujoco>, reload, restore precision.
MjModelPtr with_mjcf_extra(const std::string& urdf_path, const mjModel& m_urdf,
                           const std::string& extra) {
  const TempFile saved("", ".xml");
  char error[1024] = "";
  if (!mj_saveLastXML(saved.path().c_str(), &m_urdf, error, sizeof(error))) {
    throw std::runtime_error("rpc::sim: mj_saveLastXML failed for '" + urdf_path + "': " + error);
  }
  std::string mjcf = read_text(saved.path());
  const std::size_t end = mjcf.rfind("</mujoco>");
  if (end == std::string::npos) {
    throw std::runtime_error("rpc::sim: saved MJCF of '" + urdf_path + "' has no </mujoco>");
  }
  mjcf.insert(end, extra + "\n");
  const TempFile edited(mjcf, ".xml");
  MjModelPtr m(mj_loadXML(edited.path().c_str(), nullptr, error, sizeof(error)));
  if (!m) {
    throw std::runtime_error("rpc::sim: MuJoCo rejects mjcf_extra for '" + urdf_path +
                             "': " + error);
  }
  restore_precision(&m_urdf, m.get());
  return m;
}

}  // namespace

std::string joint_equalities_xml(const std::vector<rpc::model::JointCoupling>& couplings,
                                 double solref_time) {
  if (couplings.empty()) return "";
  std::ostringstream x;
  x.precision(17);
  x << "  <equality>\n";
  for (const auto& c : couplings) {
    x << "    <joint joint1=\"" << c.slave << "\" joint2=\"" << c.master << "\" polycoef=\""
      << c.offset << " " << c.ratio << " 0 0 0\" solref=\"" << solref_time
      << " 1\" solimp=\"0.99 0.999 0.0001\"/>\n";
  }
  x << "  </equality>\n";
  return x.str();
}

std::string make_mujoco_urdf(const std::string& urdf_path, const MujocoModelOptions& options) {
  const std::string raw = read_text(urdf_path);
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(raw);
  if (!urdf || !urdf->getRoot()) {
    throw std::runtime_error("rpc::sim: urdfdom cannot parse URDF '" + urdf_path + "'");
  }
  std::string meshdir;
  std::string text = prepare_urdf_for_mujoco(urdf_path, raw, *urdf, meshdir);
  if (text.find("<mujoco") != std::string::npos) {
    throw std::runtime_error("rpc::sim: URDF '" + urdf_path +
                             "' has its own <mujoco> element; MuJoCo options belong in "
                             "MujocoModelOptions");
  }
  const std::string root = urdf->getRoot()->name;
  if (root == "world") {
    throw std::runtime_error("rpc::sim: URDF '" + urdf_path + "' root link must not be 'world'");
  }
  std::string extra = "  <mujoco>\n    <compiler fusestatic=\"";
  extra += options.fuse_static_bodies ? "true" : "false";
  extra += "\" discardvisual=\"true\"";
  if (!meshdir.empty()) extra += " meshdir=\"" + meshdir + "/\"";
  extra += "/>\n  </mujoco>\n";
  if (options.floating_base || options.add_ground) {
    extra += world_link(options);
    extra += "  <joint name=\"" +
             (options.floating_base ? options.free_joint_name : std::string("world_weld")) +
             "\" type=\"" + (options.floating_base ? "floating" : "fixed") +
             "\">\n    <parent link=\"world\"/>\n" + "    <child link=\"" + root +
             "\"/>\n  </joint>\n";
  }
  const std::size_t end = text.rfind("</robot>");
  if (end == std::string::npos) {
    throw std::runtime_error("rpc::sim: URDF '" + urdf_path + "' has no </robot>");
  }
  text.insert(end, extra);
  return text;
}

MjModelPtr load_mujoco_model(const std::string& urdf_path, const MujocoModelOptions& options) {
  const TempFile file(make_mujoco_urdf(urdf_path, options), ".urdf");
  char error[1024] = "";
  MjModelPtr m(mj_loadXML(file.path().c_str(), nullptr, error, sizeof(error)));
  if (!m) {
    throw std::runtime_error("rpc::sim: MuJoCo cannot load URDF '" + urdf_path + "': " + error);
  }
  std::string extra = options.mjcf_extra;
  if (options.mimic_equalities) {
    std::vector<rpc::model::JointCoupling> mimics;
    const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(urdf_path);
    for (const auto& [name, joint] : urdf->joints_) {
      if (joint->mimic && joint->type != urdf::Joint::FIXED) {
        mimics.emplace_back(name, joint->mimic->joint_name, joint->mimic->multiplier,
                            joint->mimic->offset);
      }
    }
    extra += joint_equalities_xml(mimics, 2.0 * options.timestep);
  }
  if (!extra.empty()) m = with_mjcf_extra(urdf_path, *m, extra);
  m->opt.timestep = options.timestep;
  return m;
}

namespace {
int require_id(const mjModel* m, mjtObj type, const std::string& name, const char* kind) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw std::runtime_error(std::string("rpc::sim: MuJoCo model has no ") + kind + " named '" +
                             name + "'");
  }
  return id;
}
}  // namespace

MujocoIndexMap::MujocoIndexMap(const rpc::model::Model& model, const mjModel* m) {
  v_to_dof.assign(model.nv(), -1);
  for (const auto& j : model.joints()) {
    const int id = require_id(m, mjOBJ_JOINT, j.name, "joint");
    joint_idx_q.push_back(j.idx_q);
    joint_idx_v.push_back(j.idx_v);
    joint_qposadr.push_back(m->jnt_qposadr[id]);
    joint_dofadr.push_back(m->jnt_dofadr[id]);
    v_to_dof[j.idx_v] = m->jnt_dofadr[id];
  }
  for (const auto& b : model.bodies()) {
    const int id = mj_name2id(m, mjOBJ_BODY, b.name.c_str());
    // A welded root fused into MuJoCo's world (fusestatic) is the world body:
    // both are at the identity.
    const bool fused_root = id < 0 && b.parent < 0 && b.joint_type == rpc::model::JointType::kWeld;
    body_id.push_back(fused_root ? 0 : require_id(m, mjOBJ_BODY, b.name, "body"));
  }
  for (const auto& f : model.frames())
    frame_body_id.push_back(mj_name2id(m, mjOBJ_BODY, f.name.c_str()));
  if (model.floating_base()) {
    const int root = body_id[0];
    if (m->body_jntnum[root] != 1 || m->jnt_type[m->body_jntadr[root]] != mjJNT_FREE) {
      throw std::runtime_error("rpc::sim: MuJoCo root body '" + model.bodies()[0].name +
                               "' has no free joint");
    }
    free_qposadr = m->jnt_qposadr[m->body_jntadr[root]];
    free_dofadr = m->jnt_dofadr[m->body_jntadr[root]];
    for (int k = 0; k < 6; ++k) v_to_dof[k] = free_dofadr + k;
  }
}

void MujocoIndexMap::to_mujoco(const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& v, mjtNum* qpos,
                               mjtNum* qvel) const {
  if (free_qposadr >= 0) {
    for (int k = 0; k < 7; ++k) qpos[free_qposadr + k] = q[k];
    for (int k = 0; k < 6; ++k) qvel[free_dofadr + k] = v[k];
  }
  for (std::size_t j = 0; j < joint_qposadr.size(); ++j) {
    qpos[joint_qposadr[j]] = q[joint_idx_q[j]];
    qvel[joint_dofadr[j]] = v[joint_idx_v[j]];
  }
}

}  // namespace rpc::sim
