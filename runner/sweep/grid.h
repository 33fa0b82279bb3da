// A grid of points: the Cartesian product of axes (Sec. 4.1.2.1), numbered
// as the one-dimensional list of (4.2): row-major, the last axis fastest.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "runner/sweep/axis.h"

namespace finwing::sweep {

class Grid {
 public:
  Grid() = default;
  explicit Grid(std::vector<Axis> axes);

  const std::vector<Axis>& axes() const { return axes_; }
  size_t size() const { return size_; }
  // The axis values of point `index` (one per axis, in axis order).
  std::vector<double> Point(size_t index) const;
  // The per-axis positions of point `index`.
  std::vector<size_t> Position(size_t index) const;
  size_t Index(const std::vector<size_t>& position) const;
  // Index of the axis named `name`, or -1.
  int AxisIndex(const std::string& name) const;

 private:
  std::vector<Axis> axes_;
  std::vector<size_t> strides_;
  size_t size_ = 0;
};

// A part of a grid for job arrays: shard k of n (1-based) owns the points
// whose index i has i mod n == k - 1 (round robin, so that cheap and costly
// regions of the grid spread evenly over the shards).
struct Shard {
  int k = 1;
  int n = 1;
  bool Owns(size_t index) const {
    return static_cast<int>(index % static_cast<size_t>(n)) == k - 1;
  }
  bool whole() const { return n == 1; }
  std::string ToString() const;
};

// "K/N" with 1 <= K <= N; throws ConfigError naming `where`.
Shard ParseShard(const std::string& text, const std::string& where);

}  // namespace finwing::sweep
