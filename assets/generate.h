// Generated meshes for the visual geoms of fish, fins and wings, in the
// frames finwing's models use (SI units):
// - a foil: chord along x with the leading edge at x = 0 and the trailing
//   edge at x = -chord (the body's b1 points forward, Sec. 3.2), thickness
//   along y (the normal b2), span along z centred on z = 0; the quarter-chord
//   point of the root section is (-chord/4, 0, 0), where finwing's foil site
//   goes;
// - a fish body: nose at the origin, body along -x to the tail at
//   x = -length, width along y, depth along z.
#pragma once

#include <string>

#include "assets/mesh.h"

namespace finwing::assets {

// A NACA four-digit section "MPXX": max camber m = M/100 of the chord at
// p = P/10 of the chord from the leading edge, thickness t = XX/100.
struct Naca4 {
  double m = 0, p = 0, t = 0.12;
};
// Parses "0012", "2412", ... Throws MeshError.
Naca4 ParseNaca4(const std::string& digits);
// Half-thickness over the chord at x/c in [0, 1] for thickness t, with the
// closed trailing edge (coefficient -0.1036).
double NacaHalfThickness(double t, double x);

struct FoilOptions {
  std::string naca = "0012";
  double taper = 1;       // tip chord / root chord, (0, 1]
  double sweep_deg = 0;   // quarter-chord sweep back [deg], [0, 80)
  bool elliptic = false;  // elliptic planform (taper ignored)
  int chord_points = 41;  // section points per surface, >= 5
  // Sections along the span; 0: 2 (3 tapered or swept, 33 elliptic).
  int span_stations = 0;
};
// A fin or wing of root chord `chord` [m] and span `span` [m]. Throws
// MeshError for out-of-range values.
Mesh FoilMesh(double chord, double span, const FoilOptions& options = {});

struct FishBodyOptions {
  double depth_ratio = 1.5;  // max depth (z) / max width (y), (0, 10]
  int rings = 40;            // cross-sections between nose and tail, >= 3
  int segments = 24;         // points around a cross-section, >= 6
};
// A streamlined body of length `length` [m] whose width follows a NACA
// symmetric thickness profile of max width `max_thickness_ratio` x length
// (widest at 30 % of the length), with elliptic cross-sections.
Mesh FishBodyMesh(double length, double max_thickness_ratio,
                  const FishBodyOptions& options = {});

}  // namespace finwing::assets
