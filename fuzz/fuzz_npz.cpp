// libFuzzer target: the .npz reader (SMPL files) and the zip layer under it.
#include "fuzz_input.h"
#include "skinpose/util/npz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return skinpose::fuzz::read_input(data, size, "input.npz", [](const std::filesystem::path& path) { (void)skinpose::read_npz(path); });
}
