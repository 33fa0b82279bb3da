#include "runner/optimize/gait_optimization.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "plugins/config/config.h"

namespace finwing::optimize {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> Sorted(const std::set<double>& s) {
  return {s.begin(), s.end()};
}

size_t Find(const std::vector<double>& v, double x) {
  return std::lower_bound(v.begin(), v.end(), x) - v.begin();
}

}  // namespace

std::vector<Slice> MakeSlices(const GridTable& t) {
  const int cx = t.Column("amp_deg"), cy = t.Column("omega_hz");
  const bool swept_x = std::count(t.axes.begin(), t.axes.end(), "amp_deg");
  const bool swept_y = std::count(t.axes.begin(), t.axes.end(), "omega_hz");
  if (cx < 0 || cy < 0 || !swept_x || !swept_y) {
    throw ConfigError(t.dir +
                      ": gait optimization needs a sweep over both "
                      "omega_hz and amp_deg (its axes: " +
                      [&] {
                        std::string s;
                        for (const auto& a : t.axes)
                          s += (s.empty() ? "" : ", ") + a;
                        return s;
                      }() +
                      ")");
  }
  std::vector<std::string> others;
  for (const auto& a : t.axes) {
    if (a != "amp_deg" && a != "omega_hz") others.push_back(a);
  }
  // Group rows by the values of the other axes.
  std::map<std::vector<double>, std::vector<size_t>> groups;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<double> key;
    for (const auto& a : others) key.push_back(t.rows[r][t.Column(a)]);
    groups[key].push_back(r);
  }
  std::vector<Slice> slices;
  for (const auto& [key, rows] : groups) {
    std::set<double> xs, ys;
    for (size_t r : rows) {
      xs.insert(t.rows[r][cx]);
      ys.insert(t.rows[r][cy]);
    }
    const auto x = Sorted(xs), y = Sorted(ys);
    if (x.size() < 2 || y.size() < 2) {
      throw ConfigError(t.dir +
                        ": optimization needs at least 2 values of "
                        "omega_hz and of amp_deg");
    }
    Slice s{{}, rows, Surface(x, y)};
    for (size_t k = 0; k < others.size(); ++k) s.fixed[others[k]] = key[k];
    for (size_t c = 0; c < t.columns.size(); ++c) {
      std::vector<double> field(x.size() * y.size(), std::nan(""));
      for (size_t r : rows) {
        if (t.status[r] != "ok") continue;
        field[s.surface.Node(Find(x, t.rows[r][cx]), Find(y, t.rows[r][cy]))] =
            t.rows[r][c];
      }
      s.surface.AddField(t.columns[c], std::move(field));
    }
    slices.push_back(std::move(s));
  }
  return slices;
}

double DefaultK1(const GridTable& t) {
  const auto je = t.Values("cost_energy");
  const auto sl = t.Values("stroke_length");
  std::vector<double> ratio;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (t.status[r] == "ok" && sl[r] > 0 && std::isfinite(je[r] / sl[r])) {
      ratio.push_back(je[r] / sl[r]);
    }
  }
  if (ratio.empty()) {
    throw ConfigError(t.dir + ": no successful runs to scale k1 with");
  }
  std::nth_element(ratio.begin(), ratio.begin() + ratio.size() / 2,
                   ratio.end());
  return 0.1 * ratio[ratio.size() / 2];
}

std::vector<GaitOptimum> OptimizeAll(const std::vector<Slice>& slices,
                                     const std::vector<double>& gammas,
                                     const std::vector<double>& speeds,
                                     double k1) {
  std::vector<GaitOptimum> out;
  const CostFields fields;
  for (size_t s = 0; s < slices.size(); ++s) {
    for (double gamma : gammas) {
      for (double speed : speeds) {
        GaitOptimum g;
        g.slice = s;
        g.gamma = gamma;
        g.speed_bl = speed;
        g.optimum =
            OptimizeOnContour(slices[s].surface, fields, speed, gamma, k1);
        if (!g.optimum.found) continue;
        const auto& o = g.optimum;
        g.amp_deg = o.x;
        g.omega_hz = o.y;
        g.phi0 = o.x * kPi / 180 * 2 * kPi * o.y;
        g.cost = o.cost;
        g.cost_energy = o.fields.at("cost_energy");
        g.stroke_length = o.fields.at("stroke_length");
        g.mean_speed = o.fields.count("mean_speed") ? o.fields.at("mean_speed")
                                                    : std::nan("");
        // St = f J_SL / U (docs/sweeps.md).
        g.strouhal = g.omega_hz * g.stroke_length / g.mean_speed;
        out.push_back(g);
      }
    }
  }
  return out;
}

std::vector<GaitLaw> FitLaws(const std::vector<GaitOptimum>& optima,
                             size_t slices, const std::vector<double>& gammas) {
  std::vector<GaitLaw> laws;
  for (size_t s = 0; s < slices; ++s) {
    for (double gamma : gammas) {
      std::vector<double> v, phi, omega, st;
      double top_speed = -1, st_top = std::nan("");
      for (const auto& o : optima) {
        if (o.slice != s || o.gamma != gamma || o.optimum.at_boundary) continue;
        v.push_back(o.speed_bl);
        phi.push_back(o.phi0);
        omega.push_back(2 * kPi * o.omega_hz);
        st.push_back(o.strouhal);
        if (o.speed_bl > top_speed) {
          top_speed = o.speed_bl;
          st_top = o.strouhal;
        }
      }
      GaitLaw law;
      law.slice = s;
      law.gamma = gamma;
      law.phi0 = FitLine(v, phi);
      law.omega = FitLine(v, omega);
      law.amp_low_deg = law.phi0.intercept / law.omega.intercept * 180 / kPi;
      law.amp_high_deg = law.phi0.slope / law.omega.slope * 180 / kPi;
      law.strouhal_min =
          st.empty() ? std::nan("") : *std::min_element(st.begin(), st.end());
      law.strouhal_max =
          st.empty() ? std::nan("") : *std::max_element(st.begin(), st.end());
      law.strouhal_at_top_speed = st_top;
      laws.push_back(law);
    }
  }
  return laws;
}

}  // namespace finwing::optimize
