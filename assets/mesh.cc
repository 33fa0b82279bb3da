#include "assets/mesh.h"

#include <algorithm>
#include <map>
#include <utility>

namespace finwing::assets {
namespace {

// Undirected edge -> number of triangles using it.
std::map<std::pair<int, int>, int> EdgeUse(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> use;
  for (const Eigen::Vector3i& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      ++use[{std::min(a, b), std::max(a, b)}];
    }
  }
  return use;
}

}  // namespace

Box Bounds(const Mesh& mesh) {
  Box box;
  if (mesh.vertices.empty()) return box;
  box.lo = box.hi = mesh.vertices[0];
  for (const Eigen::Vector3d& v : mesh.vertices) {
    box.lo = box.lo.cwiseMin(v);
    box.hi = box.hi.cwiseMax(v);
  }
  return box;
}

double SurfaceArea(const Mesh& mesh) {
  double area = 0;
  for (const Eigen::Vector3i& f : mesh.faces) {
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    area +=
        0.5 * (mesh.vertices[f[1]] - a).cross(mesh.vertices[f[2]] - a).norm();
  }
  return area;
}

double SignedVolume(const Mesh& mesh) {
  double volume = 0;
  for (const Eigen::Vector3i& f : mesh.faces) {
    volume += mesh.vertices[f[0]].dot(
                  mesh.vertices[f[1]].cross(mesh.vertices[f[2]])) /
              6.0;
  }
  return volume;
}

int BoundaryEdges(const Mesh& mesh) {
  int n = 0;
  for (const auto& [edge, count] : EdgeUse(mesh)) n += count == 1;
  return n;
}

void CheckManifold(const Mesh& mesh, const std::string& where) {
  if (mesh.faces.empty()) {
    throw MeshError(where +
                    ": the mesh has no triangles (empty file, or "
                    "points and lines only)");
  }
  const int n = static_cast<int>(mesh.vertices.size());
  for (const Eigen::Vector3i& f : mesh.faces) {
    if (f.minCoeff() < 0 || f.maxCoeff() >= n) {
      throw MeshError(where + ": a triangle names vertex " +
                      std::to_string(f.maxCoeff()) + " of " +
                      std::to_string(n));
    }
  }
  for (const auto& [edge, count] : EdgeUse(mesh)) {
    if (count > 2) {
      const Eigen::Vector3d& a = mesh.vertices[edge.first];
      const Eigen::Vector3d& b = mesh.vertices[edge.second];
      throw MeshError(where + ": not a manifold mesh: the edge from (" +
                      std::to_string(a.x()) + ", " + std::to_string(a.y()) +
                      ", " + std::to_string(a.z()) + ") to (" +
                      std::to_string(b.x()) + ", " + std::to_string(b.y()) +
                      ", " + std::to_string(b.z()) + ") is shared by " +
                      std::to_string(count) +
                      " triangles (at most 2 expected)");
    }
  }
}

}  // namespace finwing::assets
