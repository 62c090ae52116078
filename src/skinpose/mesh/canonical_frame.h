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

/// The sizes bodies of one plan have, to read a file's units from its area or extent.
struct BodySizes {
  double low_area, high_area;      ///< m²: the range a body of this plan falls in
  double typical_area;             ///< m²: what a body outside every unit's range is scaled to
  double low_extent, high_extent;  ///< m: the longest side of its bounding box, in any pose
  double typical_extent;           ///< m: what a body outside every unit's range is scaled to
};
/// A small child to a blocky low-poly figure, whose boxes have about three times a real
/// body's area (minetest's 1.7 m character has 5.8 m²); an adult has 1.7 m². Half a metre
/// (a child sitting) to 2.5 m (an adult reaching up).
inline constexpr BodySizes kHumanSizes{0.25, 6.0, 1.7, 0.5, 2.5, 1.7};
/// The procedural quadruped spans 0.5 m² (a large cat) to 8 m² (a large cow); a smaller
/// animal is scaled up to a dog's size, which the networks know. A cat curled up (0.3 m) to
/// a horse from nose to tail (5 m).
inline constexpr BodySizes kQuadrupedSizes{0.3, 12.0, 2.9, 0.3, 5.0, 1.2};

/// Area over squared extent (unitless) beyond which a mesh is more than one surface: a body
/// has 0.6 standing, about 2 as a figure of boxes and 3 as one sitting, a cube 6; shells,
/// layers and props stacked on it give more (minetest's armoured player, 19).
inline constexpr double kLayeredAreaRatio = 8.0;

/// Whether a body of this surface area (squared units) and longest bounding-box side is
/// layered (kLayeredAreaRatio); a mesh without triangles is not.
bool is_layered(double surface_area, double extent);
bool is_layered(const Mesh& mesh);

/// Meters per file unit for a body of this surface area (squared file units) and longest
/// bounding-box side (file units). The area speaks, as it hardly changes with the pose: the
/// first of meters, centimeters, millimeters, decimeters (MakeHuman's own unit) and inches
/// that puts it in `sizes`' range, failing all the scale that makes it `sizes.typical_area`.
/// Where the mesh is layered (kLayeredAreaRatio) the extent speaks instead
/// (meters_per_unit_from_extent): the armoured player's 18 dm and 6162 dm² read by area
/// made it a figure 18 cm tall.
float meters_per_unit_from_size(double surface_area, double extent, const BodySizes& sizes = kHumanSizes);

struct FrameOptions {
  Axis up = Axis::positive_y;
  std::optional<Axis> front;  ///< default: default_front(up)
  float meters_per_unit = 0;  ///< 0: from the surface area and extent (meters_per_unit_from_size)
  BodySizes body_sizes = kHumanSizes;  ///< what the body's area and extent tell of its units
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

/// Meters per file unit for a body of this longest bounding-box side (file units), for point
/// clouds, which have no area, and layered meshes: the first of m, cm, mm, dm and inches that
/// puts it in `sizes`' range; failing all, the scale that makes it `sizes.typical_extent`.
/// Less reliable than the area (a pose changes the extent).
float meters_per_unit_from_extent(double extent, const BodySizes& sizes = kHumanSizes);

/// The frame of a mesh: axes from resolve_orientation, bounding-box centre, and scale (from
/// its area and extent, meters_per_unit_from_size, or for a point cloud its extent). Throws InvalidInputError (starting with `name`)
/// when neither gives a scale (all points in one place).
CanonicalFrame canonical_frame(const Mesh& mesh, const FrameOptions& options, const std::string& name);

/// vertices [V,3] in original axes and units → canonical frame
Vertices to_canonical(const CanonicalFrame& frame, const Vertices& vertices);
/// vertices [V,3] in the canonical frame → original axes and units
Vertices from_canonical(const CanonicalFrame& frame, const Vertices& vertices);

}  // namespace skinpose
