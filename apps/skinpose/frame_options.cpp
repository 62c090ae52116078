#include "frame_options.h"

namespace skinpose::cli {

FrameOptions FrameFlags::options() const {
  FrameOptions out;
  out.detect_axes = up.empty();
  if (!up.empty()) out.up = parse_axis(up);
  if (!front.empty()) out.front = parse_axis(front);
  out.meters_per_unit = meters_per_unit;
  return out;
}

FrameOptions FrameFlags::reference_options(const FrameFlags& source, const Orientation& source_axes) const {
  const bool own_axes = !up.empty() || !front.empty();
  FrameOptions out = own_axes ? options() : source.options();
  if (out.detect_axes) out.axes_when_shape_only = source_axes;
  if (!(meters_per_unit > 0)) out.meters_per_unit = source.meters_per_unit;
  return out;
}

void add_frame_options(CLI::App* command, FrameFlags& flags, const std::string& prefix, const std::string& whose) {
  command->add_option("--" + prefix + "up", flags.up,
                      whose + " up axis: x, y, z, -x, -y or -z (default: detected from the skeleton, glTF's convention or the shape)");
  command->add_option("--" + prefix + "front", flags.front,
                      "the axis " + whose + " character faces (default: detected with up; with --" + prefix + "up, z, or -y when up is z, as Blender's)");
  command->add_option("--" + prefix + "meters-per-unit", flags.meters_per_unit,
                      whose + " file units (default: told from the surface area: m, cm, mm, dm or inches)")
      ->check(CLI::Range(1e-6f, 1e6f));
}

}  // namespace skinpose::cli
