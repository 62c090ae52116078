#pragma once
/// \file json_file.h
/// JSON files read so that nothing from the JSON library escapes: every failure is a
/// skinpose error naming the file, and fields of the wrong type read as absent.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace skinpose {

/// The document in `path`. IoError when it cannot be read; ParseError naming the file when
/// it is not JSON (with the byte), or holds a number no double can take.
nlohmann::json read_json_file(const std::filesystem::path& path);

/// `json[key]` when `json` is an object and the field a string; otherwise `fallback`.
std::string string_field(const nlohmann::json& json, const std::string& key, const std::string& fallback = "");
/// `json[key]` when `json` is an object and the field an integer; otherwise `fallback`.
long long integer_field(const nlohmann::json& json, const std::string& key, long long fallback = 0);

}  // namespace skinpose
