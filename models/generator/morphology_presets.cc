// The morphology presets (morphology.h): the parameter sets of the
// dissertation and the carangiform and anguilliform sets of docs/models.md.
#include "models/generator/morphology.h"

#include <optional>
#include <string>
#include <vector>

namespace finwing::fish {

Morphology Morphology::TextSet() {
  Morphology m;
  m.links = 1;
  m.l0 = 1.0;
  m.beta_b = 0.8;
  m.beta = {0.2};
  m.beta_f = {0.5};
  m.mass_body = 5;
  m.mass_peduncle = {0.75};
  m.mass_fin = {1.0};
  m.cl = {1, 6};
  m.cd = {2, 2};
  m.cd_linear = {2, 2};
  m.c_gamma = {1, 1};
  m.span = {1, 1};
  m.vortex_span = {Range::kInf, Range::kInf};
  m.bd_peduncle = {0};
  m.bd_fin = {0};
  m.density = 1000;
  m.viscosity = 1.0e-6;
  return m;
}

Morphology Morphology::AppendixSet() {
  Morphology m = TextSet();
  // l = 0.45, 0.15, 0.15 m; I = 844, 14, 14 kg cm^2; C_D = 3, 3;
  // C_D,linear = 4, 1 (App. D.2).
  m.l0 = 0.75;
  m.beta_b = 0.6;
  m.beta = {0.4};
  m.beta_f = {0.5};
  m.inertia_body = 844e-4;
  m.inertia_peduncle = std::vector<double>{14e-4};
  m.inertia_fin = std::vector<double>{14e-4};
  m.cd = {3, 3};
  m.cd_linear = {4, 1};
  return m;
}

Morphology Morphology::Carangiform() {
  // Two pairs over the rear 40 %: a stiff fore-body, a flexing mid-body
  // pair with a small lifting keel, the caudal pair with the tuna's fin.
  Morphology m = TextSet();
  m.links = 2;
  m.beta_b = 0.6;
  m.beta = {0.2, 0.2};
  m.beta_f = {0.5, 0.5};
  m.mass_body = 4.5;
  m.mass_peduncle = {0.75, 0.5};
  m.mass_fin = {0.75, 0.75};
  m.cl = {1, 2, 6};
  m.cd = {2, 2, 2};
  m.cd_linear = {2, 2, 2};
  m.c_gamma = {1, 1, 1};
  m.span = {1, 1, 1};
  m.vortex_span = {Range::kInf, Range::kInf, Range::kInf};
  m.bd_peduncle = {0, 0};
  m.bd_fin = {0, 0};
  return m;
}

Morphology Morphology::Anguilliform() {
  // An eel: a short head and four equal pairs along 80 % of the length,
  // mass spread nearly evenly, every segment a weak lifting surface.
  Morphology m = TextSet();
  m.links = 4;
  m.beta_b = 0.2;
  m.beta = {0.2, 0.2, 0.2, 0.2};
  m.beta_f = {0.5, 0.5, 0.5, 0.5};
  m.mass_body = 1.5;
  m.mass_peduncle = {0.9, 0.8, 0.7, 0.6};
  m.mass_fin = {0.9, 0.8, 0.7, 0.6};
  m.cl = {1, 1, 1, 1, 2};
  m.cd = {2, 2, 2, 2, 2};
  m.cd_linear = {2, 2, 2, 2, 2};
  m.c_gamma = {1, 1, 1, 1, 1};
  m.span = {1, 1, 1, 1, 1};
  m.vortex_span = std::vector<double>(5, Range::kInf);
  m.bd_peduncle = {0, 0, 0, 0};
  m.bd_fin = {0, 0, 0, 0};
  return m;
}

namespace {

struct NamedPreset {
  std::string name;
  Morphology (*make)();
};

const std::vector<NamedPreset>& Presets() {
  static const std::vector<NamedPreset> presets = {
      {"text", &Morphology::TextSet},
      {"appendix", &Morphology::AppendixSet},
      {"carangiform", &Morphology::Carangiform},
      {"anguilliform", &Morphology::Anguilliform}};
  return presets;
}

}  // namespace

const std::vector<std::string>& PresetNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& p : Presets()) out.push_back(p.name);
    return out;
  }();
  return names;
}

std::string PresetList() {
  std::string list;
  for (const auto& name : PresetNames()) {
    list += (list.empty() ? "" : ", ") + name;
  }
  return list;
}

std::optional<Morphology> Preset(const std::string& name) {
  for (const auto& p : Presets()) {
    if (p.name == name) return p.make();
  }
  return std::nullopt;
}

Morphology PresetNamed(const std::string& name, const std::string& where) {
  if (auto m = Preset(name)) return *m;
  throw ConfigError(where + ": expected one of {" + PresetList() + "}, got '" +
                    name + "'");
}

}  // namespace finwing::fish
