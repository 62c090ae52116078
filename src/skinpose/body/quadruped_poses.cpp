#include "skinpose/body/quadruped_poses.h"

#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "skinpose/body/quadruped_skeleton.h"

namespace skinpose {

namespace {

constexpr double kPi = std::numbers::pi;

/// Euler angles per joint, left and centre given, the right mirrored (y and z negated).
class Angles {
 public:
  Angles() : degrees_(static_cast<std::size_t>(quadruped_skeleton().joint_count()), Eigen::Vector3f::Zero()) {}

  /// Adds to a joint; a left joint's mirror gets the mirrored angles when `both_sides`.
  void add(std::string_view joint, const Eigen::Vector3f& angles, bool both_sides = true) {
    const Skeleton& skeleton = quadruped_skeleton();
    const int j = skeleton.index(joint);
    degrees_[static_cast<std::size_t>(j)] += angles;
    const int mirror = skeleton.mirrored(j);
    if (both_sides && mirror != j) degrees_[static_cast<std::size_t>(mirror)] += Eigen::Vector3f(angles.x(), -angles.y(), -angles.z());
  }
  void jitter(Random& random, float degrees) {
    for (std::size_t j = 1; j < degrees_.size(); ++j) {
      for (int axis = 0; axis < 3; ++axis) degrees_[j][axis] += static_cast<float>(random.uniform(-1.0, 1.0)) * degrees;
    }
  }
  Pose pose() const {
    Pose pose = Pose::rest(static_cast<int>(degrees_.size()));
    for (std::size_t j = 0; j < degrees_.size(); ++j) pose.rotations[j] = rotation_from_euler_degrees(degrees_[j]);
    return pose;
  }

 private:
  std::vector<Eigen::Vector3f> degrees_;
};

struct GaitShape {
  std::array<double, 4> offsets;  ///< phase of left front, right front, left back, right back
  double duty;                    ///< share of the cycle a foot is on the ground
  float sweep, fold;              ///< degrees: the upper leg's sweep and the lower joints' fold in swing
  float spine;                    ///< degrees: the back's flexion (the gallop's)
};

GaitShape gait_shape(Gait gait) {
  switch (gait) {
    case Gait::walk: return {{0.25, 0.75, 0.0, 0.5}, 0.65, 18, 50, 2};
    case Gait::trot: return {{0.0, 0.5, 0.5, 0.0}, 0.5, 25, 70, 3};
    case Gait::canter: return {{0.66, 0.33, 0.33, 0.0}, 0.45, 32, 80, 6};
    case Gait::gallop: return {{0.55, 0.65, 0.0, 0.1}, 0.4, 40, 95, 10};
  }
  return {};
}

void add_leg(Angles& angles, const std::string& side, bool front, double phase, const GaitShape& shape) {
  double sweep = 0.0, fold = 0.0;
  if (phase < shape.duty) {
    sweep = shape.sweep * (2.0 * phase / shape.duty - 1.0);  // forward (−) at touch-down, back (+) at lift-off
  } else {
    const double u = (phase - shape.duty) / (1.0 - shape.duty);
    sweep = shape.sweep * std::cos(kPi * u);
    fold = shape.fold * std::sin(kPi * u);
  }
  const auto f = static_cast<float>(fold);
  const std::string leg = fmt::format("{}_{}_", side, front ? "front" : "back");
  angles.add(leg + "leg1", {static_cast<float>(sweep), 0, 0}, false);
  if (front) {
    angles.add(leg + "leg2", {-0.4f * f, 0, 0}, false);
    angles.add(leg + "leg3", {f, 0, 0}, false);
    angles.add(leg + "foot", {0.5f * f, 0, 0}, false);
  } else {
    angles.add(leg + "leg2", {0.5f * f, 0, 0}, false);
    angles.add(leg + "leg3", {-0.8f * f, 0, 0}, false);
    angles.add(leg + "foot", {0.5f * f, 0, 0}, false);
  }
}

Angles gait_angles(Gait gait, double phase) {
  const GaitShape shape = gait_shape(gait);
  Angles angles;
  int leg = 0;
  for (const bool front : {true, false}) {
    for (const char* side : {"left", "right"}) {
      const double own = std::fmod(phase + shape.offsets[static_cast<std::size_t>(leg++)], 1.0);
      add_leg(angles, side, front, own, shape);
    }
  }
  const float wave = static_cast<float>(std::sin(2.0 * kPi * phase));
  for (const char* spine : {"spine2", "spine3"}) angles.add(spine, {shape.spine * wave, 0, 0});
  angles.add("neck1", {4.0f * wave, 0, 0});
  angles.add("tail1", {-6.0f * wave, 0, 0});
  return angles;
}

/// The static classes, left and centre joints.
Angles lying() {
  Angles a;
  a.add("left_front_leg1", {10, 0, 0});
  a.add("left_front_leg2", {-70, 0, 0});
  a.add("left_front_leg3", {150, 0, 0});
  a.add("left_front_foot", {30, 0, 0});
  a.add("left_back_leg1", {-50, 0, 10});
  a.add("left_back_leg2", {100, 0, 0});
  a.add("left_back_leg3", {-110, 0, 0});
  a.add("left_back_foot", {20, 0, 0});
  a.add("neck1", {-10, 0, 0});
  return a;
}

Angles lying_on_side(Random& random) {
  Angles a;
  a.add("pelvis", {0, 0, random.chance(0.5) ? 80.0f : -80.0f});
  a.add("left_front_leg1", {-20, 0, 0});
  a.add("left_front_leg3", {30, 0, 0});
  a.add("left_back_leg1", {-15, 0, 0});
  a.add("left_back_leg2", {20, 0, 0});
  a.add("left_back_leg3", {-20, 0, 0});
  a.add("neck1", {-15, 0, 0});
  return a;
}

Angles sitting() {
  Angles a;
  a.add("pelvis", {-40, 0, 0});
  a.add("left_back_leg1", {-40, 0, 8});
  a.add("left_back_leg2", {140, 0, 0});
  a.add("left_back_leg3", {-120, 0, 0});
  a.add("left_back_foot", {55, 0, 0});
  a.add("left_front_leg1", {40, 0, 0});
  a.add("neck1", {20, 0, 0});
  a.add("tail1", {-30, 0, 0});
  return a;
}

Angles rearing() {
  Angles a;
  a.add("pelvis", {-55, 0, 0});
  a.add("left_back_leg1", {45, 0, 0});
  a.add("left_back_leg2", {20, 0, 0});
  a.add("left_back_leg3", {-25, 0, 0});
  a.add("left_front_leg1", {-30, 0, 0});
  a.add("left_front_leg2", {-50, 0, 0});
  a.add("left_front_leg3", {115, 0, 0});
  a.add("left_front_foot", {40, 0, 0});
  a.add("neck1", {30, 0, 0});
  a.add("neck2", {10, 0, 0});
  return a;
}

/// Head, tail and mouth on top of any pose.
void add_head_and_tail(Angles& angles, Random& random) {
  const auto within = [&](float degrees) { return static_cast<float>(random.uniform(-degrees, degrees)); };
  angles.add("neck1", {within(15), within(20), 0});
  angles.add("neck2", {within(10), within(15), 0});
  angles.add("head", {within(20), within(20), within(10)});
  for (int t = 1; t <= 5; ++t) angles.add(fmt::format("tail{}", t), {within(12), within(15), 0});
  angles.add("left_ear", {within(20), within(20), within(15)}, false);
  angles.add("right_ear", {within(20), within(20), within(15)}, false);
  if (random.chance(0.3)) angles.add("jaw", {static_cast<float>(random.uniform(10.0, 35.0)), 0, 0});
}

}  // namespace

const std::vector<NamedJointRange>& quadruped_joint_ranges() {
  static const std::vector<NamedJointRange> ranges = [] {
    std::vector<NamedJointRange> out = {
        {"neck1", {-35, -30, -10}, {35, 30, 10}},
        {"neck2", {-25, -25, -10}, {25, 25, 10}},
        {"head", {-35, -25, -20}, {35, 25, 20}},
        {"jaw", {0, 0, 0}, {30, 0, 0}},
        {"left_ear", {-30, -30, -30}, {30, 30, 30}},
        {"left_front_leg1", {-45, -10, -10}, {35, 10, 20}},
        {"left_front_leg2", {-60, -5, -5}, {10, 5, 5}},
        {"left_front_leg3", {-5, 0, 0}, {110, 0, 0}},
        {"left_front_foot", {-30, 0, 0}, {70, 0, 0}},
        {"left_back_leg1", {-50, -10, -10}, {35, 10, 20}},
        {"left_back_leg2", {-10, 0, 0}, {80, 0, 0}},
        {"left_back_leg3", {-90, 0, 0}, {10, 0, 0}},
        {"left_back_foot", {-30, 0, 0}, {70, 0, 0}},
    };
    for (int s = 1; s <= 4; ++s) out.push_back({fmt::format("spine{}", s), {-8, -10, -6}, {8, 10, 6}});
    for (int t = 1; t <= 5; ++t) out.push_back({fmt::format("tail{}", t), {-30, -30, 0}, {30, 30, 0}});
    return out;
  }();
  return ranges;
}

Pose gait_pose(Gait gait, double phase) { return gait_angles(gait, phase - std::floor(phase)).pose(); }

Pose sample_quadruped_pose(Random& random, bool held_out, std::string* source) {
  const auto name = [&](std::string_view what) {
    if (source != nullptr) *source = std::string(what);
  };
  const double draw = random.uniform(0.0, 1.0);
  Angles angles;
  if (held_out && draw < 0.6) {
    angles = gait_angles(Gait::gallop, random.uniform(0.0, 1.0));
    name("gallop");
  } else if (!held_out && draw < 0.25) {
    static const PoseSampler sampler(quadruped_skeleton(), quadruped_joint_ranges());
    name("random");
    return sampler.sample(random);
  } else if (!held_out && draw < 0.6) {
    const auto gait = static_cast<Gait>(random.below(3));  // walk, trot or canter
    angles = gait_angles(gait, random.uniform(0.0, 1.0));
    name(gait == Gait::walk ? "walk" : gait == Gait::trot ? "trot" : "canter");
  } else {
    const std::size_t which = random.below(4);
    angles = which == 0 ? lying() : which == 1 ? lying_on_side(random) : which == 2 ? sitting() : rearing();
    angles.jitter(random, held_out ? 10.0f : 7.0f);
    name(std::array<std::string_view, 4>{"lying", "lying on its side", "sitting", "rearing"}[which]);
  }
  add_head_and_tail(angles, random);
  return angles.pose();
}

}  // namespace skinpose
