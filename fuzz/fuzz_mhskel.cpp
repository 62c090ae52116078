// libFuzzer target: MakeHuman's skeleton file (.mhskel, JSON).
#include "fuzz_input.h"
#include "makehuman_rig_seeds.h"
#include "skinpose/body/makehuman_rig_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return skinpose::fuzz::read_input(data, size, "input.mhskel", [](const std::filesystem::path& path) {
    (void)skinpose::read_makehuman_skeleton(path, skinpose::fuzz::kRigSeedVertexCount);
  });
}
