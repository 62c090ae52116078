#pragma once
/// \file json_file.h
/// JSON files written whole or not at all, and read so that nothing from the JSON library escapes: every failure is a
/// skinpose error naming the file, and fields of the wrong type read as absent.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace skinpose {

/// The document in `path`. IoError when it cannot be read; ParseError naming the file when
/// it is not JSON (with the byte), or holds a number no double can take.
nlohmann::json read_json_file(const std::filesystem::path& path);

/// Writes `json` to `path`, indented, atomically (util/atomic_file.h): IoError on failure.
void write_json_file(const std::filesystem::path& path, const nlohmann::json& json);

/// `json[key]` when `json` is an object and the field a string; otherwise `fallback`.
std::string string_field(const nlohmann::json& json, const std::string& key, const std::string& fallback = "");
/// `json[key]` when `json` is an object and the field an integer; otherwise `fallback`.
long long integer_field(const nlohmann::json& json, const std::string& key, long long fallback = 0);

/// `value` as an int, as the JSON library's get<int>() reads it (a float is cut to a whole
/// number), but checked: a number outside int's range, or anything that is not a number,
/// throws the library's type_error, which readers catch and name the file with. get<int>()
/// itself casts any float, and a float past int's range is undefined behaviour (the rig_json
/// fuzzer's finding: a joint index of 1.9e19).
int json_int(const nlohmann::json& value);
/// An array of them.
std::vector<int> json_ints(const nlohmann::json& array);

}  // namespace skinpose
