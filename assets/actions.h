// `finwing assets` as library calls: each measures, converts or makes a
// mesh, writes the file asked for and returns the text the command prints.
#pragma once

#include <string>

#include "assets/generate.h"
#include "assets/measure.h"

namespace finwing::assets {

// The foil geometry of the mesh in `file` (coordinates times `scale`): a
// report for people, or with `json` a JSON object. Throws MeshError.
std::string MeasureMeshFile(const std::string& file,
                            const MeasureOptions& options, double scale,
                            bool json);

// The lines the writers below return: "PATH: N vertices, M triangles,
// area A m^2, volume V m^3".

// Reads `in` (coordinates times `scale`) and writes it to `out` in the
// format its extension names (WriteMesh). Throws MeshError.
std::string ConvertMeshFile(const std::string& in, const std::string& out,
                            double scale);
// Writes FoilMesh(chord, span, options) to `out`. Throws MeshError.
std::string WriteFoilMesh(double chord, double span, const FoilOptions& options,
                          const std::string& out);
// Writes FishBodyMesh(length, thickness, options) to `out`. Throws
// MeshError.
std::string WriteFishBodyMesh(double length, double thickness,
                              const FishBodyOptions& options,
                              const std::string& out);

}  // namespace finwing::assets
