#include "skinpose/mesh/canonical_frame.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/mesh/geometry.h"
#include "skinpose/util/error.h"

namespace skinpose {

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

Eigen::Matrix3f rotation_to_canonical(Axis up, Axis front) {
  const Eigen::Vector3f u = axis_vector(up), f = axis_vector(front);
  if (std::abs(u.dot(f)) > 0.5f) throw InvalidInputError("--up and --front must be different axes");
  Eigen::Matrix3f r;  // rows: the original directions that become +X, +Y, +Z
  r.row(0) = u.cross(f).transpose();
  r.row(1) = u.transpose();
  r.row(2) = f.transpose();
  return r;
}

float meters_per_unit_from_area(double surface_area, const BodyAreas& areas) {
  if (!(surface_area > 0) || !std::isfinite(surface_area)) return 1.0f;
  for (const double unit : {1.0, 0.01, 0.001, 0.1, 0.0254}) {
    const double square_meters = surface_area * unit * unit;
    if (square_meters >= areas.low && square_meters <= areas.high) return static_cast<float>(unit);
  }
  return static_cast<float>(std::sqrt(areas.typical / surface_area));
}

float meters_per_unit_from_height(double extent) {
  if (!(extent > 0) || !std::isfinite(extent)) return 1.0f;
  for (const double unit : {1.0, 0.01, 0.001, 0.1, 0.0254}) {
    const double meters = extent * unit;
    if (meters >= 0.5 && meters <= 2.5) return static_cast<float>(unit);
  }
  return static_cast<float>(1.7 / extent);
}

Orientation resolve_orientation(const Mesh& mesh, const FrameOptions& options) {
  Orientation out;
  if (options.detect_axes) {
    out = detect_orientation(mesh, options.stance);
    if (out.source == Orientation::Source::shape && options.axes_when_shape_only) {
      out = *options.axes_when_shape_only;
      out.evidence = "the source's axes: a posed shape alone is no guide";
    }
  } else {
    out.up = options.up;
    out.front = default_front(options.up);
    out.evidence = "as given";
  }
  if (options.front && *options.front != out.front) {
    out.front = *options.front;
    out.evidence += ", front as given";
  }
  return out;
}

std::string describe_frame(const Mesh& mesh, const FrameOptions& options, const std::string& name) {
  const Orientation orientation = resolve_orientation(mesh, options);
  const CanonicalFrame frame = canonical_frame(mesh, options, name);
  return fmt::format("{}: up {}, front {} ({}); {:g} m per unit ({})", name, axis_name(orientation.up), axis_name(orientation.front),
                     orientation.evidence, frame.scale, options.meters_per_unit > 0 ? "as given" : mesh.triangle_count() > 0 ? "from the area" : "from the height");
}

CanonicalFrame canonical_frame(const Mesh& mesh, const FrameOptions& options, const std::string& name) {
  const Orientation orientation = resolve_orientation(mesh, options);
  CanonicalFrame frame = canonical_frame(mesh.vertices, orientation.up);
  frame.rotation = rotation_to_canonical(orientation.up, orientation.front);
  if (options.meters_per_unit > 0) {
    frame.scale = options.meters_per_unit;
  } else if (mesh.triangle_count() > 0) {
    const double area = surface_area(mesh);
    if (!(area > 0)) throw InvalidInputError(fmt::format("{}: no surface area to tell its units from (give --meters-per-unit)", name));
    frame.scale = meters_per_unit_from_area(area, options.body_areas);
  } else {
    const double extent = mesh.vertex_count() > 0 ? bounding_box(mesh.vertices).extent().maxCoeff() : 0.0;
    if (!(extent > 0)) throw InvalidInputError(fmt::format("{}: all points in one place; no size to tell its units from", name));
    frame.scale = meters_per_unit_from_height(extent);
  }
  return frame;
}

Vertices to_canonical(const CanonicalFrame& frame, const Vertices& vertices) {
  // Row vectors: (s R (v − c))ᵀ = s (v − c)ᵀ Rᵀ.
  return frame.scale * ((vertices.rowwise() - frame.center.transpose()) * frame.rotation.transpose());
}

Vertices from_canonical(const CanonicalFrame& frame, const Vertices& vertices) {
  return ((vertices * frame.rotation) / frame.scale).rowwise() + frame.center.transpose();
}

}  // namespace skinpose
