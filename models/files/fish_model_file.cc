#include "models/files/fish_model_file.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "assets/generate.h"
#include "assets/mesh_io.h"
#include "assets/output_file.h"
#include "models/generator/fish_generator.h"
#include "models/generator/morphology.h"
#include "plugins/config/config.h"
#include "plugins/host/simulation.h"

namespace finwing::fish {
namespace {

// The visual meshes next to the model. Until Keep(), the destructor removes
// the meshes and the folder it made, so a model that fails to load leaves
// nothing behind.
class FishMeshes {
 public:
  FishMeshes(const Morphology& m, const std::string& name,
             const std::string& model_path, FishModelOptions* o)
      : folder_(MeshFolder(model_path)) {
    namespace fs = std::filesystem;
    const fs::path base = fs::path(model_path).parent_path();
    const std::string body = "meshes/" + name + "_body.obj";
    const std::string fin = "meshes/" + name + "_fin.obj";
    Write(assets::FishBodyMesh(m.body_length(), 0.22), (base / body).string());
    const double chord = m.fin_length(m.links - 1);
    assets::FoilOptions foil;
    foil.taper = 0.5;
    foil.sweep_deg = 30;
    Write(assets::FoilMesh(chord, std::min(m.span.back(), 0.3 * m.l0), foil),
          (base / fin).string());
    o->body_mesh = body;
    o->fin_mesh = fin;
  }
  ~FishMeshes() {
    if (keep_) return;
    for (const auto& path : written_) std::remove(path.c_str());
  }
  FishMeshes(const FishMeshes&) = delete;
  FishMeshes& operator=(const FishMeshes&) = delete;

  void Keep() {
    keep_ = true;
    folder_.Keep();
  }

 private:
  static std::string MeshFolder(const std::string& model_path) {
    return (std::filesystem::path(model_path).parent_path() / "meshes")
        .string();
  }
  void Write(const assets::Mesh& mesh, const std::string& path) {
    assets::WriteMesh(mesh, path);
    written_.push_back(path);
  }

  assets::OutputFolder folder_;  // declared first: removed after the files
  std::vector<std::string> written_;
  bool keep_ = false;
};

Morphology RequestedMorphology(const FishModelRequest& r) {
  Morphology m = r.morphology_file.empty()
                     ? PresetNamed(r.preset, "fish: key 'preset'")
                     : LoadMorphologyFile(r.morphology_file);
  auto overrides = ParsePairs(r.set, "fish");
  if (!r.added_mass) overrides["added_mass"] = "false";
  if (!r.downwash) overrides["downwash"] = "false";
  if (!overrides.empty()) m = WithOverrides(m, overrides, "fish");
  return m;
}

// The generator's options, with the command that made the model as the
// file's comment.
FishModelOptions RequestedOptions(const FishModelRequest& r) {
  FishModelOptions options;
  options.name = r.name.empty() ? r.preset : r.name;
  options.timestep = r.timestep;
  options.foil_sensors = r.foil_sensors;
  options.integrator = r.integrator;
  if (!r.gait.empty()) {
    std::string gait;
    for (const auto& [k, v] : ParsePairs(r.gait, "fish gait")) {
      gait += (gait.empty() ? "" : " ") + k + "=" + v;
    }
    options.gait = gait;
  }
  options.comment = "finwing model fish --preset " + r.preset +
                    (r.morphology_file.empty() ? "" : " --morphology ...");
  for (const auto& s : r.set) options.comment += " --set " + s;
  if (!r.added_mass) options.comment += " --no-added-mass";
  if (!r.downwash) options.comment += " --no-downwash";
  if (!r.foil_sensors) options.comment += " --no-foil-sensors";
  return options;
}

std::string Report(const std::string& out, const Morphology& m) {
  std::ostringstream text;
  text << "wrote " << out << " (L = " << m.links << ", l0 = " << m.l0
       << " m, added mass " << (m.added_mass ? "on" : "off") << ", downwash "
       << (m.downwash ? "on" : "off") << ")\n";
  return text.str();
}

}  // namespace

const RequestKeys<FishModelRequest>& FishModelKeys() {
  using R = FishModelRequest;
  static const RequestKeys<R> keys = [] {
    std::vector<std::string> integrators;
    for (const auto& [name, integrator] : IntegratorNames()) {
      integrators.push_back(name);
    }
    RequestKeys<R> k("fish");
    k.Choice(
         "preset", [](R& r) -> std::string& { return r.preset; }, PresetNames(),
         "Morphology preset (docs/models.md); the default name")
        .Text(
            "morphology",
            [](R& r) -> std::string& { return r.morphology_file; },
            "TOML morphology file instead of the preset (docs/models.md)")
        .Flag(
            "added_mass", [](R& r) -> bool& { return r.added_mass; },
            "The AM switch (App. D.1)")
        .Flag(
            "downwash", [](R& r) -> bool& { return r.downwash; },
            "The DW switch (App. D.1)")
        .Flag(
            "foil_sensors", [](R& r) -> bool& { return r.foil_sensors; },
            "A finwing.foil_sensor per foil (docs/plugins.md)")
        .Text(
            "name", [](R& r) -> std::string& { return r.name; },
            "Model name; none: the preset's")
        .Number(
            "timestep", [](R& r) -> double& { return r.timestep; }, "s",
            {0, 1, true, false}, "The model's <option timestep>")
        .Choice(
            "integrator", [](R& r) -> std::string& { return r.integrator; },
            integrators, "The model's <option integrator>")
        .Flag(
            "meshes", [](R& r) -> bool& { return r.meshes; },
            "Generated visual meshes in meshes/ beside the file (primitive "
            "geoms without)")
        .Text(
            "out", [](R& r) -> std::string& { return r.out; },
            "Output file; none or '-': stdout");
    return k;
  }();
  return keys;
}

mjcf::WrittenModel WriteFishModel(const FishModelRequest& request) {
  FishModelKeys().Check(request);
  const Morphology m = RequestedMorphology(request);
  FishModelOptions options = RequestedOptions(request);
  const bool to_stdout = request.out.empty() || request.out == "-";
  // The model must load, plugins too, before anything is written; the
  // meshes change only its look.
  const std::string xml = FishMjcf(m, options);
  Simulation::FromXml(xml, to_stdout ? "<generated>" : request.out);
  if (to_stdout) return {xml, ""};
  // An unwritable --out fails before the meshes.
  assets::OutputFile file(request.out);
  std::unique_ptr<FishMeshes> meshes;
  if (request.meshes) {
    meshes =
        std::make_unique<FishMeshes>(m, options.name, request.out, &options);
  }
  file.stream() << FishMjcf(m, options);
  file.Flush();
  Simulation::Load(file.temp_path());  // meshes resolve next to the file
  file.Commit();
  if (meshes) meshes->Keep();
  return {"", Report(request.out, m)};
}

}  // namespace finwing::fish
