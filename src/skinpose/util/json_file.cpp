#include "skinpose/util/json_file.h"

#include <limits>

#include <fmt/format.h>

#include "skinpose/util/atomic_file.h"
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

void write_json_file(const std::filesystem::path& path, const nlohmann::json& json) {
  const std::string text = json.dump(1);
  write_file_atomically(path, [&](std::ostream& stream) { stream << text << '\n'; });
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

int json_int(const nlohmann::json& value) {
  constexpr double low = std::numeric_limits<int>::min(), high = std::numeric_limits<int>::max();
  if (value.is_number_float()) {
    const double number = value.get<double>();
    if (number >= low && number <= high) return static_cast<int>(number);  // NaN fails both
  } else if (value.is_number_integer()) {
    const bool is_unsigned = value.is_number_unsigned();
    const long long number = is_unsigned ? -1 : value.get<long long>();
    if (!is_unsigned && number >= std::numeric_limits<int>::min() && number <= std::numeric_limits<int>::max()) return static_cast<int>(number);
    if (is_unsigned && value.get<unsigned long long>() <= static_cast<unsigned long long>(std::numeric_limits<int>::max())) {
      return static_cast<int>(value.get<unsigned long long>());
    }
  }
  throw nlohmann::json::type_error::create(302, fmt::format("expected an integer within ±{}, found {}", std::numeric_limits<int>::max(), value.dump()), nullptr);
}

std::vector<int> json_ints(const nlohmann::json& array) {
  if (!array.is_array()) throw nlohmann::json::type_error::create(302, fmt::format("expected an array of integers, found {}", array.type_name()), nullptr);
  std::vector<int> out;
  out.reserve(array.size());
  for (const nlohmann::json& value : array) out.push_back(json_int(value));
  return out;
}

}  // namespace skinpose
