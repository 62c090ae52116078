#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "commands.h"
#include "skinpose/io/animation.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/util/error.h"

namespace skinpose::cli {

namespace {

/// Frames a second of the playback a time is taken from: the frame at `time` is then at most
/// 5 ms away from it, and exactly at it (the sampling is spaced to land there).
constexpr double kFramesPerSecond = 100;

/// The file's animation `animation` played to `time` seconds after its first key.
Mesh animation_frame(const std::string& path, double time, int animation) {
  const int steps = static_cast<int>(std::ceil(time * kFramesPerSecond - 1e-9));
  const double frames_per_second = steps == 0 ? kFramesPerSecond : steps / time;
  AnimationFrames played = sample_animation(path, frames_per_second, animation, steps + 1);
  const double reached = played.times.back() - played.times.front();
  if (static_cast<int>(played.frames.size()) < steps + 1) {
    throw InvalidInputError(fmt::format("{}: --time {} s is past the end of animation '{}', which lasts {:.3f} s", path, time, played.name, reached));
  }
  return std::move(played.frames.back());
}

}  // namespace

void add_convert_command(CLI::App& app) {
  struct Options {
    std::string in, out;
    std::optional<double> time;
    int animation = 0;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("convert", "Rewrite a mesh in another format (by extension); a skin is kept where the format has one (GLB)");
  command->add_option("in", options->in, "mesh file to read (.obj .ply .off .gltf .glb .fbx .dae …)")->required();
  command->add_option("out", options->out, "mesh file to write (.obj .ply .off .glb)")->required();
  CLI::Option* time = command->add_option("--time", options->time, "write the frame of the file's animation this many seconds after its first key (no skin), not the mesh as it rests")
      ->check(CLI::Range(0.0, 1e6));
  command->add_option("--animation", options->animation, "with --time: which of the file's animations (default 0, the first)")
      ->check(CLI::Range(0, 100000))
      ->needs(time);
  command->callback([options] {
    const Mesh mesh = options->time ? animation_frame(options->in, *options->time, options->animation) : read_mesh(options->in);
    write_mesh(options->out, mesh);
    fmt::print("{}: {} vertices, {} triangles\n", options->out, mesh.vertex_count(), mesh.triangles.rows());
  });
}

}  // namespace skinpose::cli
