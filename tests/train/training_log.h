#pragma once
/// \file training_log.h
/// Reads a trainer's OUT.log.jsonl back in tests.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace skinpose::test {

/// The logged training loss of every step line, in order (validation lines left out).
inline std::vector<double> logged_losses(const std::filesystem::path& log) {
  std::vector<double> losses;
  std::ifstream stream(log);
  for (std::string line; std::getline(stream, line);) {
    const nlohmann::json json = nlohmann::json::parse(line);
    if (!json.contains("validation")) losses.push_back(json.at("loss").get<double>());
  }
  return losses;
}

}  // namespace skinpose::test
