#pragma once
/// \file body_plan.h
/// What a file's own skeleton says its body is, from the joint names, so that a model for one
/// body plan refuses a mesh of another that it can tell apart: a human model and a skeleton
/// with hooves, paws or hind legs (or a tail and front legs), a four-legged model and one
/// with fingers. A file without a skin, or whose names say both or neither, passes: the
/// networks cannot know.

#include <optional>
#include <string>

#include "skinpose/forward/network_config.h"
#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/mesh.h"

namespace skinpose {

enum class BodyPlan { biped, quadruped };

/// The body plan of a skeleton family: "human" is a biped, every other family ("quadruped",
/// "smal") four-legged.
BodyPlan body_plan(const Skeleton& skeleton);

/// The plan the joint names show, and the names that show it ("tail, left_hind_leg").
struct NamedPlan {
  BodyPlan plan;
  std::string evidence;
};
std::optional<NamedPlan> body_plan_from_names(const Skin& skin);

/// `options` for the bodies of a plan: the areas that tell their units, and the stance that
/// tells their front from their shape (the rest of `options` as given).
FrameOptions with_body_plan(FrameOptions options, BodyPlan plan);
/// The same for the plan of the model `config` describes.
FrameOptions with_body_plan(FrameOptions options, const NetworkConfig& config);

/// Throws InvalidInputError ("NAME: its skeleton is a four-legged animal's (tail, …); the
/// model rigs bipeds (human (24 joints))") when the mesh's skin shows another plan than the
/// model's skeleton.
void require_body_plan(const Mesh& mesh, const NetworkConfig& config, const std::string& name);

}  // namespace skinpose
