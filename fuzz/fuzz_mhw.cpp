// libFuzzer target: MakeHuman's skin weights file (.mhw, JSON), read against the seed skeleton.
#include <string>

#include "fuzz_input.h"
#include "makehuman_rig_seeds.h"
#include "skinpose/body/makehuman_rig_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const skinpose::MakeHumanSkeleton skeleton = [] {
    const auto path = skinpose::fuzz::write_input(reinterpret_cast<const std::uint8_t*>(skinpose::fuzz::kRigSeedSkeleton),
                                                  std::char_traits<char>::length(skinpose::fuzz::kRigSeedSkeleton), "seed.mhskel");
    return skinpose::read_makehuman_skeleton(path, skinpose::fuzz::kRigSeedVertexCount);
  }();
  return skinpose::fuzz::read_input(data, size, "input.mhw", [](const std::filesystem::path& path) {
    (void)skinpose::read_makehuman_weights(path, skeleton, skinpose::fuzz::kRigSeedVertexCount);
  });
}
