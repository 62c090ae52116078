// libFuzzer target: the model file (format 3), its header and its weights.
#include "fuzz_input.h"
#include "skinpose/forward/forward_networks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return skinpose::fuzz::read_input(data, size, "input.pt", [](const std::filesystem::path& path) { (void)skinpose::open_forward_networks(path); });
}
