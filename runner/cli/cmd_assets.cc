// finwing assets: meshes for bodies, fins and wings.
//   assets measure FILE [--json]       foil geometry of a mesh
//   assets convert IN OUT              any assimp mesh -> .obj/.stl/...
//   assets foil --chord C --span B --out FILE [--naca 0012 ...]
//   assets fish --length L --thickness T --out FILE [...]
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "assets/generate.h"
#include "assets/measure.h"
#include "assets/mesh_io.h"
#include "runner/cli/commands.h"

namespace finwing::cli {
namespace {

int Axis(const std::string& name) { return name[0] - 'x'; }

nlohmann::json Vector(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

void Measure(const std::string& file, const assets::MeasureOptions& options,
             double scale, bool json) {
  const assets::Mesh mesh = assets::ReadMesh(file, scale);
  const assets::FoilGeometry g = assets::MeasureFoil(mesh, options, file);
  if (json) {
    nlohmann::json j;
    j["file"] = file;
    j["units"] = "m, m^2";
    j["area"] = g.area;
    j["span"] = g.span;
    j["mean_chord"] = g.mean_chord;
    j["mac"] = g.mac;
    j["max_chord"] = g.max_chord;
    j["thickness"] = g.thickness;
    j["thickness_ratio"] = g.thickness_ratio;
    j["aspect_ratio"] = g.aspect_ratio;
    j["closed"] = g.closed;
    j["vertices"] = g.vertices;
    j["triangles"] = g.triangles;
    j["quarter_chord"] = Vector(g.quarter_chord);
    nlohmann::json line = nlohmann::json::array();
    for (const Eigen::Vector3d& p : g.quarter_chord_line)
      line.push_back(Vector(p));
    j["quarter_chord_line"] = line;
    std::cout << j.dump(2) << "\n";
    return;
  }
  const Eigen::Vector3d& root = g.quarter_chord_line.front();
  const Eigen::Vector3d& tip = g.quarter_chord_line.back();
  std::printf(
      "%s: %d vertices, %d triangles, %s\n"
      "  planform area   %.6g m^2\n"
      "  span            %.6g m\n"
      "  mean chord      %.6g m (area / span)\n"
      "  MAC             %.6g m (mean aerodynamic chord)\n"
      "  max chord       %.6g m\n"
      "  thickness       %.6g m (%.4g of the max chord)\n"
      "  aspect ratio    %.6g\n"
      "  quarter chord   (%.6g, %.6g, %.6g) m, chord-weighted mean\n"
      "  quarter-chord line from (%.6g, %.6g, %.6g) to (%.6g, %.6g, %.6g) m\n"
      "  foil plugin:    chord=%.6g span=%.6g, site at the quarter chord\n",
      file.c_str(), g.vertices, g.triangles,
      g.closed ? "closed (solid)" : "open (sheet)", g.area, g.span,
      g.mean_chord, g.mac, g.max_chord, g.thickness, g.thickness_ratio,
      g.aspect_ratio, g.quarter_chord.x(), g.quarter_chord.y(),
      g.quarter_chord.z(), root.x(), root.y(), root.z(), tip.x(), tip.y(),
      tip.z(), g.mean_chord, g.span);
}

void Wrote(const std::string& path, const assets::Mesh& mesh) {
  std::printf(
      "%s: %zu vertices, %zu triangles, area %.6g m^2, volume %.6g "
      "m^3\n",
      path.c_str(), mesh.vertices.size(), mesh.faces.size(),
      assets::SurfaceArea(mesh), assets::SignedVolume(mesh));
}

}  // namespace

void AddAssetsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "assets",
      "Meshes: measure foil geometry, convert, generate fins, "
      "wings and fish bodies");
  cmd->require_subcommand(1);
  const std::string formats = assets::WritableExtensions();

  auto* measure = cmd->add_subcommand(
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
    options.chord_axis = Axis(m->chord_axis);
    options.span_axis = Axis(m->span_axis);
    Measure(m->file, options, m->scale, m->json);
  });

  auto* convert = cmd->add_subcommand(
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
  convert->callback([c] {
    const assets::Mesh mesh = assets::ReadMesh(c->in, c->scale);
    assets::WriteMesh(mesh, c->out);
    Wrote(c->out, mesh);
  });

  auto* foil = cmd->add_subcommand(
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
    const assets::Mesh mesh = assets::FoilMesh(f->chord, f->span, f->options);
    assets::WriteMesh(mesh, f->out);
    Wrote(f->out, mesh);
  });

  auto* fish = cmd->add_subcommand(
      "fish",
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
    const assets::Mesh mesh =
        assets::FishBodyMesh(b->length, b->thickness, b->options);
    assets::WriteMesh(mesh, b->out);
    Wrote(b->out, mesh);
  });
}

}  // namespace finwing::cli
