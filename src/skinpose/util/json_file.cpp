#include "skinpose/util/json_file.h"

#include <fmt/format.h>

#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

nlohmann::json read_json_file(const std::filesystem::path& path) {
  const std::string text = read_file_bytes(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw ParseError(fmt::format("{}: not valid JSON (byte {})", path.string(), error.byte));
  } catch (const nlohmann::json::exception&) {  // out_of_range: a number like 1e999999
    throw ParseError(fmt::format("{}: not valid JSON (a number out of range)", path.string()));
  }
}

std::string string_field(const nlohmann::json& json, const std::string& key, const std::string& fallback) {
  if (!json.is_object()) return fallback;
  const auto found = json.find(key);
  return found != json.end() && found->is_string() ? found->get<std::string>() : fallback;
}

long long integer_field(const nlohmann::json& json, const std::string& key, long long fallback) {
  if (!json.is_object()) return fallback;
  const auto found = json.find(key);
  return found != json.end() && found->is_number_integer() ? found->get<long long>() : fallback;
}

}  // namespace skinpose
