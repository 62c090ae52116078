#pragma once
/// \file quadruped_skeleton.h
/// The procedural quadruped's skeleton and proportions (issue 17): pelvis, a spine of four,
/// a neck of two, a head with a jaw and two ears, four legs of four segments and a tail of
/// five. Its proportions blend five species (horse, dog, cat, cow, deer) and six free
/// factors, so a shape is a point in a continuous space rather than one of five animals.
/// Rest conventions as every skeleton's (skeleton.h): meters, Y up, head towards +Z, left
/// at +X, hooves on y = 0, legs straight down.

#include <array>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "skinpose/rig/skeleton.h"
#include "skinpose/mesh/bone_weights.h"
#include "skinpose/mesh/mesh.h"
#include "skinpose/util/random.h"

namespace skinpose {

const Skeleton& quadruped_skeleton();

enum class Species { horse, dog, cat, cow, deer };
inline constexpr int kSpeciesCount = 5;
std::string_view species_name(Species species);

/// A shape: the species' blend weights (summing to 1), then the log-scale factors of the
/// overall size, the legs, the neck, the tail, the girth and the head.
inline constexpr int kQuadrupedShapeSize = kSpeciesCount + 6;
using QuadrupedShape = std::array<float, kQuadrupedShapeSize>;

/// Training shapes blend one or two of horse, dog, cat and cow; held-out shapes are mostly
/// deer (0.6 to 1), which training never draws. The factors are within ±15 %.
QuadrupedShape sample_quadruped_shape(Random& random, bool held_out);
/// Every species alike, every factor 1: the shape the template surface is made at.
QuadrupedShape mean_quadruped_shape();

/// The rest skeleton of a shape, and around it the body's volume: each joint's bone runs from
/// the joint to the end of its segment (its main child, or a tip), with a radius at each end.
struct QuadrupedFrame {
  JointPositions joints;              ///< [J,3]
  std::vector<Bone> bones;            ///< [J]
  std::vector<Eigen::Vector2f> radii; ///< [J] radius at the start and at the end
  /// [J] sideways (x) thickness as a share of the radius: trunks and heads are narrower
  /// than they are tall
  std::vector<float> widths;
};

QuadrupedFrame quadruped_frame(const QuadrupedShape& shape);

/// The body's signed field at `point` (negative inside): a smooth union of the frame's
/// tapered capsules. Its zero set is the template surface (body/quadruped_body.h).
float quadruped_field(const QuadrupedFrame& frame, const Eigen::Vector3f& point);

}  // namespace skinpose
