#include "runner/optimize/contour_optimum.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace finwing::optimize {
namespace {

// Arc length in grid-normalised coordinates (each axis scaled to [0, 1]).
std::vector<double> ArcLength(const Surface& s, const Polyline& line) {
  const double sx = s.x().back() - s.x().front();
  const double sy = s.y().back() - s.y().front();
  std::vector<double> arc(line.points.size(), 0.0);
  for (size_t k = 1; k < line.points.size(); ++k) {
    const auto& a = line.points[k - 1];
    const auto& b = line.points[k];
    arc[k] = arc[k - 1] + std::hypot((b.x - a.x) / sx, (b.y - a.y) / sy);
  }
  return arc;
}

}  // namespace

ContourOptimum OptimizeOnContour(const Surface& surface, const CostFields& f,
                                 double speed, double gamma, double k1) {
  ContourOptimum best;
  const auto lines = surface.Contour(f.speed, speed, {f.energy, f.stroke});
  double best_vertex_cost = std::numeric_limits<double>::infinity();
  const Polyline* best_line = nullptr;
  size_t best_k = 0;
  auto cost_at = [&](const EdgePoint& p) {
    return surface.At(f.energy, p) + gamma * k1 * surface.At(f.stroke, p);
  };
  for (const auto& line : lines) {
    for (size_t k = 0; k < line.points.size(); ++k) {
      const double c = cost_at(line.points[k]);
      if (c < best_vertex_cost) {
        best_vertex_cost = c;
        best_line = &line;
        best_k = k;
      }
    }
  }
  if (!best_line) return best;
  best.found = true;
  const Polyline& line = *best_line;
  const size_t n = line.points.size();
  best.at_boundary = !line.closed && (best_k == 0 || best_k + 1 == n);
  // Sub-vertex minimum: a parabola through the best vertex and its two
  // neighbours, in arc length, its minimum kept between the neighbours.
  const auto arc = ArcLength(surface, line);
  size_t k0 = best_k, k1i = best_k;
  double w = 0;  // position: points[k0] + w (points[k1i] - points[k0])
  best.cost = best_vertex_cost;
  const bool has_left = best_k > 0 || line.closed;
  const bool has_right = best_k + 1 < n || line.closed;
  if (has_left && has_right && n >= 3) {
    const size_t kl = best_k > 0 ? best_k - 1 : n - 1;
    const size_t kr = best_k + 1 < n ? best_k + 1 : 0;
    const double total = arc.back();
    double sl = best_k > 0 ? arc[kl] : arc[kl] - total;
    double sc = arc[best_k];
    double sr = best_k + 1 < n ? arc[kr] : arc[kr] + total;
    const double cl = cost_at(line.points[kl]);
    const double cc = best_vertex_cost;
    const double cr = cost_at(line.points[kr]);
    // Vertex of the parabola through (sl, cl), (sc, cc), (sr, cr).
    const double d1 = (cc - cl) / (sc - sl), d2 = (cr - cc) / (sr - sc);
    const double curvature = (d2 - d1) / (sr - sl);
    if (curvature > 0 && sr > sc && sc > sl) {
      double s_star = 0.5 * (sl + sc) - d1 / (2 * curvature);
      s_star = std::clamp(s_star, sl, sr);
      // The parabola's value at s_star (Newton form).
      best.cost =
          cl + d1 * (s_star - sl) + curvature * (s_star - sl) * (s_star - sc);
      if (s_star < sc) {
        k0 = kl;
        k1i = best_k;
        w = (s_star - sl) / (sc - sl);
      } else {
        k0 = best_k;
        k1i = kr;
        w = (s_star - sc) / (sr - sc);
      }
    }
  }
  const EdgePoint& a = line.points[k0];
  const EdgePoint& b = line.points[k1i];
  best.x = a.x + w * (b.x - a.x);
  best.y = a.y + w * (b.y - a.y);
  // Every field along the polyline at the same position.
  for (const auto& field : surface.FieldNames()) {
    best.fields[field] = surface.At(field, a) +
                         w * (surface.At(field, b) - surface.At(field, a));
  }
  return best;
}

std::vector<ParetoPoint> ParetoFront(const Surface& surface,
                                     const CostFields& f, double speed) {
  std::vector<ParetoPoint> all;
  for (const auto& line :
       surface.Contour(f.speed, speed, {f.energy, f.stroke})) {
    for (const auto& p : line.points) {
      all.push_back(
          {p.x, p.y, surface.At(f.energy, p), surface.At(f.stroke, p)});
    }
  }
  std::sort(all.begin(), all.end(),
            [](const ParetoPoint& a, const ParetoPoint& b) {
              return a.cost_energy < b.cost_energy ||
                     (a.cost_energy == b.cost_energy &&
                      a.stroke_length < b.stroke_length);
            });
  std::vector<ParetoPoint> front;
  double best_stroke = std::numeric_limits<double>::infinity();
  for (const auto& p : all) {
    if (p.stroke_length < best_stroke) {
      front.push_back(p);
      best_stroke = p.stroke_length;
    }
  }
  return front;
}

}  // namespace finwing::optimize
