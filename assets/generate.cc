#include "assets/generate.h"

#include <cctype>
#include <cmath>

namespace finwing::assets {
namespace {

constexpr double kPi = 3.14159265358979323846;

void Require(bool ok, const std::string& what) {
  if (!ok) throw MeshError(what);
}

// Cosine spacing, dense at both ends where the curvature is.
double Cosine(int i, int n) { return 0.5 * (1 - std::cos(kPi * i / (n - 1))); }

// Faces pointing inward are flipped so that every mesh has outward normals.
void Orient(Mesh& mesh) {
  if (SignedVolume(mesh) >= 0) return;
  for (Eigen::Vector3i& f : mesh.faces) std::swap(f[1], f[2]);
}

// Quads between consecutive rings of `ring` vertices starting at `first`;
// rings are closed loops.
void Stitch(Mesh& mesh, int first, int rings, int ring) {
  for (int j = 0; j + 1 < rings; ++j) {
    for (int k = 0; k < ring; ++k) {
      const int a = first + j * ring + k;
      const int b = first + j * ring + (k + 1) % ring;
      mesh.faces.emplace_back(a, b, b + ring);
      mesh.faces.emplace_back(a, b + ring, a + ring);
    }
  }
}

// A fan from a new vertex `apex` closing the first (`last` false) or last
// ring of a Stitch()ed tube, wound to match the tube's faces.
void Fan(Mesh& mesh, const Eigen::Vector3d& apex, int first, int ring,
         bool last) {
  const int c = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back(apex);
  for (int k = 0; k < ring; ++k) {
    const int a = first + k, b = first + (k + 1) % ring;
    if (last) {
      mesh.faces.emplace_back(c, a, b);
    } else {
      mesh.faces.emplace_back(c, b, a);
    }
  }
}

struct Section {
  std::vector<Eigen::Vector2d> ring;  // (x/c from the leading edge, y/c)
  Eigen::Vector2d inside;             // a point the ring is star-shaped about
};

Section NacaSection(const Naca4& n, int points) {
  auto camber = [&](double x) {
    if (n.m == 0) return Eigen::Vector2d(0, 0);  // (y_c, dy_c/dx)
    if (x < n.p) {
      return Eigen::Vector2d(n.m / (n.p * n.p) * (2 * n.p * x - x * x),
                             2 * n.m / (n.p * n.p) * (n.p - x));
    }
    const double q = (1 - n.p) * (1 - n.p);
    return Eigen::Vector2d(n.m / q * ((1 - 2 * n.p) + 2 * n.p * x - x * x),
                           2 * n.m / q * (n.p - x));
  };
  auto surface = [&](double x, double side) {
    const Eigen::Vector2d c = camber(x);
    const double theta = std::atan(c[1]);
    const double yt = NacaHalfThickness(n.t, x);
    return Eigen::Vector2d(x - side * yt * std::sin(theta),
                           c[0] + side * yt * std::cos(theta));
  };
  Section s;
  // Upper surface from the trailing edge to the leading edge, then the
  // lower surface back, the closed trailing edge shared.
  for (int i = points - 1; i >= 1; --i) {
    s.ring.push_back(surface(Cosine(i, points), +1));
  }
  s.ring.push_back(surface(0, +1));
  for (int i = 1; i < points - 1; ++i) {
    s.ring.push_back(surface(Cosine(i, points), -1));
  }
  s.inside = Eigen::Vector2d(0.3, camber(0.3)[0]);
  return s;
}

}  // namespace

Naca4 ParseNaca4(const std::string& digits) {
  bool ok = digits.size() == 4;
  for (char c : digits) ok = ok && std::isdigit(static_cast<unsigned char>(c));
  Require(ok, "--naca " + digits +
                  ": expected four digits MPXX, e.g. 0012 or 2412");
  Naca4 n;
  n.m = (digits[0] - '0') / 100.0;
  n.p = (digits[1] - '0') / 10.0;
  n.t = std::stoi(digits.substr(2)) / 100.0;
  Require(n.t > 0, "--naca " + digits + ": the thickness XX must be > 0");
  Require(n.m == 0 || n.p > 0,
          "--naca " + digits + ": a cambered section needs P > 0");
  return n;
}

double NacaHalfThickness(double t, double x) {
  return 5 * t *
         (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x +
          0.2843 * x * x * x - 0.1036 * x * x * x * x);
}

Mesh FoilMesh(double chord, double span, const FoilOptions& o) {
  Require(chord > 0 && std::isfinite(chord), "--chord must be > 0 m");
  Require(span > 0 && std::isfinite(span), "--span must be > 0 m");
  Require(o.taper > 0 && o.taper <= 1, "--taper must be in (0, 1]");
  Require(o.sweep_deg >= 0 && o.sweep_deg < 80,
          "--sweep must be in [0, 80) deg");
  Require(o.chord_points >= 5, "chord points must be >= 5");
  const Naca4 naca = ParseNaca4(o.naca);
  const Section section = NacaSection(naca, o.chord_points);
  // A tapered or swept wing kinks at the root (z = 0): it needs a section
  // there, so an odd count of evenly spaced sections.
  const bool kinked = !o.elliptic && (o.taper < 1 || o.sweep_deg > 0);
  int stations = o.span_stations > 0 ? std::max(o.span_stations, 2)
                 : o.elliptic        ? 33
                 : kinked            ? 3
                                     : 2;
  if (kinked && stations % 2 == 0) ++stations;
  const int ring = static_cast<int>(section.ring.size());
  const double tan_sweep = std::tan(o.sweep_deg * kPi / 180);
  Mesh mesh;
  std::vector<double> chords, leading;
  for (int j = 0; j < stations; ++j) {
    // Elliptic planforms want sections dense near the tips.
    const double s = o.elliptic ? 2 * Cosine(j, stations) - 1
                                : -1 + 2.0 * j / (stations - 1);
    const double z = 0.5 * span * s;
    // The elliptic tip keeps 2 % of the chord rather than a zero-area edge.
    const double c = o.elliptic ? chord * std::max(std::sqrt(1 - s * s), 0.02)
                                : chord * (1 - (1 - o.taper) * std::abs(s));
    // The quarter-chord line is straight, swept back from the root's.
    const double x_le = -0.25 * chord - tan_sweep * std::abs(z) + 0.25 * c;
    chords.push_back(c);
    leading.push_back(x_le);
    for (const Eigen::Vector2d& p : section.ring) {
      mesh.vertices.emplace_back(x_le - p.x() * c, p.y() * c, z);
    }
  }
  Stitch(mesh, 0, stations, ring);
  for (int end : {0, stations - 1}) {
    const double c = chords[end];
    Fan(mesh,
        Eigen::Vector3d(leading[end] - section.inside.x() * c,
                        section.inside.y() * c, mesh.vertices[end * ring].z()),
        end * ring, ring, end != 0);
  }
  Orient(mesh);
  return mesh;
}

Mesh FishBodyMesh(double length, double max_thickness_ratio,
                  const FishBodyOptions& o) {
  Require(length > 0 && std::isfinite(length), "--length must be > 0 m");
  Require(max_thickness_ratio > 0 && max_thickness_ratio <= 1,
          "--thickness must be in (0, 1] (max width / length)");
  Require(o.depth_ratio > 0 && o.depth_ratio <= 10,
          "--depth-ratio must be in (0, 10]");
  Require(o.rings >= 3, "--rings must be >= 3");
  Require(o.segments >= 6, "--segments must be >= 6");
  Mesh mesh;
  const int n = o.rings + 2;  // with the nose and tail points
  for (int i = 1; i <= o.rings; ++i) {
    const double s = Cosine(i, n);
    // NacaHalfThickness(t, s) peaks at t / 2: the full width is t x length.
    const double half_width =
        length * NacaHalfThickness(max_thickness_ratio, s);
    const double half_depth = o.depth_ratio * half_width;
    for (int k = 0; k < o.segments; ++k) {
      const double phi = 2 * kPi * k / o.segments;
      mesh.vertices.emplace_back(-s * length, half_width * std::cos(phi),
                                 half_depth * std::sin(phi));
    }
  }
  Stitch(mesh, 0, o.rings, o.segments);
  Fan(mesh, Eigen::Vector3d(0, 0, 0), 0, o.segments, false);
  Fan(mesh, Eigen::Vector3d(-length, 0, 0), (o.rings - 1) * o.segments,
      o.segments, true);
  Orient(mesh);
  return mesh;
}

}  // namespace finwing::assets
