// libFuzzer target: MakeHuman morph targets (.target text).
#include "fuzz_input.h"
#include "skinpose/body/makehuman_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return skinpose::fuzz::read_input(data, size, "input.target", [](const std::filesystem::path& path) { (void)skinpose::read_morph_target(path, 64); });
}
