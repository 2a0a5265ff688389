// URDF mesh geometry: resolving <mesh filename="..."> and reading the triangles.
//
// Filenames (resolve_mesh_path):
//   package://NAME/rest  the first folder NAME found by walking up from the URDF's
//                        folder (the folder itself or a sibling/child of an
//                        ancestor called NAME), then in each ROS_PACKAGE_PATH entry
//                        (ENTRY/NAME, or ENTRY itself when it is called NAME);
//   file:///abs/path     that path;
//   relative             relative to the URDF's folder;  absolute: as is.
// Formats (load_mesh): STL (binary or ASCII), Wavefront OBJ (v/f records,
// polygons fanned into triangles, negative indices), COLLADA .dae (the
// <triangles>/<polylist>/<polygons> of every <geometry>, placed by the
// <matrix>/<translate>/<rotate>/<scale> of the visual-scene nodes that
// instance them, scaled by <unit meter>; <up_axis> is ignored, like ROS does).
// Vertices are multiplied componentwise by the URDF <mesh scale>.
// Errors: std::runtime_error naming the URDF, the link and the file (and, for an
// unresolved package, where it looked). Configuration time only (allocates).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace rpc::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;       ///< [m], mesh frame
  std::vector<std::array<int, 3>> triangles;   ///< vertex indices, counter-clockwise
};

/// Absolute path of a URDF mesh filename (see above); throws if it does not exist.
std::string resolve_mesh_path(const std::string& urdf_path, const std::string& link,
                              const std::string& filename);

/// Triangles of an STL, OBJ or DAE file, each vertex scaled componentwise.
TriangleMesh load_mesh(const std::string& path,
                       const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// Writes a mesh as Wavefront OBJ (17 significant digits). Throws on I/O error.
void write_obj(const TriangleMesh& mesh, const std::string& path);

/// A path MuJoCo 2.2.2 can load for this mesh: STL and OBJ files as they are;
/// a DAE converted once into an OBJ in $TMPDIR (or /tmp), named after the
/// source path and its modification time (reused while the source is unchanged).
std::string mujoco_loadable_mesh(const std::string& resolved_path);

}  // namespace rpc::sim
