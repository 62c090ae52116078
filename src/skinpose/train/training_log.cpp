#include "skinpose/train/training_log.h"

#include <algorithm>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "skinpose/util/atomic_file.h"
#include "skinpose/util/json_file.h"

namespace skinpose {

void trim_training_log(const std::filesystem::path& log, const std::vector<int>& stages, const Checkpoint& position) {
  if (!std::filesystem::exists(log)) return;
  std::vector<std::string> kept;
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);) {
    const nlohmann::json json = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    // A line cut short by a kill, or one that is not ours, is passed over.
    if (json.is_discarded() || !json.contains("stage") || !json.contains("step") || !json["stage"].is_number_integer() ||
        !json["step"].is_number_integer()) {
      continue;
    }
    const auto stage = std::find(stages.begin(), stages.end(), json_int(json["stage"]));
    const auto index = static_cast<long long>(stage - stages.begin());
    const long long step = json["step"].get<long long>();
    if (index > position.stage_index || (index == position.stage_index && step > position.step)) break;  // after the checkpoint
    kept.push_back(line);
  }
  in.close();
  write_file_atomically(log, [&](std::ostream& out) {
    for (const std::string& line : kept) out << line << '\n';
  });
}

}  // namespace skinpose
