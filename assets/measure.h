// Foil geometry measured from a mesh, to fill a foil plugin's parameters
// (chord, span, quarter-chord site). The mesh's axes follow the foil site's
// convention: x the chord axis b1 (the leading edge at the larger x), y the
// normal b2 (thickness), z the span; other axes can be named.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "assets/mesh.h"

namespace finwing::assets {

struct MeasureOptions {
  int chord_axis = 0;  // mesh axis along the chord (0 x, 1 y, 2 z)
  int span_axis = 2;   // mesh axis along the span; the third is the normal
  int stations = 200;  // spanwise slices for the chord distribution, >= 2
};

struct FoilGeometry {
  double area = 0;             // planform area S, projected on chord-span [m^2]
  double span = 0;             // b, extent along the span axis [m]
  double mean_chord = 0;       // S / b [m]
  double mac = 0;              // mean aerodynamic chord (1/S) int c^2 dz [m]
  double max_chord = 0;        // [m]
  double thickness = 0;        // largest extent along the normal [m]
  double thickness_ratio = 0;  // thickness / max chord
  double aspect_ratio = 0;     // b^2 / S
  bool closed = false;         // no boundary edges (a solid, not a sheet)
  int vertices = 0, triangles = 0;
  // The chord-weighted mean quarter-chord point (1/S) int c p_qc dz, in the
  // mesh frame: where a foil site goes [m].
  Eigen::Vector3d quarter_chord = Eigen::Vector3d::Zero();
  // The quarter-chord line: one point per station, root to tip along +span.
  std::vector<Eigen::Vector3d> quarter_chord_line;
};

// Throws MeshError naming `where` for a mesh that is empty, not a manifold,
// has a vertex off the finite numbers or is flat in the chord-span plane, or
// for axes that are not distinct. An accepted mesh gives finite,
// non-negative geometry with mean_chord = S / b and AR = b^2 / S.
FoilGeometry MeasureFoil(const Mesh& mesh, const MeasureOptions& options,
                         const std::string& where);

}  // namespace finwing::assets
