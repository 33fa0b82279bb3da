#include "assets/measure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace finwing::assets {
namespace {

struct Slice {
  double lo = std::numeric_limits<double>::infinity();  // along the chord
  double hi = -std::numeric_limits<double>::infinity();
  double normal_lo = std::numeric_limits<double>::infinity();
  double normal_hi = -std::numeric_limits<double>::infinity();
  bool hit() const { return lo <= hi; }
};

// A coordinate past float range (an OBJ's 1e39 reads as inf) would make the
// span, thickness or quarter-chord point infinite or NaN.
void CheckFinite(const Mesh& mesh, const std::string& where) {
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    if (v.allFinite()) continue;
    std::ostringstream os;
    os << where << ": vertex " << i << " of " << mesh.vertices.size()
       << " is at (" << v.x() << ", " << v.y() << ", " << v.z()
       << "); every coordinate must be a finite number";
    throw MeshError(os.str());
  }
}

}  // namespace

FoilGeometry MeasureFoil(const Mesh& mesh, const MeasureOptions& o,
                         const std::string& where) {
  CheckManifold(mesh, where);
  CheckFinite(mesh, where);
  const int c = o.chord_axis, s = o.span_axis, n = 3 - c - s;
  if (c < 0 || c > 2 || s < 0 || s > 2 || c == s) {
    throw MeshError(where +
                    ": the chord and span axes must be two distinct "
                    "axes of x, y, z");
  }
  if (o.stations < 2) throw MeshError(where + ": stations must be >= 2");
  FoilGeometry g;
  g.vertices = static_cast<int>(mesh.vertices.size());
  g.triangles = static_cast<int>(mesh.faces.size());
  g.closed = BoundaryEdges(mesh) == 0;
  const Box box = Bounds(mesh);
  g.span = box.hi[s] - box.lo[s];
  g.thickness = box.hi[n] - box.lo[n];
  // The projected area: a solid covers each point of its shadow twice (top
  // and bottom skin), a sheet once.
  double projected = 0;
  for (const Eigen::Vector3i& f : mesh.faces) {
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    projected +=
        0.5 *
        std::abs((mesh.vertices[f[1]] - a).cross(mesh.vertices[f[2]] - a)[n]);
  }
  g.area = g.closed ? 0.5 * projected : projected;
  if (!(g.area > 0) || !(g.span > 0)) {
    throw MeshError(where +
                    ": the mesh has no area in the chord-span plane "
                    "(check --chord-axis and --span-axis)");
  }
  g.mean_chord = g.area / g.span;
  g.aspect_ratio = g.span * g.span / g.area;
  // The chord distribution: slice at the midpoints of equal spanwise bins
  // (the midpoint rule is exact for chords linear in the span).
  const double dz = g.span / o.stations;
  double sum_c = 0, sum_c2 = 0;
  Eigen::Vector3d sum_cp = Eigen::Vector3d::Zero();
  for (int i = 0; i < o.stations; ++i) {
    const double z = box.lo[s] + (i + 0.5) * dz;
    Slice slice;
    for (const Eigen::Vector3i& f : mesh.faces) {
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& p = mesh.vertices[f[k]];
        const Eigen::Vector3d& q = mesh.vertices[f[(k + 1) % 3]];
        if ((p[s] - z) * (q[s] - z) > 0 || p[s] == q[s]) continue;
        const Eigen::Vector3d x = p + (z - p[s]) / (q[s] - p[s]) * (q - p);
        slice.lo = std::min(slice.lo, x[c]);
        slice.hi = std::max(slice.hi, x[c]);
        slice.normal_lo = std::min(slice.normal_lo, x[n]);
        slice.normal_hi = std::max(slice.normal_hi, x[n]);
      }
    }
    if (!slice.hit()) continue;
    const double chord = slice.hi - slice.lo;
    // The leading edge is at the larger chord coordinate (b1 points from the
    // trailing edge to the leading edge).
    Eigen::Vector3d qc;
    qc[c] = slice.hi - 0.25 * chord;
    qc[s] = z;
    qc[n] = 0.5 * (slice.normal_lo + slice.normal_hi);
    g.quarter_chord_line.push_back(qc);
    g.max_chord = std::max(g.max_chord, chord);
    // Equal bins: the bin width cancels from the weighted means.
    sum_c += chord;
    sum_c2 += chord * chord;
    sum_cp += chord * qc;
  }
  if (sum_c <= 0) {
    throw MeshError(where + ": no spanwise slice cuts the mesh");
  }
  g.mac = sum_c2 / sum_c;
  g.quarter_chord = sum_cp / sum_c;
  g.thickness_ratio = g.thickness / g.max_chord;
  return g;
}

}  // namespace finwing::assets
