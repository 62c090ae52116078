// libFuzzer target: a 0 A.D. PSA animation played on the seed mesh beside it (io/zero_ad_io.h).
#include "fuzz_input.h"
#include "skinpose/io/zero_ad_io.h"
#include "zero_ad_seeds.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path mesh = [] {
    const std::string bytes = skinpose::fuzz::seed_pmd();
    return skinpose::fuzz::write_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), "seed.pmd");
  }();
  return skinpose::fuzz::read_input(data, size, "seed_clip.psa", [](const std::filesystem::path&) {
    (void)skinpose::sample_pmd_animation(mesh, 10.0, 0, 200);
  });
}
