#include "frame_options.h"

#include <fmt/format.h>

#include "skinpose/mesh/hidden_parts.h"
#include "skinpose/util/error.h"

namespace skinpose::cli {

FrameOptions FrameFlags::options() const {
  FrameOptions out;
  out.detect_axes = up.empty();
  if (!up.empty()) out.up = parse_axis(up);
  if (!front.empty()) out.front = parse_axis(front);
  // The library says the axes clash; the command line says which flags to mend.
  if (out.front && !up.empty() && static_cast<int>(*out.front) / 2 == static_cast<int>(out.up) / 2) {
    throw InvalidInputError("--up and --front must be different axes");
  }
  out.detect_facing = detect_facing;
  out.meters_per_unit = meters_per_unit;
  return out;
}

FrameOptions FrameFlags::reference_options(const FrameFlags& source, const Orientation& source_axes) const {
  const bool own_axes = !up.empty() || !front.empty();
  FrameOptions out = own_axes ? options() : source.options();
  if (out.detect_axes) out.axes_when_shape_only = source_axes;
  out.detect_facing = source.detect_facing;
  if (!(meters_per_unit > 0)) out.meters_per_unit = source.meters_per_unit;
  return out;
}

void add_frame_options(CLI::App* command, FrameFlags& flags, const std::string& prefix, const std::string& whose) {
  command->add_option("--" + prefix + "up", flags.up,
                      whose + " up axis: x, y, z, -x, -y or -z (default: detected from the skeleton, glTF's convention or the shape)");
  command->add_option("--" + prefix + "front", flags.front,
                      "the axis " + whose + " character faces (default: detected with up; with --" + prefix + "up, z, or -y when up is z, as Blender's; "
                      "--detect-facing turns a body round whose rig faces the other way)");
  command->add_option("--" + prefix + "meters-per-unit", flags.meters_per_unit,
                      whose + " file units (default: told from the surface area: m, cm, mm, dm or inches)")
      ->check(CLI::Range(1e-6f, 1e6f));
}

void add_facing_option(CLI::App* command, FrameFlags& flags) {
  command->add_flag("--detect-facing", flags.detect_facing,
                    "turn a body round whose rig says it faces away from its front axis (every mesh; misses some, and can turn a "
                    "front-facing body in an unusual pose wrongly: docs/inference.md)");
}

void print_reading(const Mesh& mesh, const FrameOptions& frame, const std::string& name) {
  fmt::print("{}\n", describe_frame(mesh, frame, name));
  const std::string hidden = describe_hidden_parts(mesh, name);
  if (!hidden.empty()) fmt::print("{}\n", hidden);
}

}  // namespace skinpose::cli
