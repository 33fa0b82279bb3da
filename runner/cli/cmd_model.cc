// finwing model fish: write the MJCF model of a multi-link fish from a
// morphology (preset, TOML file, key=value overrides).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "assets/generate.h"
#include "assets/mesh_io.h"
#include "assets/output_file.h"
#include "models/generator/fish_generator.h"
#include "plugins/host/simulation.h"
#include "runner/cli/commands.h"

namespace finwing::cli {
namespace {

struct FishOptions {
  std::string preset = "text";
  std::string morphology_file;
  std::vector<std::string> set;
  std::vector<std::string> gait;
  bool no_added_mass = false;
  bool no_downwash = false;
  std::string name;
  double timestep = 1e-3;
  std::string integrator = "RK4";
  bool no_meshes = false;
  std::string out;
};

// Visual meshes next to the model (meshes/NAME_body.obj, NAME_fin.obj): a
// streamlined body and a swept, tapered NACA 0012 caudal fin. Only the look
// changes; the physics is the morphology's. Until Keep(), the destructor
// removes the meshes and the folder it made, so a model that fails to load
// leaves nothing behind.
class FishMeshes {
 public:
  FishMeshes(const fish::Morphology& m, const std::string& name,
             const std::string& model_path, fish::FishModelOptions* o)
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

void RunFish(const FishOptions& o) {
  auto preset = fish::Preset(o.preset);
  if (!preset) {
    throw ConfigError(
        "--preset: expected text, appendix, carangiform or "
        "anguilliform, got '" +
        o.preset + "'");
  }
  fish::Morphology m = o.morphology_file.empty()
                           ? *preset
                           : fish::LoadMorphologyFile(o.morphology_file);
  auto overrides = ParsePairs(o.set, "--set");
  if (o.no_added_mass) overrides["added_mass"] = "false";
  if (o.no_downwash) overrides["downwash"] = "false";
  if (!overrides.empty()) m = fish::WithOverrides(m, overrides, "--set");
  fish::FishModelOptions options;
  options.name = o.name.empty() ? o.preset : o.name;
  options.timestep = o.timestep;
  options.integrator =
      o.integrator == "euler" || o.integrator == "Euler" ? "Euler" : "RK4";
  if (!o.gait.empty()) {
    std::string gait;
    for (const auto& [k, v] : ParsePairs(o.gait, "--gait")) {
      gait += (gait.empty() ? "" : " ") + k + "=" + v;
    }
    options.gait = gait;
  }
  options.comment = "finwing model fish --preset " + o.preset +
                    (o.morphology_file.empty() ? "" : " --morphology ...");
  for (const auto& s : o.set) options.comment += " --set " + s;
  if (o.no_added_mass) options.comment += " --no-added-mass";
  if (o.no_downwash) options.comment += " --no-downwash";
  // The model must load, plugins too, before anything is written; the
  // meshes change only its look.
  Simulation::FromXml(fish::FishMjcf(m, options),
                      o.out.empty() || o.out == "-" ? "<generated>" : o.out);
  if (o.out.empty() || o.out == "-") {
    std::cout << fish::FishMjcf(m, options);
    return;
  }
  assets::OutputFile file(
      o.out);  // an unwritable --out fails before the meshes
  std::unique_ptr<FishMeshes> meshes;
  if (!o.no_meshes) {
    meshes = std::make_unique<FishMeshes>(m, options.name, o.out, &options);
  }
  file.stream() << fish::FishMjcf(m, options);
  file.stream().flush();
  Simulation::Load(file.temp_path());  // meshes resolve next to the file
  file.Commit();
  if (meshes) meshes->Keep();
  std::cerr << "wrote " << o.out << " (L = " << m.links << ", l0 = " << m.l0
            << " m, added mass " << (m.added_mass ? "on" : "off")
            << ", downwash " << (m.downwash ? "on" : "off") << ")\n";
}

}  // namespace

void AddModelCommand(CLI::App& app) {
  auto* model = app.add_subcommand("model", "Write MJCF models");
  model->require_subcommand(1);
  auto* fish = model->add_subcommand(
      "fish", "A multi-link fish (Sec. 3.2) from a morphology (Fig. 3.14)");
  auto o = std::make_shared<FishOptions>();
  fish->add_option("--preset", o->preset,
                   "text (Sec. 3.3, default) | appendix (App. D.2) | "
                   "carangiform (L=2) | anguilliform (L=4)");
  fish->add_option("--morphology", o->morphology_file,
                   "TOML morphology file (keys of docs/models.md)");
  fish->add_option("--set", o->set,
                   "Morphology overrides key=value (e.g. beta_f=0.3,0.3)")
      ->expected(1, -1);
  fish->add_option("--gait", o->gait, "Default gait of the model, key=value")
      ->expected(1, -1);
  fish->add_flag("--no-added-mass", o->no_added_mass,
                 "AM switch off (App. D.1)");
  fish->add_flag("--no-downwash", o->no_downwash, "DW switch off (App. D.1)");
  fish->add_option("--name", o->name, "Model name");
  fish->add_option("--timestep", o->timestep, "Time step [s]")
      ->check(CLI::PositiveNumber);
  fish->add_option("--integrator", o->integrator, "RK4 (default) | Euler");
  fish->add_flag("--no-meshes", o->no_meshes,
                 "Primitive geoms instead of generated meshes/NAME_*.obj");
  fish->add_option("--out", o->out, "Output file (default stdout)");
  fish->callback([o] { RunFish(*o); });
  AddOrnithopterModelCommand(*model);
}

}  // namespace finwing::cli
