#include "skinpose/io/animation.h"

#include <fmt/format.h>

#include "skinpose/io/assimp_animation.h"
#include "skinpose/io/assimp_io.h"
#include "skinpose/io/gltf_animation.h"
#include "skinpose/io/zero_ad_io.h"
#include "skinpose/util/error.h"
#include "skinpose/util/file_extension.h"

namespace skinpose {

bool is_animation_extension(const std::string& extension) {
  return extension == ".glb" || extension == ".gltf" || extension == ".pmd" || is_assimp_extension(extension);
}

AnimationFrames sample_animation(const std::filesystem::path& path, double frames_per_second, int animation, int max_frames) {
  const std::string extension = lowercase_extension(path);
  if (extension == ".glb" || extension == ".gltf") return sample_gltf_animation(path, frames_per_second, animation, max_frames);
  if (extension == ".pmd" && is_zero_ad_pmd(path)) return sample_pmd_animation(path, frames_per_second, animation, max_frames);
  if (is_assimp_extension(extension)) return sample_assimp_animation(path, frames_per_second, animation, max_frames);
  throw InvalidInputError(fmt::format("{}: a '{}' file holds no animation (glTF, FBX, Collada, X, B3D, … do)", path.string(), extension));
}

}  // namespace skinpose
