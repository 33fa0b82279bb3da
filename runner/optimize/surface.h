// A field sampled on a rectangular grid (x_i, y_j), interpolated linearly on
// a triangulation of the grid: each cell is split along its rising diagonal
// (MATLAB's scatteredInterpolant 'linear' of App. D.3 on a Delaunay
// triangulation of the same nodes is the same kind of interpolant). Nodes
// whose value is NaN (failed runs) leave out the triangles they belong to.
// Level sets of the interpolant are polylines through points on triangle
// edges; any other field sampled on the same nodes is interpolated at those
// points along the same edges.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace finwing::optimize {

// A point on an edge of the triangulation: node a + t (node b - node a).
struct EdgePoint {
  size_t a = 0, b = 0;  // node indices (a < b)
  double t = 0;         // [0, 1]
  double x = 0, y = 0;
};

struct Polyline {
  std::vector<EdgePoint> points;
  bool closed = false;
  // For an open polyline: each end lies on the edge of the grid or of the
  // valid data (a node whose run failed).
};

class Surface {
 public:
  // x: nx values, y: ny values, both increasing; node (i, j) has index
  // j * nx + i.
  Surface() = default;  // empty; assign a real one before use
  Surface(std::vector<double> x, std::vector<double> y);

  size_t nx() const { return x_.size(); }
  size_t ny() const { return y_.size(); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  size_t Node(size_t i, size_t j) const { return j * x_.size() + i; }

  // Adds a field (one value per node, NaN where unknown).
  void AddField(const std::string& name, std::vector<double> values);
  const std::vector<double>& Field(const std::string& name) const;
  std::vector<std::string> FieldNames() const;

  // The level set field == level as polylines. Triangles with a NaN node in
  // `field` or in any of `valid_fields` are left out.
  std::vector<Polyline> Contour(
      const std::string& field, double level,
      const std::vector<std::string>& valid_fields = {}) const;
  // A field at an edge point (linear along the edge).
  double At(const std::string& field, const EdgePoint& p) const;
  // A field at (x, y) inside the grid; NaN outside or on a left-out
  // triangle.
  double Interpolate(const std::string& field, double x, double y) const;

 private:
  std::vector<double> x_, y_;
  std::map<std::string, std::vector<double>> fields_;
};

}  // namespace finwing::optimize
