#include "assets/actions.h"

#include <nlohmann/json.hpp>

#include <cstdarg>
#include <cstdio>
#include <string>

#include "assets/mesh_io.h"

namespace finwing::assets {
namespace {

nlohmann::json Vector(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

std::string GeometryJson(const std::string& file, const FoilGeometry& g) {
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
  for (const Eigen::Vector3d& p : g.quarter_chord_line) {
    line.push_back(Vector(p));
  }
  j["quarter_chord_line"] = line;
  return j.dump(2) + "\n";
}

// printf's text of `format` with the arguments, whatever its length.
__attribute__((format(printf, 1, 2))) std::string Printf(const char* format,
                                                         ...) {
  std::va_list args, copy;
  va_start(args, format);
  va_copy(copy, args);
  std::string text(std::vsnprintf(nullptr, 0, format, copy), '\0');
  va_end(copy);
  std::vsnprintf(text.data(), text.size() + 1, format, args);
  va_end(args);
  return text;
}

std::string GeometryText(const std::string& file, const FoilGeometry& g) {
  const Eigen::Vector3d& root = g.quarter_chord_line.front();
  const Eigen::Vector3d& tip = g.quarter_chord_line.back();
  return Printf(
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

std::string Write(const Mesh& mesh, const std::string& path) {
  WriteMesh(mesh, path);
  return Printf(
      "%s: %zu vertices, %zu triangles, area %.6g m^2, volume %.6g m^3\n",
      path.c_str(), mesh.vertices.size(), mesh.faces.size(), SurfaceArea(mesh),
      SignedVolume(mesh));
}

}  // namespace

std::string MeasureMeshFile(const std::string& file,
                            const MeasureOptions& options, double scale,
                            bool json) {
  const FoilGeometry g = MeasureFoil(ReadMesh(file, scale), options, file);
  return json ? GeometryJson(file, g) : GeometryText(file, g);
}

std::string ConvertMeshFile(const std::string& in, const std::string& out,
                            double scale) {
  return Write(ReadMesh(in, scale), out);
}

std::string WriteFoilMesh(double chord, double span, const FoilOptions& options,
                          const std::string& out) {
  return Write(FoilMesh(chord, span, options), out);
}

std::string WriteFishBodyMesh(double length, double thickness,
                              const FishBodyOptions& options,
                              const std::string& out) {
  return Write(FishBodyMesh(length, thickness, options), out);
}

}  // namespace finwing::assets
