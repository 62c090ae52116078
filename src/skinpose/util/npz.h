#pragma once
/// \file npz.h
/// NumPy .npy arrays and .npz archives (a zip of .npy files), for SMPL-layout model files.
/// Numeric dtypes only (bool, int8…int64, uint8…uint64, float32, float64), either byte
/// order, C or Fortran order; values come back as double in C (row-major) order.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace skinpose {

struct NpyArray {
  std::vector<std::int64_t> shape;
  std::vector<double> values;  ///< row-major
  std::int64_t size() const;
};

/// Parses one .npy file's bytes; `source` names it in errors (ParseError).
NpyArray parse_npy(std::string_view bytes, const std::string& source);
/// How values are stored when written.
enum class NpyType { float64, float32 };

/// Little-endian .npy bytes of a C-order array.
std::string encode_npy(const NpyArray& array, NpyType type = NpyType::float64);

/// Every array of an .npz archive by name (without ".npy"). IoError for a missing file,
/// ParseError for something that is not an npz.
std::map<std::string, NpyArray> read_npz(const std::filesystem::path& path);
/// Writes an uncompressed .npz. Atomic.
void write_npz(const std::filesystem::path& path, const std::map<std::string, NpyArray>& arrays, NpyType type = NpyType::float64);

}  // namespace skinpose
