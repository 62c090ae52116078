// libFuzzer target: the GLB reader (tinygltf and ours: skins, placement) and animation playback.
#include "fuzz_input.h"
#include "skinpose/io/gltf_animation.h"
#include "skinpose/io/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return skinpose::fuzz::read_input(data, size, "input.glb", [](const std::filesystem::path& path) { (void)skinpose::read_mesh(path);
    (void)skinpose::sample_gltf_animation(path, 30.0, 0, 64); });
}
