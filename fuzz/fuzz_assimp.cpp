// libFuzzer target: the assimp path (COLLADA text: assimp parses it itself), reading and
// animation playback. Assimp runs in a child process (util/isolated_call.h), so what it
// does there is not coverage this process sees; what comes back is, and any crash, hang or
// runaway allocation in the child must come back as a skinpose error.
#include <cstdlib>

#include "fuzz_input.h"
#include "skinpose/io/animation.h"
#include "skinpose/io/mesh_io.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Inside libFuzzer's limits (-timeout=1 for both reads, -rss_limit_mb=2048).
  setenv("SKINPOSE_READER_MEMORY_MB", "1024", 1);
  setenv("SKINPOSE_READER_SECONDS", "0.4", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return skinpose::fuzz::read_input(data, size, "input.dae", [](const std::filesystem::path& path) {
    (void)skinpose::read_mesh(path);
    (void)skinpose::sample_animation(path, /*frames_per_second=*/10, /*animation=*/0, /*max_frames=*/20);
  });
}
