#include "skinpose/mesh/canonical_frame.h"

#include <algorithm>
#include <array>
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
  if (std::abs(u.dot(f)) > 0.5f) throw InvalidInputError("the up and front axes must be different axes");
  Eigen::Matrix3f r;  // rows: the original directions that become +X, +Y, +Z
  r.row(0) = u.cross(f).transpose();
  r.row(1) = u.transpose();
  r.row(2) = f.transpose();
  return r;
}

/// Meters, centimeters, millimeters, decimeters and inches, in the order a file's units are tried.
constexpr std::array<double, 5> kUnits{1.0, 0.01, 0.001, 0.1, 0.0254};

bool is_layered(double surface_area, double extent) { return extent > 0 && surface_area > kLayeredAreaRatio * extent * extent; }

bool is_layered(const Mesh& mesh) {
  return mesh.vertex_count() > 0 && mesh.triangle_count() > 0 && is_layered(surface_area(mesh), bounding_box(mesh.vertices).extent().maxCoeff());
}

float meters_per_unit_from_size(double surface_area, double extent, const BodySizes& sizes) {
  if (!(surface_area > 0) || !std::isfinite(surface_area)) return 1.0f;
  if (is_layered(surface_area, extent)) return meters_per_unit_from_extent(extent, sizes);
  for (const double unit : kUnits) {
    const double square_meters = surface_area * unit * unit;
    if (square_meters >= sizes.low_area && square_meters <= sizes.high_area) return static_cast<float>(unit);
  }
  return static_cast<float>(std::sqrt(sizes.typical_area / surface_area));
}

float meters_per_unit_from_extent(double extent, const BodySizes& sizes) {
  if (!(extent > 0) || !std::isfinite(extent)) return 1.0f;
  for (const double unit : kUnits) {
    const double meters = extent * unit;
    if (meters >= sizes.low_extent && meters <= sizes.high_extent) return static_cast<float>(unit);
  }
  return static_cast<float>(sizes.typical_extent / extent);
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

namespace {

/// What told canonical_frame the mesh's units.
std::string_view units_evidence(const Mesh& mesh, const FrameOptions& options) {
  if (options.meters_per_unit > 0) return "as given";
  if (mesh.triangle_count() == 0) return "from the extent";
  return is_layered(mesh) ? "from the extent: the area is of layers over the body" : "from the area";
}

}  // namespace

std::string describe_frame(const Mesh& mesh, const FrameOptions& options, const std::string& name) {
  const Orientation orientation = resolve_orientation(mesh, options);
  const CanonicalFrame frame = canonical_frame(mesh, options, name);
  return fmt::format("{}: up {}, front {} ({}); {:g} m per unit ({})", name, axis_name(orientation.up), axis_name(orientation.front),
                     orientation.evidence, frame.scale, units_evidence(mesh, options));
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
    frame.scale = meters_per_unit_from_size(area, bounding_box(mesh.vertices).extent().maxCoeff(), options.body_sizes);
  } else {
    const double extent = mesh.vertex_count() > 0 ? bounding_box(mesh.vertices).extent().maxCoeff() : 0.0;
    if (!(extent > 0)) throw InvalidInputError(fmt::format("{}: all points in one place; no size to tell its units from", name));
    frame.scale = meters_per_unit_from_extent(extent, options.body_sizes);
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
