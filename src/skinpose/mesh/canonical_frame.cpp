#include "skinpose/mesh/canonical_frame.h"

#include <algorithm>
#include <cctype>
#include <string>

#include <fmt/format.h>

#include "skinpose/mesh/geometry.h"
#include "skinpose/util/error.h"

namespace skinpose {

Axis parse_axis(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "x" || lower == "+x") return Axis::positive_x;
  if (lower == "-x") return Axis::negative_x;
  if (lower == "y" || lower == "+y") return Axis::positive_y;
  if (lower == "-y") return Axis::negative_y;
  if (lower == "z" || lower == "+z") return Axis::positive_z;
  if (lower == "-z") return Axis::negative_z;
  throw InvalidInputError(fmt::format("axis '{}': expected one of x, y, z, -x, -y, -z", text));
}

Eigen::Matrix3f rotation_to_y_up(Axis up) {
  Eigen::Matrix3f r;
  switch (up) {
    case Axis::positive_y: r.setIdentity(); break;
    case Axis::negative_y: r << 1, 0, 0, 0, -1, 0, 0, 0, -1; break;   // 180° about X
    case Axis::positive_z: r << 1, 0, 0, 0, 0, 1, 0, -1, 0; break;    // −90° about X
    case Axis::negative_z: r << 1, 0, 0, 0, 0, -1, 0, 1, 0; break;    // +90° about X
    case Axis::positive_x: r << 0, -1, 0, 1, 0, 0, 0, 0, 1; break;    // +90° about Z
    case Axis::negative_x: r << 0, 1, 0, -1, 0, 0, 0, 0, 1; break;    // −90° about Z
  }
  return r;
}

CanonicalFrame canonical_frame(const Vertices& vertices, Axis up) {
  CanonicalFrame frame;
  frame.rotation = rotation_to_y_up(up);
  frame.center = bounding_box(vertices).center();
  return frame;
}

Vertices to_canonical(const CanonicalFrame& frame, const Vertices& vertices) {
  // Row vectors: (R (v − c))ᵀ = (v − c)ᵀ Rᵀ.
  return (vertices.rowwise() - frame.center.transpose()) * frame.rotation.transpose();
}

Vertices from_canonical(const CanonicalFrame& frame, const Vertices& vertices) {
  return (vertices * frame.rotation).rowwise() + frame.center.transpose();
}

}  // namespace skinpose
