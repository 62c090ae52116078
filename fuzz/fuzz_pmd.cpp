// libFuzzer target: 0 A.D.'s PMD mesh with its skin (io/zero_ad_io.h), through the dispatcher.
#include "fuzz_input.h"
#include "skinpose/io/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return skinpose::fuzz::read_input(data, size, "input.pmd", [](const std::filesystem::path& path) { (void)skinpose::read_mesh(path); });
}
