// A triangle mesh in metres, the exchange type of assets/: generated bodies
// and foils, meshes read and written with assimp, foil geometry measured.
#pragma once

#include <Eigen/Dense>
#include <stdexcept>
#include <string>
#include <vector>

namespace finwing::assets {

// A user-facing mesh problem; the message names the file.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;  // [m]
  // Triangles, counter-clockwise seen from outside (outward normals).
  std::vector<Eigen::Vector3i> faces;
};

struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
};

Box Bounds(const Mesh& mesh);
// Sum of the triangle areas [m^2].
double SurfaceArea(const Mesh& mesh);
// Enclosed volume [m^3] by the divergence theorem: positive for a closed
// mesh with outward normals.
double SignedVolume(const Mesh& mesh);
// Number of edges used by exactly one triangle (0 for a closed surface).
int BoundaryEdges(const Mesh& mesh);

// Throws MeshError naming `where` for a mesh with no triangles, a face that
// names a missing vertex, or an edge shared by more than two triangles (not
// a manifold: MuJoCo's inertia and our measurements need one).
void CheckManifold(const Mesh& mesh, const std::string& where);

}  // namespace finwing::assets
