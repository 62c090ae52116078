#include "frame_options.h"

namespace skinpose::cli {

FrameOptions FrameFlags::options() const {
  FrameOptions out;
  out.up = parse_axis(up);
  if (!front.empty()) out.front = parse_axis(front);
  out.meters_per_unit = meters_per_unit;
  return out;
}

void add_frame_options(CLI::App* command, FrameFlags& flags) {
  command->add_option("--up", flags.up, "the meshes' up axis: x, y, z, -x, -y or -z (default y)");
  command->add_option("--front", flags.front, "the axis the characters face (default z; -y when --up is z, as Blender's)");
  command->add_option("--meters-per-unit", flags.meters_per_unit, "file units (default: told from the surface area: m, cm, mm, dm or inches)")
      ->check(CLI::Range(1e-6f, 1e6f));
}

}  // namespace skinpose::cli
