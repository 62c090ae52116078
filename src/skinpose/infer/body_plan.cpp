#include "skinpose/infer/body_plan.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {

namespace {

/// Lower case without separators: "Bip01 L Forearm" → "bip01lforearm", "hind_leg.L" → "hindlegl".
std::string squashed(std::string_view name) {
  std::string out;
  for (const char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c))) out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return out;
}

/// The first joint name holding any of `words`, or empty.
std::string first_with(const std::vector<std::string>& names, const std::vector<std::string>& squashed_names, std::initializer_list<std::string_view> words) {
  for (std::size_t j = 0; j < names.size(); ++j) {
    for (const std::string_view word : words) {
      if (squashed_names[j].find(word) != std::string::npos) return names[j];
    }
  }
  return {};
}

std::string listed(std::initializer_list<std::string> names) {
  std::string out;
  for (const std::string& name : names) {
    if (name.empty()) continue;
    out += (out.empty() ? "" : ", ") + name;
  }
  return out;
}

}  // namespace

BodyPlan body_plan(const Skeleton& skeleton) { return skeleton.family() == "human" ? BodyPlan::biped : BodyPlan::quadruped; }

std::optional<NamedPlan> body_plan_from_names(const Skin& skin) {
  std::vector<std::string> squashed_names;
  for (const std::string& name : skin.joint_names) squashed_names.push_back(squashed(name));
  // Animal rigs borrow arm words (0 A.D.'s horse has l_upperarm, l_forearm, l_hand and
  // l_hoof), so only fingers say biped; hooves, paws and hind legs say four-legged.
  const std::string tail = first_with(skin.joint_names, squashed_names, {"tail"});
  const std::string hind = first_with(skin.joint_names, squashed_names, {"hind", "backleg", "rearleg", "legback", "legrear"});
  const std::string front = first_with(skin.joint_names, squashed_names, {"frontleg", "foreleg", "legfront"});
  const std::string foot = first_with(skin.joint_names, squashed_names, {"hoof", "paw"});
  const std::string finger = first_with(skin.joint_names, squashed_names, {"finger", "thumb", "pinky"});
  const bool four_legged = !hind.empty() || !foot.empty() || (!tail.empty() && !front.empty());
  if (four_legged == !finger.empty()) return std::nullopt;  // both, or neither
  if (four_legged) return NamedPlan{BodyPlan::quadruped, listed({tail, front, hind, foot})};
  return NamedPlan{BodyPlan::biped, finger};
}

void require_body_plan(const Mesh& mesh, const NetworkConfig& config, const std::string& name) {
  if (!mesh.skin) return;
  const std::optional<NamedPlan> shown = body_plan_from_names(*mesh.skin);
  const BodyPlan model = body_plan(config.skeleton);
  if (!shown || shown->plan == model) return;
  throw InvalidInputError(fmt::format("{}: its skeleton is a {}'s ({}); the model rigs {} ({})", name,
                                      shown->plan == BodyPlan::biped ? "biped" : "four-legged animal", shown->evidence,
                                      model == BodyPlan::biped ? "bipeds" : "four-legged animals", skeleton_description(config.skeleton)));
}

FrameOptions with_body_plan(FrameOptions options, BodyPlan plan) {
  options.body_sizes = plan == BodyPlan::quadruped ? kQuadrupedSizes : kHumanSizes;
  options.stance = plan == BodyPlan::quadruped ? Stance::four_legged : Stance::upright;
  return options;
}

FrameOptions with_body_plan(FrameOptions options, const NetworkConfig& config) { return with_body_plan(std::move(options), body_plan(config.skeleton)); }

}  // namespace skinpose
