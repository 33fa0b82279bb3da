// Meshes read with assimp (OBJ, STL, PLY, glTF/GLB, DAE, FBX, 3DS, ... all
// that assimp reads) and written with assimp to the files MuJoCo reads
// (OBJ without a material file, binary STL) and to PLY, GLB and DAE.
#pragma once

#include <string>

#include "assets/mesh.h"

namespace finwing::assets {

// Reads every triangle of every mesh in the file, node transforms applied,
// polygons triangulated, vertices at the same position merged, points and
// lines dropped; `scale` multiplies the coordinates (e.g. 0.001 for a file
// in millimetres). Checks it with CheckManifold. Throws MeshError.
Mesh ReadMesh(const std::string& path, double scale = 1.0);

// Writes `mesh` to `path` in the format its extension names: .obj, .stl
// (binary, as MuJoCo reads), .ply, .glb or .dae; whole or not at all.
// Throws MeshError for an unknown extension or a failed write.
void WriteMesh(const Mesh& mesh, const std::string& path);

// The extensions WriteMesh knows, for messages: ".obj, .stl, .ply, ...".
std::string WritableExtensions();

}  // namespace finwing::assets
