// finwing assets: meshes for bodies, fins and wings.
//   assets measure FILE [--json]       foil geometry of a mesh
//   assets convert IN OUT              any assimp mesh -> .obj/.stl/...
//   assets foil --chord C --span B --out FILE [--naca 0012 ...]
//   assets fish --length L --thickness T --out FILE [...]
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "assets/actions.h"
#include "assets/mesh_io.h"

namespace finwing::cli {
namespace {

void AddMeasure(CLI::App& cmd) {
  auto* measure = cmd.add_subcommand(
      "measure",
      "Planform area, span, chords and quarter-chord line of a "
      "fin or wing mesh (x chord, leading edge at +x; z span)");
  struct MeasureArgs {
    std::string file, chord_axis = "x", span_axis = "z";
    double scale = 1;
    bool json = false;
  };
  auto m = std::make_shared<MeasureArgs>();
  measure->add_option("file", m->file, "mesh file (any format assimp reads)")
      ->required()
      ->check(CLI::ExistingFile);
  measure->add_flag("--json", m->json, "print JSON");
  measure->add_option("--chord-axis", m->chord_axis, "x, y or z")
      ->check(CLI::IsMember({"x", "y", "z"}))
      ->capture_default_str();
  measure->add_option("--span-axis", m->span_axis, "x, y or z")
      ->check(CLI::IsMember({"x", "y", "z"}))
      ->capture_default_str();
  measure
      ->add_option("--scale", m->scale,
                   "metres per file unit, > 0 (0.001 for millimetres)")
      ->check(CLI::PositiveNumber);
  measure->callback([m] {
    assets::MeasureOptions options;
    options.chord_axis = m->chord_axis[0] - 'x';
    options.span_axis = m->span_axis[0] - 'x';
    std::cout << assets::MeasureMeshFile(m->file, options, m->scale, m->json);
  });
}

void AddConvert(CLI::App& cmd, const std::string& formats) {
  auto* convert = cmd.add_subcommand(
      "convert", "Read any mesh assimp reads, write " + formats +
                     " (MuJoCo reads .obj and .stl)");
  struct ConvertArgs {
    std::string in, out;
    double scale = 1;
  };
  auto c = std::make_shared<ConvertArgs>();
  convert->add_option("in", c->in, "input mesh")
      ->required()
      ->check(CLI::ExistingFile);
  convert->add_option("out", c->out, "output mesh: " + formats)->required();
  convert
      ->add_option("--scale", c->scale,
                   "metres per input unit, > 0 (0.001 for millimetres)")
      ->check(CLI::PositiveNumber);
  convert->callback(
      [c] { std::cout << assets::ConvertMeshFile(c->in, c->out, c->scale); });
}

void AddFoil(CLI::App& cmd, const std::string& formats) {
  auto* foil = cmd.add_subcommand(
      "foil",
      "A fin or wing: NACA four-digit section, leading edge at x = 0, "
      "trailing edge at x = -chord, span along z centred on 0");
  struct FoilArgs {
    double chord = 0, span = 0;
    assets::FoilOptions options;
    std::string out;
  };
  auto f = std::make_shared<FoilArgs>();
  foil->add_option("--chord", f->chord, "root chord [m], > 0")
      ->required()
      ->check(CLI::PositiveNumber);
  foil->add_option("--span", f->span, "span [m], > 0")
      ->required()
      ->check(CLI::PositiveNumber);
  foil->add_option("--naca", f->options.naca, "four digits MPXX")
      ->capture_default_str();
  foil->add_option("--taper", f->options.taper,
                   "tip chord / root chord, (0, 1]")
      ->capture_default_str();
  foil->add_option("--sweep", f->options.sweep_deg,
                   "quarter-chord sweep back [deg], [0, 80)")
      ->capture_default_str();
  foil->add_flag("--elliptic", f->options.elliptic, "elliptic planform");
  foil->add_option("--chord-points", f->options.chord_points,
                   "section points per surface, >= 5")
      ->capture_default_str();
  foil->add_option("--out", f->out, "mesh file: " + formats)->required();
  foil->callback([f] {
    std::cout << assets::WriteFoilMesh(f->chord, f->span, f->options, f->out);
  });
}

void AddFish(CLI::App& cmd, const std::string& formats) {
  auto* fish =
      cmd.add_subcommand("fish",
                         "A streamlined fish body: nose at the origin, tail at "
                         "x = -length, width along y, depth along z");
  struct FishArgs {
    double length = 0, thickness = 0;
    assets::FishBodyOptions options;
    std::string out;
  };
  auto b = std::make_shared<FishArgs>();
  fish->add_option("--length", b->length, "body length [m], > 0")
      ->required()
      ->check(CLI::PositiveNumber);
  fish->add_option("--thickness", b->thickness, "max width / length, (0, 1]")
      ->required();
  fish->add_option("--depth-ratio", b->options.depth_ratio,
                   "max depth / max width, (0, 10]")
      ->capture_default_str();
  fish->add_option("--rings", b->options.rings, "cross-sections, >= 3")
      ->capture_default_str();
  fish->add_option("--segments", b->options.segments,
                   "points per cross-section, >= 6")
      ->capture_default_str();
  fish->add_option("--out", b->out, "mesh file: " + formats)->required();
  fish->callback([b] {
    std::cout << assets::WriteFishBodyMesh(b->length, b->thickness, b->options,
                                           b->out);
  });
}

}  // namespace

void AddAssetsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "assets",
      "Meshes: measure foil geometry, convert, generate fins, "
      "wings and fish bodies");
  cmd->require_subcommand(1);
  const std::string formats = assets::WritableExtensions();
  AddMeasure(*cmd);
  AddConvert(*cmd, formats);
  AddFoil(*cmd, formats);
  AddFish(*cmd, formats);
}

}  // namespace finwing::cli
