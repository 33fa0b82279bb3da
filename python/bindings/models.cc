// finwing.fish and finwing.ornithopter: the generators of `finwing model`,
// whose models are loaded (plugins included) before they are returned.
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "models/files/fish_model_file.h"
#include "models/files/ornithopter_model_file.h"
#include "models/generator/morphology.h"
#include "plugins/config/config.h"
#include "python/bindings/bindings.h"

namespace nb = nanobind;

namespace finwing::python {
namespace {

std::string FishMjcf(const std::string& preset,
                     const std::vector<std::string>& morphology,
                     const std::vector<std::string>& gait, bool added_mass,
                     bool downwash, const std::string& name, double timestep,
                     const std::string& integrator) {
  if (!fish::Preset(preset)) {
    throw ConfigError(
        "finwing.fish: preset '" + preset +
        "': expected text, appendix, carangiform or anguilliform");
  }
  fish::FishModelRequest request;
  request.preset = preset;
  request.set = morphology;
  request.gait = gait;
  request.added_mass = added_mass;
  request.downwash = downwash;
  request.name = name;
  request.timestep = timestep;
  request.integrator = integrator;
  request.meshes = false;  // text only: no mesh files beside it
  return fish::WriteFishModel(request).text;
}

using ornithopter::OrnithopterDesign;
using ornithopter::OrnithopterModelRequest;
using Setter = std::function<void(OrnithopterModelRequest&, nb::handle)>;

template <typename T>
Setter Field(T OrnithopterDesign::*field) {
  return [field](OrnithopterModelRequest& r, nb::handle value) {
    r.design.*field = nb::cast<T>(value);
  };
}

Setter RockerField(double gait::CrankRockerLengths::*field) {
  return [field](OrnithopterModelRequest& r, nb::handle value) {
    r.design.rocker.*field = nb::cast<double>(value);
  };
}

// The keyword arguments of finwing.ornithopter: the options of `finwing
// model ornithopter` without their dashes (docs/ornithopter.md).
const std::map<std::string, Setter>& OrnithopterKeys() {
  static const std::map<std::string, Setter> keys = {
      {"span", Field(&OrnithopterDesign::span)},
      {"mac", Field(&OrnithopterDesign::mac)},
      {"mass", Field(&OrnithopterDesign::mass)},
      {"flap_up_deg", Field(&OrnithopterDesign::flap_up_deg)},
      {"flap_down_deg", Field(&OrnithopterDesign::flap_down_deg)},
      {"chord_stations", Field(&OrnithopterDesign::chord_stations)},
      {"chord_shape", Field(&OrnithopterDesign::chord_shape)},
      {"elements", Field(&OrnithopterDesign::elements)},
      {"law", Field(&OrnithopterDesign::law)},
      {"cl", Field(&OrnithopterDesign::cl)},
      {"cd", Field(&OrnithopterDesign::cd)},
      {"cd0", Field(&OrnithopterDesign::cd0)},
      {"cd_linear", Field(&OrnithopterDesign::cd_linear)},
      {"wing_mass", Field(&OrnithopterDesign::wing_mass)},
      {"spar_fraction", Field(&OrnithopterDesign::spar_fraction)},
      {"tail_mass", Field(&OrnithopterDesign::tail_mass)},
      {"rigid", Field(&OrnithopterDesign::rigid)},
      {"twist_gj", Field(&OrnithopterDesign::twist_gj)},
      {"twist_beta", Field(&OrnithopterDesign::twist_beta)},
      {"tail", Field(&OrnithopterDesign::tail)},
      {"tail_span", Field(&OrnithopterDesign::tail_span)},
      {"tail_chord", Field(&OrnithopterDesign::tail_chord)},
      {"tail_le_x", Field(&OrnithopterDesign::tail_le_x)},
      {"tail_elements", Field(&OrnithopterDesign::tail_elements)},
      {"drive", Field(&OrnithopterDesign::drive)},
      {"crank", RockerField(&gait::CrankRockerLengths::crank)},
      {"coupler", RockerField(&gait::CrankRockerLengths::coupler)},
      {"rocker_arm", RockerField(&gait::CrankRockerLengths::rocker)},
      {"ground", RockerField(&gait::CrankRockerLengths::ground)},
      {"freq_hz", Field(&OrnithopterDesign::freq_hz)},
      {"alpha_deg", Field(&OrnithopterDesign::alpha_deg)},
      {"alpha_range_deg",
       [](OrnithopterModelRequest& r, nb::handle value) {
         r.alpha_range_deg = nb::cast<std::vector<double>>(value);
       }},
      {"re", Field(&OrnithopterDesign::re)},
      {"density", Field(&OrnithopterDesign::density)},
      {"viscosity", Field(&OrnithopterDesign::viscosity)},
      {"timestep", Field(&OrnithopterDesign::timestep)},
      {"name", Field(&OrnithopterDesign::name)},
  };
  return keys;
}

std::string OrnithopterMjcf(const nb::dict& options) {
  OrnithopterModelRequest request;
  const auto& keys = OrnithopterKeys();
  for (auto [key, value] : options) {
    const std::string name = nb::cast<std::string>(key);
    const auto it = keys.find(name);
    if (it == keys.end()) {
      std::string valid;
      for (const auto& [k, setter] : keys)
        valid += (valid.empty() ? "" : ", ") + k;
      throw ConfigError("finwing.ornithopter: unknown option '" + name +
                        "'; valid: " + valid);
    }
    try {
      it->second(request, value);
    } catch (const nb::cast_error&) {
      throw ConfigError("finwing.ornithopter: option '" + name +
                        "' has the wrong type (" +
                        nb::cast<std::string>(nb::str(value.type())) + ")");
    }
  }
  return ornithopter::WriteOrnithopterModel(request).text;
}

}  // namespace

void BindModels(nb::module_& m) {
  m.def("fish_mjcf", &FishMjcf, nb::arg("preset"), nb::arg("morphology"),
        nb::arg("gait"), nb::arg("added_mass"), nb::arg("downwash"),
        nb::arg("name"), nb::arg("timestep"), nb::arg("integrator"),
        "The MJCF text of `finwing model fish` (primitive geoms).");
  m.def("ornithopter_mjcf", &OrnithopterMjcf, nb::arg("options"),
        "The MJCF text of `finwing model ornithopter` with these options.");
  m.def("ornithopter_options", [] {
    std::vector<std::string> names;
    for (const auto& [k, setter] : OrnithopterKeys()) names.push_back(k);
    return names;
  });
}

}  // namespace finwing::python
