#pragma once
/// \file feature_matrix.h
/// The plain matrices the networks' forward pass works on: one row per vertex (or joint).

#include <cstdint>

#include <Eigen/Core>

namespace skinpose {

/// [rows, channels] float, row-major (a vertex's features are contiguous).
using FeatureMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
/// [rows, K] indices of each row's neighbours (padded 1-rings, kNN).
using NeighbourLists = Eigen::Matrix<std::int32_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace skinpose
