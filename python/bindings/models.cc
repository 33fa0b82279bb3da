// finwing.fish and finwing.ornithopter: the generators of `finwing model`,
// whose models are loaded (plugins included) before they are returned.
#include <nanobind/nanobind.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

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

// `keys` are fish::FishModelKeys()'s; the text only, without mesh files.
std::string FishMjcf(const std::map<std::string, std::string>& keys,
                     const std::vector<std::string>& morphology,
                     const std::vector<std::string>& gait) {
  fish::FishModelRequest request;
  fish::FishModelKeys().Read(keys, &request);
  request.set = morphology;
  request.gait = gait;
  request.meshes = false;
  return fish::WriteFishModel(request).text;
}

// `keys` are ornithopter::OrnithopterDesignKeys()'s: the text only.
std::string OrnithopterMjcf(const std::map<std::string, std::string>& keys) {
  ornithopter::OrnithopterModelRequest request;
  ornithopter::OrnithopterDesignKeys().Read(keys, &request.design);
  return ornithopter::WriteOrnithopterModel(request).text;
}

}  // namespace

void BindModels(nb::module_& m) {
  m.def("fish_mjcf", &FishMjcf, nb::arg("keys"), nb::arg("morphology"),
        nb::arg("gait"),
        "The MJCF text of `finwing model fish` (keys: request_keys('fish'), "
        "morphology and gait key=value tokens; primitive geoms).");
  m.def("ornithopter_mjcf", &OrnithopterMjcf, nb::arg("keys"),
        "The MJCF text of `finwing model ornithopter` (keys: "
        "request_keys('ornithopter') but out).");
}

}  // namespace finwing::python
