#include "assets/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <memory>

#include "assets/output_file.h"

namespace finwing::assets {
namespace {

struct Format {
  const char* extension;
  const char* assimp_id;
};

// assimp's exporter ids; "objnomtl" keeps OBJ to one file, "stlb" is the
// binary STL MuJoCo reads.
constexpr Format kFormats[] = {
    {".obj", "objnomtl"}, {".stl", "stlb"},    {".ply", "plyb"},
    {".glb", "glb2"},     {".dae", "collada"},
};

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string Extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    return "";
  }
  return Lower(path.substr(dot));
}

void Collect(const aiScene* scene, double scale, Mesh& out) {
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[i];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      out.vertices.emplace_back(scale * p.x, scale * p.y, scale * p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.faces.emplace_back(base + static_cast<int>(face.mIndices[0]),
                             base + static_cast<int>(face.mIndices[1]),
                             base + static_cast<int>(face.mIndices[2]));
    }
  }
}

}  // namespace

std::string WritableExtensions() {
  std::string out;
  for (const Format& f : kFormats) {
    out += (out.empty() ? "" : ", ") + std::string(f.extension);
  }
  return out;
}

Mesh ReadMesh(const std::string& path, double scale) {
  Assimp::Importer importer;
  // Normals, texture coordinates and colours would keep vertices at one
  // position apart; only the geometry matters here.
  importer.SetPropertyInteger(
      AI_CONFIG_PP_RVC_FLAGS,
      aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
          aiComponent_COLORS | aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS |
          aiComponent_ANIMATIONS | aiComponent_TEXTURES | aiComponent_LIGHTS |
          aiComponent_CAMERAS | aiComponent_MATERIALS);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_RemoveComponent | aiProcess_Triangulate |
                aiProcess_PreTransformVertices | aiProcess_SortByPType |
                aiProcess_JoinIdenticalVertices);
  if (!scene) {
    // Dropping points and lines can leave no mesh, which assimp reports as
    // orphaned meshes; a file that reads without the post-processing is a
    // mesh file without faces, and is named so.
    const std::string error = importer.GetErrorString();
    Assimp::Importer raw;
    if (raw.ReadFile(path, 0)) {
      throw MeshError(path +
                      ": the mesh has no triangles (vertices, points "
                      "or lines only)");
    }
    throw MeshError(path + ": cannot read the mesh (" + error + ")");
  }
  Mesh mesh;
  Collect(scene, scale, mesh);
  CheckManifold(mesh, path);
  return mesh;
}

void WriteMesh(const Mesh& mesh, const std::string& path) {
  const std::string ext = Extension(path);
  const Format* format = nullptr;
  for (const Format& f : kFormats) {
    if (ext == f.extension) format = &f;
  }
  if (!format) {
    throw MeshError(path + ": cannot write '" + ext + "' meshes; use one of " +
                    WritableExtensions() + " (MuJoCo reads .obj and .stl)");
  }
  CheckManifold(mesh, path);
  // A one-mesh scene with the default material; aiScene frees what it owns
  // with delete[], so everything is allocated with new.
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode();
  scene->mRootNode->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene->mNumMeshes = 1;
  scene->mMeshes = new aiMesh* [1] { new aiMesh() };
  aiMesh* out = scene->mMeshes[0];
  out->mMaterialIndex = 0;
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  out->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
  out->mVertices = new aiVector3D[out->mNumVertices];
  for (unsigned i = 0; i < out->mNumVertices; ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    out->mVertices[i] =
        aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()),
                   static_cast<ai_real>(v.z()));
  }
  out->mNumFaces = static_cast<unsigned>(mesh.faces.size());
  out->mFaces = new aiFace[out->mNumFaces];
  for (unsigned i = 0; i < out->mNumFaces; ++i) {
    aiFace& face = out->mFaces[i];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k) {
      face.mIndices[k] = static_cast<unsigned>(mesh.faces[i][k]);
    }
  }
  OutputFile file(path, "mesh");
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), format->assimp_id, file.temp_path()) !=
      aiReturn_SUCCESS) {
    throw MeshError(path + ": assimp could not write it (" +
                    exporter.GetErrorString() + ")");
  }
  file.Commit();
}

}  // namespace finwing::assets
