#include "runner/sweep/grid.h"

#include <charconv>
#include <limits>

#include "plugins/config/config.h"

namespace finwing::sweep {

Grid::Grid(std::vector<Axis> axes) : axes_(std::move(axes)) {
  size_ = axes_.empty() ? 0 : 1;
  strides_.assign(axes_.size(), 1);
  for (int a = static_cast<int>(axes_.size()) - 1; a >= 0; --a) {
    strides_[a] = size_;
    const size_t n = axes_[a].values.size();
    if (n != 0 && size_ > std::numeric_limits<size_t>::max() / n / 16) {
      throw ConfigError("the grid has too many points");
    }
    size_ *= n;
  }
}

std::vector<double> Grid::Point(size_t index) const {
  std::vector<double> p(axes_.size());
  for (size_t a = 0; a < axes_.size(); ++a) {
    p[a] = axes_[a].values[(index / strides_[a]) % axes_[a].values.size()];
  }
  return p;
}

std::vector<size_t> Grid::Position(size_t index) const {
  std::vector<size_t> p(axes_.size());
  for (size_t a = 0; a < axes_.size(); ++a) {
    p[a] = (index / strides_[a]) % axes_[a].values.size();
  }
  return p;
}

size_t Grid::Index(const std::vector<size_t>& position) const {
  size_t index = 0;
  for (size_t a = 0; a < axes_.size(); ++a) index += position[a] * strides_[a];
  return index;
}

int Grid::AxisIndex(const std::string& name) const {
  for (size_t a = 0; a < axes_.size(); ++a) {
    if (axes_[a].name == name) return static_cast<int>(a);
  }
  return -1;
}

std::string Shard::ToString() const {
  return std::to_string(k) + "/" + std::to_string(n);
}

Shard ParseShard(const std::string& text, const std::string& where) {
  const auto slash = text.find('/');
  Shard s;
  auto parse = [&](const std::string& part, int& out) {
    const auto [ptr, ec] =
        std::from_chars(part.data(), part.data() + part.size(), out);
    return !part.empty() && ec == std::errc() &&
           ptr == part.data() + part.size();
  };
  if (slash == std::string::npos || !parse(text.substr(0, slash), s.k) ||
      !parse(text.substr(slash + 1), s.n) || s.n < 1 || s.k < 1 || s.k > s.n) {
    throw ConfigError(where +
                      ": expected K/N with 1 <= K <= N (shard K of N), "
                      "got '" +
                      text + "'");
  }
  return s;
}

}  // namespace finwing::sweep
