#pragma once
/// \file nearest_rotation.h
/// The one operator every rigid fit shares (Kabsch's): the proper rotation nearest a matrix.

#include <Eigen/Core>

namespace skinpose {

/// The proper rotation (det +1: a turn, never a mirror) nearest `m` in the Frobenius norm.
/// For a cross-covariance Σ w y xᵀ of centred points it is the rotation taking the x onto the y.
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m);

}  // namespace skinpose
