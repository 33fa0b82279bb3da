#include "runner/optimize/surface.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace finwing::optimize {
namespace {

uint64_t EdgeKey(size_t a, size_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(a) << 32) | static_cast<uint64_t>(b);
}

// The two triangles of cell (i, j): split along the diagonal from (i, j) to
// (i+1, j+1).
std::array<std::array<size_t, 3>, 2> CellTriangles(const Surface& s, size_t i,
                                                   size_t j) {
  const size_t n00 = s.Node(i, j), n10 = s.Node(i + 1, j);
  const size_t n01 = s.Node(i, j + 1), n11 = s.Node(i + 1, j + 1);
  return {{{n00, n10, n11}, {n00, n11, n01}}};
}

}  // namespace

Surface::Surface(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  if (x_.size() < 2 || y_.size() < 2) {
    throw std::invalid_argument("a surface needs at least 2 x 2 nodes");
  }
  for (const auto* v : {&x_, &y_}) {
    for (size_t k = 1; k < v->size(); ++k) {
      if (!((*v)[k] > (*v)[k - 1])) {
        throw std::invalid_argument("surface axes must increase");
      }
    }
  }
}

void Surface::AddField(const std::string& name, std::vector<double> values) {
  if (values.size() != x_.size() * y_.size()) {
    throw std::invalid_argument("field " + name + " has the wrong size");
  }
  fields_[name] = std::move(values);
}

const std::vector<double>& Surface::Field(const std::string& name) const {
  const auto it = fields_.find(name);
  if (it == fields_.end()) throw std::invalid_argument("no field " + name);
  return it->second;
}

std::vector<std::string> Surface::FieldNames() const {
  std::vector<std::string> names;
  for (const auto& [name, values] : fields_) names.push_back(name);
  return names;
}

double Surface::At(const std::string& field, const EdgePoint& p) const {
  const auto& f = Field(field);
  return f[p.a] + p.t * (f[p.b] - f[p.a]);
}

std::vector<Polyline> Surface::Contour(
    const std::string& field, double level,
    const std::vector<std::string>& valid_fields) const {
  const auto& f = Field(field);
  std::vector<const std::vector<double>*> checks{&f};
  for (const auto& v : valid_fields) checks.push_back(&Field(v));
  auto valid = [&](size_t n) {
    for (const auto* c : checks) {
      if (!std::isfinite((*c)[n])) return false;
    }
    return true;
  };
  auto above = [&](size_t n) { return f[n] >= level; };
  // Segments between edge points; edges keyed by their nodes.
  std::unordered_map<uint64_t, EdgePoint> points;
  std::unordered_map<uint64_t, std::vector<uint64_t>> links;
  for (size_t j = 0; j + 1 < ny(); ++j) {
    for (size_t i = 0; i + 1 < nx(); ++i) {
      for (const auto& tri : CellTriangles(*this, i, j)) {
        if (!valid(tri[0]) || !valid(tri[1]) || !valid(tri[2])) continue;
        std::vector<uint64_t> crossed;
        for (int e = 0; e < 3; ++e) {
          size_t a = tri[e], b = tri[(e + 1) % 3];
          if (above(a) == above(b)) continue;
          if (a > b) std::swap(a, b);
          const uint64_t key = EdgeKey(a, b);
          if (!points.count(key)) {
            EdgePoint p;
            p.a = a;
            p.b = b;
            p.t = (level - f[a]) / (f[b] - f[a]);
            p.x = x_[a % nx()] + p.t * (x_[b % nx()] - x_[a % nx()]);
            p.y = y_[a / nx()] + p.t * (y_[b / nx()] - y_[a / nx()]);
            points[key] = p;
          }
          crossed.push_back(key);
        }
        if (crossed.size() == 2) {
          links[crossed[0]].push_back(crossed[1]);
          links[crossed[1]].push_back(crossed[0]);
        }
      }
    }
  }
  // Chain: open polylines from their ends first, then closed loops. Keys
  // are visited in sorted order so the result does not depend on hashing.
  std::vector<uint64_t> keys;
  for (const auto& [k, l] : links) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  std::unordered_map<uint64_t, bool> used;
  std::vector<Polyline> out;
  auto walk = [&](uint64_t start) {
    Polyline line;
    uint64_t prev = UINT64_MAX, cur = start;
    while (true) {
      used[cur] = true;
      line.points.push_back(points[cur]);
      uint64_t next = UINT64_MAX;
      for (uint64_t n : links[cur]) {
        if (n != prev && !used[n]) {
          next = n;
          break;
        }
      }
      if (next == UINT64_MAX) {
        for (uint64_t n : links[cur]) {
          if (n == start && n != prev && line.points.size() > 2) {
            line.closed = true;
          }
        }
        break;
      }
      prev = cur;
      cur = next;
    }
    out.push_back(std::move(line));
  };
  for (uint64_t k : keys) {
    if (!used[k] && links[k].size() == 1) walk(k);
  }
  for (uint64_t k : keys) {
    if (!used[k]) walk(k);
  }
  return out;
}

double Surface::Interpolate(const std::string& field, double x,
                            double y) const {
  const auto& f = Field(field);
  if (x < x_.front() || x > x_.back() || y < y_.front() || y > y_.back()) {
    return std::nan("");
  }
  const size_t i = std::min<size_t>(
      std::upper_bound(x_.begin(), x_.end(), x) - x_.begin() - 1, nx() - 2);
  const size_t j = std::min<size_t>(
      std::upper_bound(y_.begin(), y_.end(), y) - y_.begin() - 1, ny() - 2);
  const double u = (x - x_[i]) / (x_[i + 1] - x_[i]);
  const double v = (y - y_[j]) / (y_[j + 1] - y_[j]);
  const double f00 = f[Node(i, j)], f10 = f[Node(i + 1, j)];
  const double f01 = f[Node(i, j + 1)], f11 = f[Node(i + 1, j + 1)];
  // Lower triangle (u >= v): (0,0), (1,0), (1,1); upper: (0,0), (1,1), (0,1).
  if (u >= v) return f00 + u * (f10 - f00) + v * (f11 - f10);
  return f00 + v * (f01 - f00) + u * (f11 - f01);
}

}  // namespace finwing::optimize
