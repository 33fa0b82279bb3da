// The optimal gait on a constant-speed contour (Sec. 4.1.4, App. D.4): the
// cost J = J_E + gamma k1 J_SL (4.9) is evaluated along the interpolated
// contour, and its minimum is located between contour points by a parabola
// in arc length. An optimum at an open end of the contour (where the contour
// leaves the grid or the region of successful runs) is flagged: the true
// optimum likely lies outside the grid, and such optima are left out of the
// fits (Sec. 4.1.4).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "runner/optimize/surface.h"

namespace finwing::optimize {

// Names of the surface fields the optimizer reads.
struct CostFields {
  std::string speed = "mean_speed_bl";
  std::string energy = "cost_energy";    // J_E (4.5)
  std::string stroke = "stroke_length";  // J_SL (4.8)
};

struct ContourOptimum {
  bool found = false;                    // the contour exists on the grid
  bool at_boundary = false;              // at an open end of the contour
  double x = 0, y = 0;                   // position on the surface
  double cost = 0;                       // J (4.9)
  std::map<std::string, double> fields;  // every field at the optimum
};

ContourOptimum OptimizeOnContour(const Surface& surface, const CostFields& f,
                                 double speed, double gamma, double k1);

// The points of the constant-speed contour that are Pareto optimal for
// (J_E, J_SL) (Fig. 4.7): no other contour point is better in both.
struct ParetoPoint {
  double x = 0, y = 0, cost_energy = 0, stroke_length = 0;
};
std::vector<ParetoPoint> ParetoFront(const Surface& surface,
                                     const CostFields& f, double speed);

}  // namespace finwing::optimize
