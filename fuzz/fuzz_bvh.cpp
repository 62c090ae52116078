// libFuzzer target: the BVH reader.
#include "fuzz_input.h"
#include "skinpose/body/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return skinpose::fuzz::read_input(data, size, "input.bvh", [](const std::filesystem::path& path) { (void)skinpose::read_bvh(path, 1); });
}
