#pragma once
/// \file canonical_frame.h
/// The frame the networks see: centred on the bounding box, Y up, +Z front, meters. The
/// transform is kept so results go back to where the input came from.

#include <string_view>

#include <Eigen/Core>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// A signed coordinate axis, as in `--up z` or `--up -y`.
enum class Axis { positive_x, negative_x, positive_y, negative_y, positive_z, negative_z };

/// Parses "x", "+x", "-x", … "z" (case-insensitive); throws InvalidInputError naming the
/// accepted spellings otherwise.
Axis parse_axis(std::string_view text);

/// The proper rotation (det +1) that takes `up` to +Y. Z-up files (Blender's convention,
/// −Y front) come out +Z front: (x, y, z) → (x, z, −y).
Eigen::Matrix3f rotation_to_y_up(Axis up);

/// canonical = rotation · (original − center); original = rotationᵀ · canonical + center.
struct CanonicalFrame {
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f center = Eigen::Vector3f::Zero();  ///< bounding-box centre, original axes
};

/// The frame of vertices [V,3] (V > 0) whose up axis is `up`: the bounding-box centre.
CanonicalFrame canonical_frame(const Vertices& vertices, Axis up = Axis::positive_y);

/// vertices [V,3] in original axes and units → canonical frame
Vertices to_canonical(const CanonicalFrame& frame, const Vertices& vertices);
/// vertices [V,3] in the canonical frame → original axes and units
Vertices from_canonical(const CanonicalFrame& frame, const Vertices& vertices);

}  // namespace skinpose
