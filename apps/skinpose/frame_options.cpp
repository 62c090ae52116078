#include "frame_options.h"

namespace skinpose::cli {

FrameOptions FrameFlags::options() const { return options(FrameFlags()); }

FrameOptions FrameFlags::options(const FrameFlags& fallback) const {
  const std::string& up_text = !up.empty() ? up : fallback.up;
  const std::string& front_text = !up.empty() || !front.empty() ? front : fallback.front;
  FrameOptions out;
  out.up = parse_axis(up_text.empty() ? "y" : up_text);
  if (!front_text.empty()) out.front = parse_axis(front_text);
  out.meters_per_unit = meters_per_unit > 0 ? meters_per_unit : fallback.meters_per_unit;
  return out;
}

void add_frame_options(CLI::App* command, FrameFlags& flags, const std::string& prefix, const std::string& whose) {
  command->add_option("--" + prefix + "up", flags.up, whose + " up axis: x, y, z, -x, -y or -z (default y)");
  command->add_option("--" + prefix + "front", flags.front, "the axis " + whose + " character faces (default z; -y when up is z, as Blender's)");
  command->add_option("--" + prefix + "meters-per-unit", flags.meters_per_unit,
                      whose + " file units (default: told from the surface area: m, cm, mm, dm or inches)")
      ->check(CLI::Range(1e-6f, 1e6f));
}

}  // namespace skinpose::cli
