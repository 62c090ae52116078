#pragma once
/// \file makehuman_shape.h
/// MakeHuman's shape space: macro parameters (gender, age, muscle, weight, height,
/// proportions, cup size, firmness, three race weights) whose targets combine by
/// MakeHuman's product rule, local slider pairs (measure, arms/legs, torso, hip, …) and the
/// single bodyshapes targets. A shape is a vector over parameter_names().

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "skinpose/util/random.h"

namespace skinpose {

/// How one target file's weight follows from the shape parameters.
struct TargetRule {
  std::string target;  ///< relative target name, as MakeHumanData::target_names()
  enum class Kind { macro, slider_negative, slider_positive, single } kind = Kind::single;
  /// macro: the category words of the file name (e.g. "male", "young", "maxmuscle")
  std::vector<std::string> words;
  int parameter = -1;  ///< slider / single: the parameter index
};

class MakeHumanShapeSpace {
 public:
  /// Builds the parameters and rules from the target names a data folder has. Targets
  /// outside the body families (none in our data) are ignored.
  explicit MakeHumanShapeSpace(const std::vector<std::string>& target_names);

  const std::vector<std::string>& parameter_names() const { return names_; }
  int parameter_count() const { return static_cast<int>(names_.size()); }
  int parameter_index(const std::string& name) const;
  /// Every parameter at MakeHuman's default (macros 0.5, races 1/3, sliders 0).
  std::vector<float> default_shape() const;
  const std::vector<TargetRule>& rules() const { return rules_; }

  /// The (rule index, weight) pairs with non-zero weight for `shape`.
  std::vector<std::pair<int, float>> target_weights(const std::vector<float>& shape) const;

  /// A random adult: height in [0.3, 0.7], age in [0.5, 1] (25–90 years), mostly clear
  /// genders, a few local sliders; one shape in ten is "extreme" (wider macros, more and
  /// stronger sliders) but still human.
  std::vector<float> sample(Random& random) const;

  /// {"name": value} for macros and every non-zero slider; missing names take defaults.
  nlohmann::json to_json(const std::vector<float>& shape) const;
  /// Throws InvalidInputError naming an unknown parameter or an out-of-range value.
  std::vector<float> from_json(const nlohmann::json& json) const;

 private:
  std::vector<std::string> names_;
  std::vector<std::string> macro_names_;
  std::vector<TargetRule> rules_;
};

}  // namespace skinpose
