#pragma once
/// \file synthetic_smpl.h
/// A small SMPL-layout model written by the test itself (we never ship SMPL or SMAL): each
/// joint is an octahedron of radius 3 cm around its rest position, weighted 0.7 to its
/// joint and 0.3 to the parent; J_regressor averages each octahedron; shape and pose
/// directions are small pseudo-random numbers.

#include <filesystem>
#include <map>
#include <string>

#include "skinpose/util/npz.h"

namespace skinpose::test {

inline constexpr int kSyntheticSmplBetas = 4;
inline constexpr int kSyntheticSmplVertices = 24 * 6;

/// The arrays, by SMPL name.
std::map<std::string, NpyArray> synthetic_smpl_arrays();
/// Writes them to `path` as .npz and returns the path.
std::filesystem::path write_synthetic_smpl(const std::filesystem::path& path);

/// The same layout over SMAL's 33 joints, without posedirs, in a file's own axes (Z up,
/// facing −X); with `sides_swapped` the joints named left are on the character's right.
std::map<std::string, NpyArray> synthetic_smal_arrays(bool sides_swapped = false);
std::filesystem::path write_synthetic_smal(const std::filesystem::path& path, bool sides_swapped = false);

}  // namespace skinpose::test
