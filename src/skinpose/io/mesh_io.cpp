#include "skinpose/io/mesh_io.h"

#include <fmt/format.h>

#include "skinpose/io/assimp_io.h"
#include "skinpose/io/gltf_io.h"
#include "skinpose/io/obj_io.h"
#include "skinpose/io/off_io.h"
#include "skinpose/io/ply_io.h"
#include "skinpose/io/zero_ad_io.h"
#include "skinpose/mesh/validate.h"
#include "skinpose/util/error.h"
#include "skinpose/util/file_extension.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

bool is_readable_mesh_extension(const std::string& extension) {
  return extension == ".obj" || extension == ".ply" || extension == ".off" || extension == ".gltf" || extension == ".glb" || extension == ".pmd" ||
         is_assimp_extension(extension);
}

Mesh read_mesh(const std::filesystem::path& path) {
  const std::string extension = lowercase_extension(path);
  if (extension == ".obj") return read_obj(path);
  if (extension == ".ply") return read_ply(path);
  if (extension == ".off") return read_off(path);
  if (extension == ".gltf" || extension == ".glb") return read_gltf(path);
  if (extension == ".pmd") {
    require_readable_file(path);  // a missing file is that, not an unknown format
    if (is_zero_ad_pmd(path)) return read_pmd(path);
    // else MikuMikuDance's, which some builds of assimp read
  }
  if (is_assimp_extension(extension)) return read_with_assimp(path);
  throw IoError(fmt::format("{}: unknown mesh format '{}' (expected .obj, .ply, .off, .gltf, .glb, 0 A.D.'s .pmd or one of the {} formats of assimp, "
                            "such as .fbx, .dae, .x, .b3d, .iqm, .smd, .md5mesh)",
                            path.string(), extension, assimp_extensions().size()));
}

void write_mesh(const std::filesystem::path& path, const Mesh& mesh) {
  const std::string extension = lowercase_extension(path);
  if (extension != ".obj" && extension != ".ply" && extension != ".off" && extension != ".gltf" && extension != ".glb") {
    throw IoError(fmt::format("{}: cannot write format '{}' (expected .obj, .ply, .off, .gltf, .glb)", path.string(), extension));
  }
  validate_mesh(mesh, path.string());
  if (extension == ".obj") write_obj(path, mesh);
  else if (extension == ".ply") write_ply(path, mesh);
  else if (extension == ".off") write_off(path, mesh);
  else write_gltf(path, mesh);
}

}  // namespace skinpose
