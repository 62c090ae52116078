#pragma once
/// \file canonical_frame.h
/// The frame the networks see: centred on the bounding box, Y up, +Z front, meters. The
/// transform is kept so results go back to where the input came from.

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/orientation.h"

namespace skinpose {

/// The proper rotation (det +1) that takes `up` to +Y. Z-up files (Blender's convention,
/// −Y front) come out +Z front: (x, y, z) → (x, z, −y).
Eigen::Matrix3f rotation_to_y_up(Axis up);

/// The proper rotation that takes `up` to +Y and `front` (the way the character faces) to
/// +Z. Throws InvalidInputError when the two are parallel.
Eigen::Matrix3f rotation_to_canonical(Axis up, Axis front);

/// canonical = scale · rotation · (original − center); original = rotationᵀ · canonical / scale + center.
struct CanonicalFrame {
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f center = Eigen::Vector3f::Zero();  ///< bounding-box centre, original axes
  float scale = 1.0f;                                ///< meters per file unit
};

/// The frame of vertices [V,3] (V > 0) whose up axis is `up`: the bounding-box centre.
CanonicalFrame canonical_frame(const Vertices& vertices, Axis up = Axis::positive_y);

/// The surface areas (m²) bodies of one plan have, to read a file's units from its area.
struct BodyAreas {
  double low, high;  ///< the range a body of this plan falls in, in meters
  double typical;    ///< what a body outside every unit's range is scaled to
};
/// A small child to a blocky low-poly figure, whose boxes have about three times a real
/// body's area (minetest's 1.7 m character has 5.8 m²); an adult has 1.7 m².
inline constexpr BodyAreas kHumanAreas{0.25, 6.0, 1.7};
/// The procedural quadruped spans 0.5 m² (a large cat) to 8 m² (a large cow); a smaller
/// animal is scaled up to a dog's size, which the networks know.
inline constexpr BodyAreas kQuadrupedAreas{0.3, 12.0, 2.9};

/// Meters per file unit for a body of this surface area (in squared file units), from the
/// area alone, so any pose gives the same answer: the first of meters, centimeters,
/// millimeters, decimeters (MakeHuman's own unit) and inches that puts the area in `areas`'
/// range; failing all, the scale that makes it `areas.typical`.
float meters_per_unit_from_area(double surface_area, const BodyAreas& areas = kHumanAreas);

struct FrameOptions {
  Axis up = Axis::positive_y;
  std::optional<Axis> front;  ///< default: default_front(up)
  float meters_per_unit = 0;  ///< 0: from the surface area (meters_per_unit_from_area)
  BodyAreas body_areas = kHumanAreas;  ///< what the body's area tells of its units
  Stance stance = Stance::upright;     ///< what the body's shape tells of its front
  /// Up and front from detect_orientation instead of `up` (a given `front` still wins).
  bool detect_axes = false;
  /// With detect_axes, the axes of a mesh that only its shape could orient (no skeleton that
  /// names its parts, no glTF convention); empty: the shape's answer. A posed reference can
  /// fool the shape cues (a body lying or crouching), so a transfer gives it the source's.
  std::optional<Orientation> axes_when_shape_only;
  /// Turn the body round when its rig says it faces away from `front` (infer/facing.h: the
  /// networks know bodies within ±45° of facing the front). Off by default: on native test
  /// pairs at 13380 vertices it turned 2 of 100 front-facing meshes wrongly, each a failed
  /// pair (docs/inference.md, "Facing").
  bool detect_facing = false;
};

/// The up and front axes `options` give this mesh, and what told them.
Orientation resolve_orientation(const Mesh& mesh, const FrameOptions& options);

/// One line on the frame `options` give the mesh: axes and where they came from, units.
std::string describe_frame(const Mesh& mesh, const FrameOptions& options, const std::string& name);

/// Meters per file unit for a human this tall (the largest bounding-box extent, in file
/// units), for point clouds, which have no area: the first of m, cm, mm, dm and inches that
/// puts it between 0.5 and 2.5 m; failing all, the scale that makes it 1.7 m. Less reliable
/// than the area (a pose changes the extent), so meshes use the area.
float meters_per_unit_from_height(double extent);

/// The frame of a mesh: axes from resolve_orientation, bounding-box centre, and scale (from
/// the area, or for a point cloud from its extent). Throws InvalidInputError (starting with `name`)
/// when neither gives a scale (all points in one place).
CanonicalFrame canonical_frame(const Mesh& mesh, const FrameOptions& options, const std::string& name);

/// vertices [V,3] in original axes and units → canonical frame
Vertices to_canonical(const CanonicalFrame& frame, const Vertices& vertices);
/// vertices [V,3] in the canonical frame → original axes and units
Vertices from_canonical(const CanonicalFrame& frame, const Vertices& vertices);

}  // namespace skinpose
