#include "rpc/sim/urdf_mesh.hpp"

#include <sys/stat.h>
#include <unistd.h>
#include <tinyxml.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace rpc::sim {

namespace {

bool is_dir(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}
bool is_file(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}
std::string dirname_of(const std::string& p) {
  const std::size_t s = p.find_last_of('/');
  if (s == std::string::npos) return ".";
  return s == 0 ? "/" : p.substr(0, s);
}
std::string basename_of(const std::string& p) {
  const std::size_t s = p.find_last_of('/');
  return s == std::string::npos ? p : p.substr(s + 1);
}
std::string lower_extension(const std::string& p) {
  const std::size_t dot = p.find_last_of('.');
  if (dot == std::string::npos) return "";
  std::string e = p.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

/// Folder of package `name`, or "" (appends every place looked at to `tried`).
std::string find_package(const std::string& urdf_dir, const std::string& name,
                         std::string& tried) {
  for (std::string d = urdf_dir;; d = dirname_of(d)) {
    if (basename_of(d) == name) return d;
    const std::string child = (d == "/" ? "" : d) + "/" + name;
    tried += " " + child;
    if (is_dir(child)) return child;
    if (d == "/" || d == "." || d.empty()) break;
  }
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
    std::stringstream ss(env);
    std::string entry;
    while (std::getline(ss, entry, ':')) {
      if (entry.empty()) continue;
      if (basename_of(entry) == name && is_dir(entry)) return entry;
      tried += " " + entry + "/" + name;
      if (is_dir(entry + "/" + name)) return entry + "/" + name;
    }
  } else {
    tried += " (ROS_PACKAGE_PATH not set)";
  }
  return "";
}

std::runtime_error mesh_error(const std::string& path, const std::string& what) {
  return std::runtime_error("rpc::sim: mesh file '" + path + "': " + what);
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw mesh_error(path, "cannot be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void load_stl(const std::string& path, TriangleMesh& mesh) {
  const std::string data = read_all(path);
  std::uint32_t n = 0;
  if (data.size() >= 84) std::memcpy(&n, data.data() + 80, 4);
  const bool binary = data.size() >= 84 && data.size() == 84 + 50 * static_cast<std::size_t>(n);
  if (binary) {
    for (std::uint32_t t = 0; t < n; ++t) {
      const char* rec = data.data() + 84 + 50 * static_cast<std::size_t>(t) + 12;  // skip normal
      std::array<int, 3> tri;
      for (int k = 0; k < 3; ++k) {
        float xyz[3];
        std::memcpy(xyz, rec + 12 * k, 12);
        mesh.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
        tri[k] = static_cast<int>(mesh.vertices.size()) - 1;
      }
      mesh.triangles.push_back(tri);
    }
    return;
  }
  std::stringstream ss(data);
  std::string word;
  std::vector<int> face;
  while (ss >> word) {
    if (word == "vertex") {
      double x, y, z;
      if (!(ss >> x >> y >> z)) throw mesh_error(path, "bad ASCII STL vertex");
      mesh.vertices.emplace_back(x, y, z);
      face.push_back(static_cast<int>(mesh.vertices.size()) - 1);
    } else if (word == "endfacet") {
      for (std::size_t k = 2; k < face.size(); ++k) mesh.triangles.push_back({face[0], face[k - 1], face[k]});
      face.clear();
    }
  }
}

void load_obj(const std::string& path, TriangleMesh& mesh) {
  std::stringstream file(read_all(path));
  std::string line;
  int line_no = 0;
  while (std::getline(file, line)) {
    ++line_no;
    std::stringstream ss(line);
    std::string tag;
    ss >> tag;
    if (tag == "v") {
      double x, y, z;
      if (!(ss >> x >> y >> z)) throw mesh_error(path, "bad vertex on line " + std::to_string(line_no));
      mesh.vertices.emplace_back(x, y, z);
    } else if (tag == "f") {
      std::vector<int> face;
      std::string tok;
      while (ss >> tok) {
        const int i = std::atoi(tok.c_str());  // "i", "i/t", "i/t/n", "i//n"
        const int nvert = static_cast<int>(mesh.vertices.size());
        const int idx = i > 0 ? i - 1 : nvert + i;
        if (i == 0 || idx < 0 || idx >= nvert) {
          throw mesh_error(path, "face index out of range on line " + std::to_string(line_no));
        }
        face.push_back(idx);
      }
      for (std::size_t k = 2; k < face.size(); ++k) mesh.triangles.push_back({face[0], face[k - 1], face[k]});
    }
  }
}

// --- COLLADA -----------------------------------------------------------------

std::vector<double> numbers(const char* text) {
  std::vector<double> out;
  if (text == nullptr) return out;
  std::stringstream ss(text);
  double x;
  while (ss >> x) out.push_back(x);
  return out;
}

const TiXmlElement* find_by_id(const TiXmlElement* root, const std::string& id) {
  if (root->Attribute("id") != nullptr && id == root->Attribute("id")) return root;
  for (const TiXmlElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (const TiXmlElement* f = find_by_id(c, id)) return f;
  }
  return nullptr;
}

std::string strip_hash(const char* url) { return url && url[0] == '#' ? url + 1 : (url ? url : ""); }

/// Positions of a <mesh> (POSITION of its <vertices>).
std::vector<Eigen::Vector3d> dae_positions(const std::string& path, const TiXmlElement* doc,
                                           const TiXmlElement* mesh) {
  const TiXmlElement* verts = mesh->FirstChildElement("vertices");
  if (!verts) throw mesh_error(path, "<mesh> without <vertices>");
  for (const TiXmlElement* in = verts->FirstChildElement("input"); in; in = in->NextSiblingElement("input")) {
    if (std::string(in->Attribute("semantic") ? in->Attribute("semantic") : "") != "POSITION") continue;
    const TiXmlElement* src = find_by_id(doc, strip_hash(in->Attribute("source")));
    const TiXmlElement* arr = src ? src->FirstChildElement("float_array") : nullptr;
    if (!arr) throw mesh_error(path, "POSITION source without <float_array>");
    const std::vector<double> f = numbers(arr->GetText());
    std::vector<Eigen::Vector3d> out;
    for (std::size_t k = 0; k + 2 < f.size(); k += 3) out.emplace_back(f[k], f[k + 1], f[k + 2]);
    return out;
  }
  throw mesh_error(path, "<vertices> without a POSITION input");
}

/// Triangles of one primitive element (<triangles>, <polylist>, <polygons>).
void dae_primitive(const TiXmlElement* prim, int first_vertex, std::vector<std::array<int, 3>>& out) {
  int stride = 0, vertex_offset = 0;
  for (const TiXmlElement* in = prim->FirstChildElement("input"); in; in = in->NextSiblingElement("input")) {
    int off = 0;
    in->QueryIntAttribute("offset", &off);
    stride = std::max(stride, off + 1);
    if (std::string(in->Attribute("semantic") ? in->Attribute("semantic") : "") == "VERTEX") vertex_offset = off;
  }
  if (stride == 0) return;
  const std::string kind = prim->Value();
  std::vector<std::vector<int>> polys;
  auto read_p = [&](const TiXmlElement* p) {
    const std::vector<double> idx = numbers(p->GetText());
    std::vector<int> v;
    for (std::size_t k = vertex_offset; k < idx.size(); k += stride) v.push_back(static_cast<int>(idx[k]));
    return v;
  };
  if (kind == "polygons") {
    for (const TiXmlElement* p = prim->FirstChildElement("p"); p; p = p->NextSiblingElement("p")) polys.push_back(read_p(p));
  } else if (const TiXmlElement* p = prim->FirstChildElement("p")) {
    const std::vector<int> v = read_p(p);
    std::vector<double> counts;
    if (kind == "polylist") counts = numbers(prim->FirstChildElement("vcount") ? prim->FirstChildElement("vcount")->GetText() : nullptr);
    std::size_t at = 0;
    for (std::size_t k = 0; at < v.size(); ++k) {
      const std::size_t n = kind == "polylist" ? (k < counts.size() ? static_cast<std::size_t>(counts[k]) : 0) : 3;
      if (n == 0 || at + n > v.size()) break;
      polys.emplace_back(v.begin() + at, v.begin() + at + n);
      at += n;
    }
  }
  for (const auto& poly : polys) {
    for (std::size_t k = 2; k < poly.size(); ++k) {
      out.push_back({first_vertex + poly[0], first_vertex + poly[k - 1], first_vertex + poly[k]});
    }
  }
}

void dae_geometry(const std::string& path, const TiXmlElement* doc, const TiXmlElement* geometry,
                  const Eigen::Affine3d& X, TriangleMesh& mesh) {
  const TiXmlElement* m = geometry->FirstChildElement("mesh");
  if (!m) return;  // splines etc.
  const int first = static_cast<int>(mesh.vertices.size());
  for (const Eigen::Vector3d& p : dae_positions(path, doc, m)) mesh.vertices.push_back(X * p);
  for (const TiXmlElement* prim = m->FirstChildElement(); prim; prim = prim->NextSiblingElement()) {
    const std::string k = prim->Value();
    if (k == "triangles" || k == "polylist" || k == "polygons") dae_primitive(prim, first, mesh.triangles);
  }
  const int nv = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles) {
    for (int i : t) {
      if (i < 0 || i >= nv) throw mesh_error(path, "triangle index out of range");
    }
  }
}

Eigen::Affine3d node_transform(const TiXmlElement* node) {
  Eigen::Affine3d X = Eigen::Affine3d::Identity();
  for (const TiXmlElement* c = node->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string k = c->Value();
    const std::vector<double> v = numbers(c->GetText());
    if (k == "matrix" && v.size() == 16) {
      Eigen::Matrix4d M;
      for (int r = 0; r < 4; ++r)
        for (int col = 0; col < 4; ++col) M(r, col) = v[4 * r + col];  // row-major in COLLADA
      X = X * Eigen::Affine3d(M);
    } else if (k == "translate" && v.size() == 3) {
      X = X * Eigen::Translation3d(v[0], v[1], v[2]);
    } else if (k == "rotate" && v.size() == 4) {
      X = X * Eigen::AngleAxisd(v[3] * M_PI / 180.0, Eigen::Vector3d(v[0], v[1], v[2]).normalized());
    } else if (k == "scale" && v.size() == 3) {
      X = X * Eigen::Scaling(v[0], v[1], v[2]);
    }
  }
  return X;
}

void dae_node(const std::string& path, const TiXmlElement* doc, const TiXmlElement* node,
              const Eigen::Affine3d& X_parent, TriangleMesh& mesh, int& instances) {
  const Eigen::Affine3d X = X_parent * node_transform(node);
  for (const TiXmlElement* c = node->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string k = c->Value();
    if (k == "instance_geometry") {
      const TiXmlElement* g = find_by_id(doc, strip_hash(c->Attribute("url")));
      if (g) {
        dae_geometry(path, doc, g, X, mesh);
        ++instances;
      }
    } else if (k == "node") {
      dae_node(path, doc, c, X, mesh, instances);
    }
  }
}

void load_dae(const std::string& path, TriangleMesh& mesh) {
  TiXmlDocument xml;
  const std::string text = read_all(path);
  xml.Parse(text.c_str());
  if (xml.Error()) throw mesh_error(path, std::string("COLLADA XML error: ") + xml.ErrorDesc());
  const TiXmlElement* root = xml.RootElement();
  if (!root || std::string(root->Value()) != "COLLADA") throw mesh_error(path, "no <COLLADA> root");
  double unit = 1.0;
  if (const TiXmlElement* asset = root->FirstChildElement("asset")) {
    if (const TiXmlElement* u = asset->FirstChildElement("unit")) u->QueryDoubleAttribute("meter", &unit);
  }
  int instances = 0;
  const Eigen::Affine3d S(Eigen::Scaling(unit));
  if (const TiXmlElement* scenes = root->FirstChildElement("library_visual_scenes")) {
    for (const TiXmlElement* s = scenes->FirstChildElement("visual_scene"); s; s = s->NextSiblingElement("visual_scene")) {
      for (const TiXmlElement* n = s->FirstChildElement("node"); n; n = n->NextSiblingElement("node")) {
        dae_node(path, root, n, S, mesh, instances);
      }
    }
  }
  if (instances == 0) {  // no scene: every geometry as it is
    if (const TiXmlElement* lib = root->FirstChildElement("library_geometries")) {
      for (const TiXmlElement* g = lib->FirstChildElement("geometry"); g; g = g->NextSiblingElement("geometry")) {
        dae_geometry(path, root, g, S, mesh);
      }
    }
  }
}

}  // namespace

std::string resolve_mesh_path(const std::string& urdf_path, const std::string& link,
                              const std::string& filename) {
  const std::string urdf_dir = dirname_of(urdf_path);
  const auto fail = [&](const std::string& why) {
    return std::runtime_error("rpc::sim: URDF '" + urdf_path + "', link '" + link + "': mesh '" +
                              filename + "' " + why);
  };
  std::string path;
  const std::string pkg = "package://";
  const std::string file = "file://";
  if (filename.compare(0, pkg.size(), pkg) == 0) {
    const std::string rest = filename.substr(pkg.size());
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    std::string tried;
    const std::string dir = find_package(urdf_dir, name, tried);
    if (dir.empty()) {
      throw fail("is not found: no folder '" + name + "' above the URDF or in ROS_PACKAGE_PATH (looked at:" +
                 tried + "); set ROS_PACKAGE_PATH or use a path relative to the URDF");
    }
    path = slash == std::string::npos ? dir : dir + rest.substr(slash);
  } else if (filename.compare(0, file.size(), file) == 0) {
    path = filename.substr(file.size());
  } else if (!filename.empty() && filename[0] == '/') {
    path = filename;
  } else {
    path = urdf_dir + "/" + filename;
  }
  if (!is_file(path)) throw fail("resolves to '" + path + "', which does not exist");
  return path;
}

TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale) {
  TriangleMesh mesh;
  const std::string ext = lower_extension(path);
  if (ext == "stl") {
    load_stl(path, mesh);
  } else if (ext == "obj") {
    load_obj(path, mesh);
  } else if (ext == "dae") {
    load_dae(path, mesh);
  } else {
    throw mesh_error(path, "unsupported format '." + ext + "' (STL, OBJ and DAE are)");
  }
  if (mesh.triangles.empty()) throw mesh_error(path, "has no triangles");
  for (Eigen::Vector3d& v : mesh.vertices) v = v.cwiseProduct(scale);
  return mesh;
}

void write_obj(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw mesh_error(path, "cannot be written");
  out.precision(17);
  for (const auto& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  if (!out) throw mesh_error(path, "write failed");
}

std::string mujoco_loadable_mesh(const std::string& resolved_path) {
  if (lower_extension(resolved_path) != "dae") return resolved_path;
  struct stat st;
  stat(resolved_path.c_str(), &st);
  const std::size_t key =
      std::hash<std::string>{}(resolved_path + "@" + std::to_string(st.st_mtime) + "." +
                               std::to_string(st.st_size));
  const char* tmp = std::getenv("TMPDIR");
  std::string base = basename_of(resolved_path);
  base = base.substr(0, base.size() - 4);
  const std::string out = std::string(tmp && *tmp ? tmp : "/tmp") + "/rpc_mesh_" + base + "_" +
                          std::to_string(key) + ".obj";
  if (!is_file(out)) {
    const std::string part = out + ".part" + std::to_string(::getpid());
    write_obj(load_mesh(resolved_path), part);
    std::rename(part.c_str(), out.c_str());
  }
  return out;
}

}  // namespace rpc::sim
