// The geometry of MuJoCo's primitive and mesh geoms in their body's frame:
// volumes, centroids, extents along a direction, and the foil frame of a
// geom (chord, span, quarter-chord point). Pure functions: no MuJoCo types.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>

#include "assets/mesh.h"

namespace finwing::attach {

enum class Shape {
  kSphere,
  kCapsule,
  kCylinder,
  kBox,
  kEllipsoid,
  kMesh,
  kOther
};

// A compiled geom: MuJoCo's geom_size, its pose in the body frame and, for
// a mesh, its vertices and faces in the geom frame.
struct Geom {
  std::string name;
  Shape shape = Shape::kOther;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_BG = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_BG = Eigen::Matrix3d::Identity();
  assets::Mesh mesh;
};

// `v` to 12 significant digits. A measurement's last bits are the rounding
// noise of MuJoCo's compiled rotations (a capsule 1.2 m long measures
// 1.2000000000000002 m), far below any model's precision.
double Tidy(double v);
// Each component to 12 significant digits, and to zero below 1e-12 |v|.
Eigen::Vector3d Tidy(const Eigen::Vector3d& v);

// Volume [m^3]; 0 for shapes without one (planes, height fields).
double Volume(const Geom& g);
// Centroid of the volume in the body frame [m].
Eigen::Vector3d Centroid_B(const Geom& g);

// The range [lo, hi] of u . p over the geom's points p (body frame), u a
// unit vector of the body frame [m].
struct Interval {
  double lo = 0, hi = 0;
};
Interval Extent(const Geom& g, const Eigen::Vector3d& u_B);

// The geom's long axis across the span axis e3_B (unit, body frame): a unit
// vector perpendicular to e3_B, of either sign. A capsule's or cylinder's
// axis made perpendicular to e3_B; of a box's, ellipsoid's or mesh's three
// axes, each made perpendicular to e3_B, the one along which the geom is
// widest (a fin's chord, not its span). nullopt for a geom round about e3_B
// (a sphere, a capsule or cylinder along e3_B): every direction is alike.
std::optional<Eigen::Vector3d> LongAxisAcross_B(const Geom& g,
                                                const Eigen::Vector3d& e3_B);

// A foil site: x = b1 (trailing edge -> leading edge), y = b2, z = e3.
struct FoilFrame {
  Eigen::Vector3d p_BQ = Eigen::Vector3d::Zero();      // quarter-chord point
  Eigen::Matrix3d R_BF = Eigen::Matrix3d::Identity();  // columns b1, b2, e3
  double chord = 0;                                    // l [m]
  double span = 0;                                     // b [m]
};

// The foil of geom `g` with chord axis b1_B and span axis e3_B (unit,
// orthogonal): chord and span are its extents along them (a mesh's mean
// chord S/b, as `finwing assets measure` gives), unless given, all that is
// measured Tidy; the quarter
// chord lies chord/4 behind the leading edge, on the geom's centre line.
// `where` names the body in messages. Throws ConfigError on a chord or span
// of zero length.
FoilFrame MeasureFoilFrame(const Geom& g, const Eigen::Vector3d& b1_B,
                           const Eigen::Vector3d& e3_B,
                           std::optional<double> chord,
                           std::optional<double> span,
                           const std::string& where);

}  // namespace finwing::attach
