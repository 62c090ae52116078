// libFuzzer target: the pair-set manifest (`skinpose generate`'s manifest.json).
#include "fuzz_input.h"
#include "skinpose/data/pair_dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return skinpose::fuzz::read_input(data, size, "manifest.json", [](const std::filesystem::path& path) {
    (void)skinpose::read_pair_manifest(path.parent_path());
    (void)skinpose::read_pair_protocol(path.parent_path());
  });
}
