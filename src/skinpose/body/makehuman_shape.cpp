#include "skinpose/body/makehuman_shape.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/util/error.h"

namespace skinpose {

namespace {

// Macro parameters, in vector order.
const std::vector<std::string> kMacros = {"gender", "age",      "muscle",  "weight", "height", "proportions",
                                          "cupsize", "firmness", "african", "asian",  "caucasian"};

// Folders of local slider pairs and of single targets.
const std::vector<std::string> kSliderFolders = {"measure", "armslegs", "torso", "hip", "neck", "stomach", "buttocks", "pelvis", "breast"};

// Suffix pairs of a slider: (negative side, positive side).
const std::vector<std::pair<std::string, std::string>> kSliderSides = {{"decr", "incr"}, {"down", "up"}, {"in", "out"}, {"backward", "forward"}};

/// The macro category of a file-name word, or "" when it is no macro word.
std::string category_of(const std::string& word) {
  static const std::map<std::string, std::string> categories = {
      {"african", "race"}, {"asian", "race"}, {"caucasian", "race"}, {"female", "gender"}, {"male", "gender"},
      {"baby", "age"}, {"child", "age"}, {"young", "age"}, {"old", "age"},
      {"minmuscle", "muscle"}, {"averagemuscle", "muscle"}, {"maxmuscle", "muscle"},
      {"minweight", "weight"}, {"averageweight", "weight"}, {"maxweight", "weight"},
      {"minheight", "height"}, {"maxheight", "height"},
      {"uncommonproportions", "proportions"}, {"idealproportions", "proportions"},
      {"mincup", "cup"}, {"averagecup", "cup"}, {"maxcup", "cup"},
      {"minfirmness", "firmness"}, {"averagefirmness", "firmness"}, {"maxfirmness", "firmness"}};
  const auto found = categories.find(word);
  return found == categories.end() ? "" : found->second;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

/// min/average/max weights of a [0,1] parameter (MakeHuman's rule).
void three_way(float x, float& low, float& average, float& high) {
  low = std::max(0.0f, 1.0f - 2.0f * x);
  high = std::max(0.0f, 2.0f * x - 1.0f);
  average = 1.0f - low - high;
}

}  // namespace

MakeHumanShapeSpace::MakeHumanShapeSpace(const std::vector<std::string>& target_names) {
  names_ = kMacros;
  std::map<std::string, int> slider_index;
  for (const std::string& target : target_names) {
    const std::size_t slash = target.find('/');
    const std::string folder = target.substr(0, slash);
    const std::string base = target.substr(target.rfind('/') + 1);
    std::vector<std::string> words = split(base, '-');
    if (!words.empty() && words.front() == "universal") words.erase(words.begin());
    const bool all_macro = !words.empty() && std::all_of(words.begin(), words.end(), [](const std::string& w) { return !category_of(w).empty(); });
    if (folder == "macrodetails" || (folder == "breast" && all_macro)) {
      if (!all_macro) continue;  // not a combination we know how to weight
      TargetRule rule;
      rule.target = target;
      rule.kind = TargetRule::Kind::macro;
      rule.words = std::move(words);
      rules_.push_back(std::move(rule));
    } else if (folder == "bodyshapes") {
      TargetRule rule;
      rule.target = target;
      rule.kind = TargetRule::Kind::single;
      rule.parameter = static_cast<int>(names_.size());
      names_.push_back(target);
      rules_.push_back(std::move(rule));
    } else if (std::find(kSliderFolders.begin(), kSliderFolders.end(), folder) != kSliderFolders.end()) {
      for (const auto& [negative, positive] : kSliderSides) {
        const bool is_negative = base.ends_with("-" + negative);
        const bool is_positive = base.ends_with("-" + positive);
        if (!is_negative && !is_positive) continue;
        const std::string stem = base.substr(0, base.rfind('-'));
        const std::string name = fmt::format("{}/{}-{}|{}", folder, stem, negative, positive);
        auto [entry, inserted] = slider_index.try_emplace(name, static_cast<int>(names_.size()));
        if (inserted) names_.push_back(name);
        TargetRule rule;
        rule.target = target;
        rule.kind = is_negative ? TargetRule::Kind::slider_negative : TargetRule::Kind::slider_positive;
        rule.parameter = entry->second;
        rules_.push_back(std::move(rule));
        break;
      }
    }
  }
}

int MakeHumanShapeSpace::parameter_index(const std::string& name) const {
  const auto found = std::find(names_.begin(), names_.end(), name);
  if (found == names_.end()) throw InvalidInputError(fmt::format("shape: unknown MakeHuman parameter '{}'", name));
  return static_cast<int>(found - names_.begin());
}

std::vector<float> MakeHumanShapeSpace::default_shape() const {
  std::vector<float> shape(names_.size(), 0.0f);
  for (std::size_t m = 0; m < kMacros.size(); ++m) shape[m] = 0.5f;
  shape[8] = shape[9] = shape[10] = 1.0f / 3.0f;
  return shape;
}

std::vector<std::pair<int, float>> MakeHumanShapeSpace::target_weights(const std::vector<float>& shape) const {
  if (shape.size() != names_.size()) {
    throw InvalidInputError(fmt::format("shape: {} values for {} MakeHuman parameters", shape.size(), names_.size()));
  }
  std::map<std::string, float> word;
  const float race_sum = std::max(shape[8] + shape[9] + shape[10], 1e-6f);
  word["african"] = shape[8] / race_sum;
  word["asian"] = shape[9] / race_sum;
  word["caucasian"] = shape[10] / race_sum;
  word["female"] = 1.0f - shape[0];
  word["male"] = shape[0];
  // Age: hat functions with knots baby 0, child 0.1875, young 0.5, old 1.
  const float age = shape[1];
  word["baby"] = word["child"] = word["young"] = word["old"] = 0.0f;
  if (age < 0.1875f) {
    word["child"] = age / 0.1875f;
    word["baby"] = 1.0f - word["child"];
  } else if (age < 0.5f) {
    word["young"] = (age - 0.1875f) / 0.3125f;
    word["child"] = 1.0f - word["young"];
  } else {
    word["old"] = 2.0f * age - 1.0f;
    word["young"] = 1.0f - word["old"];
  }
  three_way(shape[2], word["minmuscle"], word["averagemuscle"], word["maxmuscle"]);
  three_way(shape[3], word["minweight"], word["averageweight"], word["maxweight"]);
  float unused = 0.0f;
  three_way(shape[4], word["minheight"], unused, word["maxheight"]);
  three_way(shape[5], word["uncommonproportions"], unused, word["idealproportions"]);
  three_way(shape[6], word["mincup"], word["averagecup"], word["maxcup"]);
  three_way(shape[7], word["minfirmness"], word["averagefirmness"], word["maxfirmness"]);

  std::vector<std::pair<int, float>> weights;
  for (std::size_t r = 0; r < rules_.size(); ++r) {
    const TargetRule& rule = rules_[r];
    float weight = 0.0f;
    switch (rule.kind) {
      case TargetRule::Kind::macro:
        weight = 1.0f;
        for (const std::string& w : rule.words) weight *= word[w];
        break;
      case TargetRule::Kind::slider_negative: weight = std::max(0.0f, -shape[rule.parameter]); break;
      case TargetRule::Kind::slider_positive: weight = std::max(0.0f, shape[rule.parameter]); break;
      case TargetRule::Kind::single: weight = shape[rule.parameter]; break;
    }
    if (weight != 0.0f) weights.emplace_back(static_cast<int>(r), weight);
  }
  return weights;
}

std::vector<float> MakeHumanShapeSpace::sample(Random& random) const {
  std::vector<float> shape = default_shape();
  const bool extreme = random.chance(0.1);
  const double gender_pick = random.uniform();
  shape[0] = static_cast<float>(gender_pick < 0.45 ? random.uniform(0.0, 0.15) : gender_pick < 0.9 ? random.uniform(0.85, 1.0) : random.uniform());
  shape[1] = static_cast<float>(random.uniform(extreme ? 0.45 : 0.5, 1.0));
  shape[2] = static_cast<float>(extreme ? random.uniform() : random.uniform(0.15, 0.85));
  shape[3] = static_cast<float>(extreme ? random.uniform() : random.uniform(0.15, 0.85));
  shape[4] = static_cast<float>(extreme ? random.uniform(0.15, 0.85) : random.uniform(0.3, 0.7));
  shape[5] = static_cast<float>(random.uniform(0.25, 1.0));
  shape[6] = static_cast<float>(random.uniform(0.1, 0.9));
  shape[7] = static_cast<float>(random.uniform(0.2, 0.8));
  double race_sum = 0.0;  // Dirichlet(1,1,1): normalised exponentials
  for (int r = 8; r <= 10; ++r) {
    shape[r] = static_cast<float>(-std::log(1.0 - random.uniform()) + 1e-6);
    race_sum += shape[r];
  }
  for (int r = 8; r <= 10; ++r) shape[r] = static_cast<float>(shape[r] / race_sum);

  const double slider_chance = extreme ? 0.25 : 0.12;
  const double slider_range = extreme ? 1.0 : 0.5;
  for (std::size_t p = kMacros.size(); p < names_.size(); ++p) {
    const std::string& name = names_[p];
    if (name.starts_with("bodyshapes/")) {
      if (random.chance(extreme ? 0.15 : 0.06)) shape[p] = static_cast<float>(random.uniform(0.2, extreme ? 1.0 : 0.7));
      continue;
    }
    if (name.starts_with("armslegs/r-")) continue;  // follows its left twin below
    if (!random.chance(slider_chance)) continue;
    shape[p] = static_cast<float>(random.uniform(-slider_range, slider_range));
    if (name.starts_with("armslegs/l-")) {
      // Bodies are nearly symmetric: the right side copies the left with a little noise.
      const std::string twin = "armslegs/r-" + name.substr(std::string("armslegs/l-").size());
      const auto found = std::find(names_.begin(), names_.end(), twin);
      if (found != names_.end()) {
        shape[found - names_.begin()] = std::clamp(shape[p] + static_cast<float>(0.05 * random.normal()), -1.0f, 1.0f);
      }
    }
  }
  return shape;
}

nlohmann::json MakeHumanShapeSpace::to_json(const std::vector<float>& shape) const {
  nlohmann::json json = nlohmann::json::object();
  for (std::size_t p = 0; p < names_.size(); ++p) {
    if (p < kMacros.size() || shape[p] != 0.0f) json[names_[p]] = shape[p];
  }
  return json;
}

std::vector<float> MakeHumanShapeSpace::from_json(const nlohmann::json& json) const {
  if (!json.is_object()) throw InvalidInputError("shape: expected a JSON object of MakeHuman parameters");
  std::vector<float> shape = default_shape();
  for (const auto& [name, value] : json.items()) {
    if (!value.is_number()) throw InvalidInputError(fmt::format("shape: parameter '{}' is not a number", name));
    const int index = parameter_index(name);
    const float x = value.get<float>();
    const bool slider = index >= static_cast<int>(kMacros.size()) && !names_[index].starts_with("bodyshapes/");
    if (!std::isfinite(x) || x > 1.0f || x < (slider ? -1.0f : 0.0f)) {
      throw InvalidInputError(fmt::format("shape: parameter '{}' = {} is outside [{}, 1]", name, x, slider ? -1 : 0));
    }
    shape[index] = x;
  }
  return shape;
}

}  // namespace skinpose
