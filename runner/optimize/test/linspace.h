// n equally spaced values from a to b, both included (test helper).
#pragma once

#include <vector>

namespace finwing::optimize {

inline std::vector<double> Linspace(double a, double b, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = a + (b - a) * i / (n - 1);
  return v;
}

}  // namespace finwing::optimize
