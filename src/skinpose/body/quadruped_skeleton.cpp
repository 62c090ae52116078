#include "skinpose/body/quadruped_skeleton.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {

namespace {

/// Lengths in trunk lengths (pelvis to withers), angles in degrees, but the trunk itself.
struct Proportions {
  float trunk;                       ///< meters
  float chest, pelvis, belly;        ///< radii; belly scales the mid-trunk
  float neck, neck_pitch, neck_radius;
  float head, head_pitch, head_radius, jaw, ear;
  std::array<float, 4> front, hind;  ///< segment lengths, top to hoof
  float leg_radius;
  float tail, tail_droop, tail_radius;
};

// Rough adult builds (withers heights about: horse 1.5 m, dog 0.6, cat 0.4 — a large cat, so
// that every species is big enough for the networks' scale —, cow 1.3, deer 1.1).
constexpr std::array<Proportions, kSpeciesCount> kSpecies = {{
    {1.00f, 0.30f, 0.28f, 1.05f, 0.75f, 50, 0.13f, 0.55f, 45, 0.11f, 0.38f, 0.14f, {0.30f, 0.38f, 0.30f, 0.12f}, {0.42f, 0.36f, 0.28f, 0.12f}, 0.055f, 0.55f, 60, 0.05f},
    {0.55f, 0.26f, 0.20f, 0.95f, 0.45f, 40, 0.14f, 0.45f, 15, 0.14f, 0.30f, 0.16f, {0.22f, 0.26f, 0.14f, 0.08f}, {0.28f, 0.28f, 0.16f, 0.08f}, 0.055f, 0.55f, 30, 0.045f},
    {0.45f, 0.22f, 0.20f, 1.00f, 0.30f, 35, 0.15f, 0.35f, 10, 0.17f, 0.18f, 0.12f, {0.20f, 0.24f, 0.10f, 0.07f}, {0.26f, 0.28f, 0.16f, 0.07f}, 0.050f, 1.00f, 45, 0.035f},
    {1.15f, 0.36f, 0.33f, 1.25f, 0.45f, 20, 0.18f, 0.45f, 40, 0.13f, 0.30f, 0.12f, {0.25f, 0.28f, 0.20f, 0.10f}, {0.32f, 0.30f, 0.24f, 0.10f}, 0.060f, 0.70f, 80, 0.030f},
    {0.80f, 0.26f, 0.23f, 1.00f, 0.60f, 55, 0.10f, 0.40f, 35, 0.10f, 0.28f, 0.20f, {0.30f, 0.40f, 0.35f, 0.12f}, {0.40f, 0.42f, 0.42f, 0.12f}, 0.040f, 0.18f, 30, 0.050f},
}};

constexpr float kFactorRange = 0.15f;  ///< the free factors: ±15 % (log-uniform)

Proportions blended(const QuadrupedShape& shape) {
  Proportions out{};
  float total = 0.0f;
  for (int s = 0; s < kSpeciesCount; ++s) total += std::max(0.0f, shape[static_cast<std::size_t>(s)]);
  if (!(total > 0.0f) || !std::isfinite(total)) throw InvalidInputError("quadruped shape: the species weights must be non-negative and not all 0");
  const auto mix = [&](auto field) {
    float value = 0.0f;
    for (int s = 0; s < kSpeciesCount; ++s) value += std::max(0.0f, shape[static_cast<std::size_t>(s)]) / total * field(kSpecies[static_cast<std::size_t>(s)]);
    return value;
  };
  out.trunk = mix([](const Proportions& p) { return p.trunk; });
  out.chest = mix([](const Proportions& p) { return p.chest; });
  out.pelvis = mix([](const Proportions& p) { return p.pelvis; });
  out.belly = mix([](const Proportions& p) { return p.belly; });
  out.neck = mix([](const Proportions& p) { return p.neck; });
  out.neck_pitch = mix([](const Proportions& p) { return p.neck_pitch; });
  out.neck_radius = mix([](const Proportions& p) { return p.neck_radius; });
  out.head = mix([](const Proportions& p) { return p.head; });
  out.head_pitch = mix([](const Proportions& p) { return p.head_pitch; });
  out.head_radius = mix([](const Proportions& p) { return p.head_radius; });
  out.jaw = mix([](const Proportions& p) { return p.jaw; });
  out.ear = mix([](const Proportions& p) { return p.ear; });
  for (std::size_t i = 0; i < 4; ++i) {
    out.front[i] = mix([i](const Proportions& p) { return p.front[i]; });
    out.hind[i] = mix([i](const Proportions& p) { return p.hind[i]; });
  }
  out.leg_radius = mix([](const Proportions& p) { return p.leg_radius; });
  out.tail = mix([](const Proportions& p) { return p.tail; });
  out.tail_droop = mix([](const Proportions& p) { return p.tail_droop; });
  out.tail_radius = mix([](const Proportions& p) { return p.tail_radius; });

  const auto factor = [&](int i) {
    const float f = shape[static_cast<std::size_t>(kSpeciesCount + i)];
    if (!std::isfinite(f) || f < 0.5f || f > 2.0f) throw InvalidInputError("quadruped shape: a factor outside 0.5–2");
    return f;
  };
  out.trunk *= factor(0);
  for (float& segment : out.front) segment *= factor(1);
  for (float& segment : out.hind) segment *= factor(1);
  out.neck *= factor(2);
  out.tail *= factor(3);
  out.chest *= factor(4), out.pelvis *= factor(4), out.leg_radius *= std::sqrt(factor(4));
  out.head *= factor(5), out.head_radius *= factor(5), out.jaw *= factor(5), out.ear *= factor(5);
  return out;
}

Eigen::Vector3f pitched(float degrees, float forward_sign = 1.0f) {
  const float a = degrees * std::numbers::pi_v<float> / 180.0f;
  return {0.0f, std::sin(a), forward_sign * std::cos(a)};
}

}  // namespace

const Skeleton& quadruped_skeleton() {
  static const Skeleton skeleton = [] {
    std::vector<std::string> names = {"pelvis", "spine1", "spine2", "spine3", "spine4", "neck1", "neck2", "head", "jaw", "left_ear", "right_ear"};
    std::vector<int> parents = {-1, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7};
    for (const char* end : {"front", "back"}) {
      for (const char* side : {"left", "right"}) {
        const int top = static_cast<int>(names.size());
        for (const char* segment : {"leg1", "leg2", "leg3", "foot"}) {
          parents.push_back(names.size() == static_cast<std::size_t>(top) ? (std::string_view(end) == "front" ? 4 : 0) : static_cast<int>(names.size()) - 1);
          names.push_back(fmt::format("{}_{}_{}", side, end, segment));
        }
      }
    }
    for (int t = 1; t <= 5; ++t) {
      parents.push_back(t == 1 ? 0 : static_cast<int>(names.size()) - 1);
      names.push_back(fmt::format("tail{}", t));
    }
    return Skeleton("quadruped", std::move(names), std::move(parents));
  }();
  return skeleton;
}

std::string_view species_name(Species species) {
  constexpr std::array<std::string_view, kSpeciesCount> names = {"horse", "dog", "cat", "cow", "deer"};
  return names[static_cast<std::size_t>(species)];
}

QuadrupedShape sample_quadruped_shape(Random& random, bool held_out) {
  QuadrupedShape shape{};
  constexpr int kTrainingSpecies = 4;  // deer is held out
  const int first = static_cast<int>(random.below(kTrainingSpecies));
  const int second = static_cast<int>(random.below(kTrainingSpecies));
  if (held_out) {
    const float deer = static_cast<float>(random.uniform(0.6, 1.0));
    shape[static_cast<std::size_t>(Species::deer)] = deer;
    shape[static_cast<std::size_t>(first)] += 1.0f - deer;
  } else {
    const float share = random.chance(0.4) ? 1.0f : static_cast<float>(random.uniform(0.0, 1.0));
    shape[static_cast<std::size_t>(first)] += share;
    shape[static_cast<std::size_t>(second)] += 1.0f - share;
  }
  for (int i = 0; i < 6; ++i) shape[static_cast<std::size_t>(kSpeciesCount + i)] = static_cast<float>(std::exp(random.uniform(-kFactorRange, kFactorRange)));
  return shape;
}

QuadrupedShape mean_quadruped_shape() {
  QuadrupedShape shape{};
  for (int s = 0; s < kSpeciesCount; ++s) shape[static_cast<std::size_t>(s)] = 1.0f / kSpeciesCount;
  for (int i = 0; i < 6; ++i) shape[static_cast<std::size_t>(kSpeciesCount + i)] = 1.0f;
  return shape;
}

QuadrupedFrame quadruped_frame(const QuadrupedShape& shape) {
  const Proportions p = blended(shape);
  const float T = p.trunk;
  const Skeleton& skeleton = quadruped_skeleton();
  const int J = skeleton.joint_count();
  QuadrupedFrame frame;
  frame.joints = JointPositions::Zero(J, 3);
  frame.bones.resize(static_cast<std::size_t>(J));
  frame.radii.resize(static_cast<std::size_t>(J));
  frame.widths.assign(static_cast<std::size_t>(J), 1.0f);
  const auto set = [&](std::string_view name, const Eigen::Vector3f& at) { frame.joints.row(skeleton.index(name)) = at.transpose(); };
  const auto at = [&](std::string_view name) -> Eigen::Vector3f { return frame.joints.row(skeleton.index(name)).transpose(); };
  const auto bone = [&](std::string_view name, const Eigen::Vector3f& end, float r0, float r1, float width = 1.0f) {
    const auto j = static_cast<std::size_t>(skeleton.index(name));
    frame.bones[j] = {at(name), end};
    frame.radii[j] = {r0, r1};
    frame.widths[j] = width;
  };
  float front_height = 0.0f, hind_height = 0.0f;
  for (std::size_t i = 0; i < 4; ++i) front_height += p.front[i] * T, hind_height += p.hind[i] * T;
  const float chest = p.chest * T, pelvis = p.pelvis * T, leg = p.leg_radius * T;

  // Trunk: the spine runs above the tops of the legs, from the pelvis back to the withers.
  const Eigen::Vector3f pelvis_at(0.0f, hind_height + 0.3f * pelvis, 0.0f), withers(0.0f, front_height + 0.4f * chest, T);
  set("pelvis", pelvis_at);
  for (int s = 1; s <= 4; ++s) set(fmt::format("spine{}", s), pelvis_at + (withers - pelvis_at) * (static_cast<float>(s) / 4.0f));
  const Eigen::Vector3f neck_base = withers + Eigen::Vector3f(0.0f, 0.35f * chest, 0.2f * chest);
  const Eigen::Vector3f neck_direction = pitched(p.neck_pitch);
  set("neck1", neck_base);
  set("neck2", neck_base + 0.5f * p.neck * T * neck_direction);
  set("head", neck_base + p.neck * T * neck_direction);
  const Eigen::Vector3f head_direction = pitched(-p.head_pitch);
  const float head = p.head * T, head_radius = p.head_radius * T;
  set("jaw", at("head") + 0.2f * head * head_direction - Eigen::Vector3f(0.0f, 0.45f * head_radius, 0.0f));
  for (const auto& [side, sign] : {std::pair{"left", 1.0f}, std::pair{"right", -1.0f}}) {
    set(fmt::format("{}_ear", side), at("head") + Eigen::Vector3f(sign * 0.55f * head_radius, 0.6f * head_radius, -0.1f * head));
    // Legs straight down from the shoulder and hip joints.
    for (const auto& [end, top, segments] : {std::tuple{"front", Eigen::Vector3f(sign * 0.55f * chest, front_height, T - 0.15f * chest), p.front},
                                             std::tuple{"back", Eigen::Vector3f(sign * 0.6f * pelvis, hind_height, 0.1f * pelvis), p.hind}}) {
      Eigen::Vector3f joint = top;
      const char* names[] = {"leg1", "leg2", "leg3", "foot"};
      for (std::size_t i = 0; i < 4; ++i) {
        set(fmt::format("{}_{}_{}", side, end, names[i]), joint);
        joint.y() -= segments[i] * T;
      }
    }
  }
  const Eigen::Vector3f tail_root = pelvis_at + Eigen::Vector3f(0.0f, 0.15f * pelvis, -0.75f * pelvis);
  const Eigen::Vector3f tail_direction = pitched(-p.tail_droop, -1.0f);
  for (int t = 1; t <= 5; ++t) set(fmt::format("tail{}", t), tail_root + (static_cast<float>(t - 1) / 5.0f) * p.tail * T * tail_direction);

  // Bones and their radii.
  const float belly = std::max(chest, pelvis) * p.belly;
  bone("pelvis", at("spine1"), pelvis, 0.5f * (pelvis + belly), 0.85f);
  bone("spine1", at("spine2"), 0.5f * (pelvis + belly), belly, 0.85f);
  bone("spine2", at("spine3"), belly, 0.5f * (belly + chest), 0.85f);
  bone("spine3", at("spine4"), 0.5f * (belly + chest), chest, 0.85f);
  const float neck_radius = p.neck_radius * T;
  bone("spine4", neck_base, chest, 0.5f * (chest + 1.3f * neck_radius), 0.8f);
  bone("neck1", at("neck2"), 1.2f * neck_radius, neck_radius, 0.8f);
  bone("neck2", at("head"), neck_radius, 0.9f * neck_radius, 0.8f);
  bone("head", at("head") + head * head_direction, head_radius, 0.55f * head_radius, 0.75f);
  bone("jaw", at("jaw") + p.jaw * T * head_direction - Eigen::Vector3f(0.0f, 0.1f * head_radius, 0.0f), 0.45f * head_radius, 0.3f * head_radius, 0.8f);
  const float ear = p.ear * T;
  for (const auto& [side, sign] : {std::pair{"left", 1.0f}, std::pair{"right", -1.0f}}) {
    const std::string name = fmt::format("{}_ear", side);
    bone(name, at(name) + ear * Eigen::Vector3f(sign * 0.35f, 1.0f, -0.3f).normalized(), 0.22f * ear, 0.08f * ear);
    for (const auto& [end, scale] : {std::pair{"front", Eigen::Vector4f(1.6f, 1.1f, 0.7f, 0.65f)}, std::pair{"back", Eigen::Vector4f(2.0f, 1.1f, 0.7f, 0.65f)}}) {
      const std::string prefix = fmt::format("{}_{}_", side, end);
      const Eigen::Vector4f next(1.1f, 0.8f, 0.6f, 0.8f);
      const char* names[] = {"leg1", "leg2", "leg3", "foot"};
      for (std::size_t i = 0; i < 4; ++i) {
        const std::string joint = prefix + names[i];
        const Eigen::Vector3f tip = i < 3 ? at(prefix + names[i + 1]) : Eigen::Vector3f(at(joint).x(), 0.75f * leg, at(joint).z() + 0.5f * leg);
        bone(joint, tip, scale[static_cast<Eigen::Index>(i)] * leg, next[static_cast<Eigen::Index>(i)] * leg);
      }
    }
  }
  const float tail_radius = p.tail_radius * T;
  for (int t = 1; t <= 5; ++t) {
    const std::string name = fmt::format("tail{}", t);
    const Eigen::Vector3f end = t < 5 ? at(fmt::format("tail{}", t + 1)) : Eigen::Vector3f(tail_root + p.tail * T * tail_direction);
    bone(name, end, tail_radius * (1.0f - 0.12f * static_cast<float>(t - 1)), tail_radius * (1.0f - 0.12f * static_cast<float>(t)));
  }
  return frame;
}

float quadruped_field(const QuadrupedFrame& frame, const Eigen::Vector3f& point) {
  // Polynomial smooth minimum of the capsules' distances, blending over a width k: joints
  // fill out instead of pinching where two capsules meet.
  float result = std::numeric_limits<float>::infinity();
  for (std::size_t b = 0; b < frame.bones.size(); ++b) {
    const Bone& bone = frame.bones[b];
    const Eigen::Vector3f axis = bone.end - bone.start;
    const float length2 = axis.squaredNorm();
    const float t = length2 > 0.0f ? std::clamp((point - bone.start).dot(axis) / length2, 0.0f, 1.0f) : 0.0f;
    Eigen::Vector3f offset = point - (bone.start + t * axis);
    offset.x() /= frame.widths[b];
    const float radius = frame.radii[b][0] + t * (frame.radii[b][1] - frame.radii[b][0]);
    const float distance = offset.norm() - radius;
    const float k = 0.5f * radius;
    if (!std::isfinite(result)) {
      result = distance;
      continue;
    }
    const float h = std::max(k - std::abs(result - distance), 0.0f) / k;
    result = std::min(result, distance) - h * h * k * 0.25f;
  }
  return result;
}

}  // namespace skinpose
