#pragma once
/// \file makehuman_target.h
/// A MakeHuman morph target: sparse per-vertex offsets, v[index] += w · delta.

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace skinpose {

struct MorphTarget {
  std::vector<std::int32_t> indices;   ///< [N] vertex indices
  std::vector<Eigen::Vector3f> deltas;  ///< [N] offsets, in the data's units
};

/// Parses target text ("index dx dy dz" lines, '#' comments); `source` names it in errors.
/// Throws ParseError for malformed lines, InvalidInputError for an index >= vertex_count.
MorphTarget parse_morph_target(std::string_view text, int vertex_count, const std::string& source);

/// Reads a `.target` or gzip'd `.target.gz` file.
MorphTarget read_morph_target(const std::filesystem::path& path, int vertex_count);

}  // namespace skinpose
