// Fuzzes the mesh measurer (assets::MeasureFoil, `finwing assets measure`)
// and the mesh checks it relies on. The input is read as an OBJ file by
// assimp (assets::ReadMesh, as the command does), and its bytes also as a
// mesh directly: a vertex count, then float coordinates and vertex indices.
// An accepted mesh gives finite, non-negative geometry with
// mean chord = S / b and AR = b^2 / S; a rejected one is a MeshError naming
// the file.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "assets/measure.h"
#include "assets/mesh.h"
#include "assets/mesh_io.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using finwing::fuzz::AsText;
using finwing::fuzz::Require;
using finwing::fuzz::StartsWith;
namespace assets = finwing::assets;

const std::string& InputPath() {
  static const std::string path =
      (std::filesystem::temp_directory_path() /
       ("finwing_fuzz_mesh_" + std::to_string(getpid()) + ".obj"))
          .string();
  return path;
}

bool Near(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

void Measure(const assets::Mesh& mesh, const std::string& where, int stations,
             int chord_axis, int span_axis) {
  assets::MeasureOptions options;
  options.stations = stations;
  options.chord_axis = chord_axis;
  options.span_axis = span_axis;
  try {
    assets::CheckManifold(mesh, where);
    const assets::FoilGeometry g = assets::MeasureFoil(mesh, options, where);
    for (double v : {g.area, g.span, g.mean_chord, g.mac, g.max_chord,
                     g.thickness, g.aspect_ratio}) {
      Require(std::isfinite(v) && v >= 0);
    }
    Require(g.quarter_chord.allFinite());
    if (g.area > 0 && g.span > 0) {
      Require(Near(g.mean_chord, g.area / g.span));
      Require(Near(g.aspect_ratio, g.span * g.span / g.area));
    }
  } catch (const assets::MeshError& e) {
    Require(StartsWith(e.what(), where));
  }
}

// The bytes as a mesh: byte 0 the vertex count (1..32), then 3 floats per
// vertex, then triangles of three index bytes (taken modulo count + 1, so
// that a missing vertex can be named too).
assets::Mesh FromBytes(const uint8_t* data, size_t size) {
  assets::Mesh mesh;
  if (size == 0) return mesh;
  const int n = 1 + data[0] % 32;
  size_t at = 1;
  for (int i = 0; i < n && at + 12 <= size; ++i, at += 12) {
    float xyz[3];
    std::memcpy(xyz, data + at, sizeof xyz);
    if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) ||
        !std::isfinite(xyz[2])) {
      xyz[0] = xyz[1] = xyz[2] = 0;
    }
    mesh.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  const int count = static_cast<int>(mesh.vertices.size());
  for (; at + 3 <= size; at += 3) {
    mesh.faces.emplace_back(data[at] % (count + 1), data[at + 1] % (count + 1),
                            data[at + 2] % (count + 1));
  }
  return mesh;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 8 * 1024) return -1;
  const int stations = size > 0 ? 2 + data[0] % 50 : 200;
  Measure(FromBytes(data, size), "fuzz mesh", stations, 0, 2);
  const std::string& path = InputPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << AsText(data, size);
  }
  try {
    const assets::Mesh mesh = assets::ReadMesh(path);
    Measure(mesh, path, stations, size > 1 ? data[1] % 3 : 0,
            size > 2 ? data[2] % 3 : 2);
  } catch (const assets::MeshError& e) {
    Require(StartsWith(e.what(), path));
  }
  return 0;
}
