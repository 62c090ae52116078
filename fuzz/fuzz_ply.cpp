// libFuzzer target: the PLY reader, ASCII and binary.
#include "fuzz_input.h"
#include "skinpose/io/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return skinpose::fuzz::read_input(data, size, "input.ply", [](const std::filesystem::path& path) { (void)skinpose::read_mesh(path); });
}
