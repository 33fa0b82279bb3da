#include "runner/attach/geometry.h"

#include <charconv>
#include <cmath>
#include <numbers>

#include "assets/measure.h"
#include "plugins/config/config.h"
#include "plugins/config/number_text.h"

namespace finwing::attach {
namespace {

constexpr double kPi = std::numbers::pi;

// The volume-weighted sum of tetrahedra (0, a, b, c) centroids, times 6:
// the first moment of a closed mesh by the divergence theorem.
Eigen::Vector3d MeshMoment(const assets::Mesh& mesh) {
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3i& f : mesh.faces) {
    const Eigen::Vector3d& a = mesh.vertices[f[0]];
    const Eigen::Vector3d& b = mesh.vertices[f[1]];
    const Eigen::Vector3d& c = mesh.vertices[f[2]];
    moment += a.dot(b.cross(c)) * (a + b + c) / 4;
  }
  return moment;
}

// Support half-width h(v) of a centred primitive, v a unit vector of the
// geom frame: its points p satisfy |v . p| <= h.
double HalfWidth(const Geom& g, const Eigen::Vector3d& v) {
  const Eigen::Vector3d& s = g.size;
  switch (g.shape) {
    case Shape::kSphere:
      return s[0];
    case Shape::kCapsule:
      return s[0] + s[1] * std::abs(v.z());
    case Shape::kCylinder:
      return s[1] * std::abs(v.z()) + s[0] * v.head<2>().norm();
    case Shape::kBox:
      return s.cwiseProduct(v.cwiseAbs()).sum();
    case Shape::kEllipsoid:
      return s.cwiseProduct(v).norm();
    default:
      return 0;
  }
}

}  // namespace

double Tidy(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof(text), v,
                                 std::chars_format::general, 12)
                       .ptr;
  double out = v;
  std::from_chars(text, end, out);
  return out;
}

Eigen::Vector3d Tidy(const Eigen::Vector3d& v) {
  const double zero = 1e-12 * v.norm();
  return v.unaryExpr(
      [zero](double c) { return std::abs(c) < zero ? 0.0 : Tidy(c); });
}

double Volume(const Geom& g) {
  const Eigen::Vector3d& s = g.size;
  switch (g.shape) {
    case Shape::kSphere:
      return 4 * kPi * s[0] * s[0] * s[0] / 3;
    case Shape::kCapsule:
      return kPi * s[0] * s[0] * (2 * s[1] + 4 * s[0] / 3);
    case Shape::kCylinder:
      return kPi * s[0] * s[0] * 2 * s[1];
    case Shape::kBox:
      return 8 * s.prod();
    case Shape::kEllipsoid:
      return 4 * kPi * s.prod() / 3;
    case Shape::kMesh:
      return std::abs(assets::SignedVolume(g.mesh));
    default:
      return 0;
  }
}

Eigen::Vector3d Centroid_B(const Geom& g) {
  if (g.shape != Shape::kMesh) return g.p_BG;
  const double six_v = 6 * assets::SignedVolume(g.mesh);
  if (six_v == 0) return g.p_BG;
  return g.p_BG + g.R_BG * (MeshMoment(g.mesh) / six_v);
}

Interval Extent(const Geom& g, const Eigen::Vector3d& u_B) {
  const Eigen::Vector3d v = g.R_BG.transpose() * u_B;
  const double centre = u_B.dot(g.p_BG);
  if (g.shape != Shape::kMesh) {
    const double h = HalfWidth(g, v);
    return {centre - h, centre + h};
  }
  Interval out{std::numeric_limits<double>::infinity(),
               -std::numeric_limits<double>::infinity()};
  for (const Eigen::Vector3d& p : g.mesh.vertices) {
    out.lo = std::min(out.lo, centre + v.dot(p));
    out.hi = std::max(out.hi, centre + v.dot(p));
  }
  return g.mesh.vertices.empty() ? Interval{centre, centre} : out;
}

std::optional<Eigen::Vector3d> LongAxisAcross_B(const Geom& g,
                                                const Eigen::Vector3d& e3_B) {
  // An axis within 1e-3 rad of e3 has no direction across it.
  constexpr double kAlong = 1e-3;
  const auto across = [&](const Eigen::Vector3d& axis) {
    return Eigen::Vector3d(axis - axis.dot(e3_B) * e3_B);
  };
  if (g.shape == Shape::kSphere) return std::nullopt;
  if (g.shape == Shape::kCapsule || g.shape == Shape::kCylinder) {
    const Eigen::Vector3d u = across(g.R_BG.col(2));
    if (u.norm() < kAlong) return std::nullopt;
    return u.normalized();
  }
  std::optional<Eigen::Vector3d> longest;
  double widest = -1;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d u = across(g.R_BG.col(k));
    if (u.norm() < kAlong) continue;
    const Interval e = Extent(g, u.normalized());
    if (e.hi - e.lo > widest) widest = e.hi - e.lo, longest = u.normalized();
  }
  return longest;
}

FoilFrame MeasureFoilFrame(const Geom& g, const Eigen::Vector3d& b1_B,
                           const Eigen::Vector3d& e3_B,
                           std::optional<double> chord,
                           std::optional<double> span,
                           const std::string& where) {
  FoilFrame f;
  f.R_BF.col(0) = b1_B;
  f.R_BF.col(1) = e3_B.cross(b1_B);
  f.R_BF.col(2) = e3_B;
  const Interval along = Extent(g, b1_B);
  const Interval across = Extent(g, e3_B);
  f.chord = chord.value_or(Tidy(along.hi - along.lo));
  f.span = span.value_or(Tidy(across.hi - across.lo));
  // The quarter chord on the line through the geom's centre along b1.
  const Eigen::Vector3d centre_B = Centroid_B(g);
  f.p_BQ = Tidy(Eigen::Vector3d(
      centre_B + (along.hi - f.chord / 4 - b1_B.dot(centre_B)) * b1_B));
  if (g.shape == Shape::kMesh && !chord && !span) {
    // A fin's mean chord S/b and chord-weighted quarter chord.
    assets::Mesh m = g.mesh;
    const Eigen::Matrix3d R_FG = f.R_BF.transpose() * g.R_BG;
    for (Eigen::Vector3d& p : m.vertices) p = R_FG * p;
    const assets::FoilGeometry fg = assets::MeasureFoil(m, {0, 2, 200}, where);
    f.chord = Tidy(fg.mean_chord);
    f.span = Tidy(fg.span);
    f.p_BQ = Tidy(Eigen::Vector3d(g.p_BG + f.R_BF * fg.quarter_chord));
  }
  if (!(f.chord > 1e-9) || !(f.span > 1e-9)) {
    throw ConfigError(where + ": geom '" + g.name +
                      "' has a degenerate chord or span (chord " +
                      FormatNumber(f.chord) + " m, span " +
                      FormatNumber(f.span) +
                      " m); give chord and span in (0, inf) m, or another "
                      "chord_axis");
  }
  return f;
}

}  // namespace finwing::attach
