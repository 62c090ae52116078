#include "skinpose/io/assimp_io.h"

#include <algorithm>
#include <cctype>

#include <assimp/Importer.hpp>

#include "skinpose/io/assimp_scene.h"
#include "skinpose/io/mesh_bytes.h"
#include "skinpose/mesh/validate.h"

namespace skinpose {

const std::set<std::string>& assimp_extensions() {
  static const std::set<std::string> extensions = [] {
    std::string list;  // "*.3ds;*.3mf;…", asked of the installed assimp
    Assimp::Importer().GetExtensionList(list);
    std::set<std::string> out;
    for (std::size_t start = 0; start < list.size();) {
      std::size_t end = list.find(';', start);
      if (end == std::string::npos) end = list.size();
      std::string pattern = list.substr(start, end - start);
      start = end + 1;
      if (pattern.rfind("*.", 0) != 0) continue;
      std::string extension = pattern.substr(1);
      std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      // Our own readers keep these (strict errors, vertex order, glTF scenes).
      for (const char* own : {".obj", ".ply", ".off", ".gltf", ".glb"}) {
        if (extension == own) extension.clear();
      }
      if (!extension.empty()) out.insert(extension);
    }
    return out;
  }();
  return extensions;
}

bool is_assimp_extension(std::string_view extension) { return assimp_extensions().contains(std::string(extension)); }

Mesh read_with_assimp(const std::filesystem::path& path) {
  Mesh mesh;
  read_assimp_isolated(
      path, [](const AssimpScene& scene, ByteWriter& out) { put_mesh(out, assimp_scene_mesh(scene)); }, [&](ByteReader& in) { mesh = get_mesh(in); });
  validate_mesh(mesh, path.string());
  return mesh;
}

}  // namespace skinpose
