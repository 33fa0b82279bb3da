// Fish morphologies for the analytic-model tests: the two tuna sets
// (docs/models.md) carried over to L peduncle/fin pairs, and a deliberately
// irregular fish whose links all differ (so index slips cannot cancel).
#pragma once

#include <string>
#include <vector>

#include "models/generator/fish_generator.h"
#include "models/generator/morphology.h"
#include "plugins/config/config.h"

namespace finwing::testing {

// `base` (an L = 1 set) with its tail split into L pairs of equal length
// ratio; each pair keeps the set's peduncle/fin split, masses and
// coefficients are divided evenly, inertias are the rods' m l^2 / 12 unless
// L = 1 (then the set's own).
inline fish::Morphology WithLinks(const fish::Morphology& base, int links) {
  if (links == 1) return base;
  fish::Morphology m = base;
  m.links = links;
  const double tail = 1.0 - base.beta_b;
  m.beta.assign(links, tail / links);
  m.beta_f.assign(links, base.beta_f[0]);
  m.mass_peduncle.assign(links, base.mass_peduncle[0] / links);
  m.mass_fin.assign(links, base.mass_fin[0] / links);
  m.inertia_peduncle.reset();
  m.inertia_fin.reset();
  auto per_foil = [&](const std::vector<double>& v) {
    std::vector<double> out(links + 1, v[1]);
    out[0] = v[0];
    return out;
  };
  m.cl = per_foil(base.cl);
  m.cd = per_foil(base.cd);
  m.cd_linear = per_foil(base.cd_linear);
  m.c_gamma = per_foil(base.c_gamma);
  m.span = per_foil(base.span);
  m.vortex_span = per_foil(base.vortex_span);
  m.bd_peduncle.assign(links, 0.0);
  m.bd_fin.assign(links, 0.0);
  return m;
}

// Every length, mass and inertia different; damping on every link.
inline fish::Morphology IrregularFish(int links) {
  fish::Morphology m = fish::Morphology::TextSet();
  m.links = links;
  m.l0 = 0.9;
  m.beta_b = 0.55;
  double sum = 0;
  std::vector<double> w;
  for (int i = 0; i < links; ++i) {
    w.push_back(1.0 + 0.37 * i);
    sum += w.back();
  }
  m.beta.clear();
  m.beta_f.clear();
  m.mass_peduncle.clear();
  m.mass_fin.clear();
  for (int i = 0; i < links; ++i) {
    m.beta.push_back((1 - m.beta_b) * w[i] / sum);
    m.beta_f.push_back(0.35 + 0.11 * i);
    m.mass_peduncle.push_back(0.6 + 0.13 * i);
    m.mass_fin.push_back(0.9 - 0.07 * i);
  }
  m.mass_body = 4.2;
  m.inertia_body = 0.21;
  m.cl.assign(links + 1, 0);
  m.cd.assign(links + 1, 0);
  m.cd_linear.assign(links + 1, 0);
  for (int f = 0; f <= links; ++f) {
    m.cl[f] = 1.0 + 1.5 * f;
    m.cd[f] = 2.0 + 0.2 * f;
    m.cd_linear[f] = 1.0 + 0.5 * f;
  }
  m.c_gamma.assign(links + 1, 1.0);
  m.span.assign(links + 1, 1.0);
  m.span[0] = 0.7;
  m.vortex_span.assign(links + 1, Range::kInf);
  m.vortex_span[0] = 0.5;
  m.bd_body = 0.01;
  m.bd_peduncle.assign(links, 0.002);
  m.bd_fin.assign(links, 0.003);
  return m;
}

inline std::string FishXml(
    const fish::Morphology& m,
    const std::string& gait = "omega_hz=15 amp_deg=30 phase_deg=90") {
  fish::FishModelOptions o;
  o.name = "analytic_test";
  o.gait = gait;
  return fish::FishMjcf(m, o);
}

}  // namespace finwing::testing
