// libFuzzer target: rig JSON.
#include "fuzz_input.h"
#include "skinpose/mesh/rig.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return skinpose::fuzz::read_input(data, size, "input.json", [](const std::filesystem::path& path) { (void)skinpose::read_rig(path); });
}
