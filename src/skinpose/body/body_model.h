#pragma once
/// \file body_model.h
/// What the pair generator needs of a parametric body (MakeHuman, SMPL, SMAL, the procedural
/// quadruped): its skeleton, shapes to sample, a rest mesh and joints per shape, fixed
/// skinning weights, and posing.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "skinpose/body/pose.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/util/random.h"

namespace skinpose {

/// One body shape at rest, in meters, Y up, facing +Z.
struct ShapedBody {
  Vertices vertices;      ///< [V,3] at the model's resolution
  JointPositions joints;  ///< [J,3] rest joints of this shape
  /// [B,3] rest heads of the bones of the model's own full rig (MakeHuman: 163), in the
  /// order its native skinning uses; empty for a model without one
  Vertices bone_heads;
};

/// A shaped body in a pose.
struct PosedBody {
  Vertices vertices;      ///< [V,3]
  JointPositions joints;  ///< [J,3] posed joint positions
};

class BodyModel {
 public:
  virtual ~BodyModel() = default;

  /// "makehuman:DIR (2000 of 13380 vertices)": for manifests and logs.
  virtual std::string description() const = 0;

  /// The skeleton its poses, joints and weights refer to.
  virtual const Skeleton& skeleton() const = 0;

  /// triangles [F,3] over the model's V vertices
  virtual const Triangles& triangles() const = 0;
  /// Skinning weights over the skeleton's joints, at most 4 per vertex, rows summing to 1
  ///   vertex_joints / vertex_weights [V,4]
  virtual const JointIndices& vertex_joints() const = 0;
  virtual const JointWeights& vertex_weights() const = 0;
  int vertex_count() const { return static_cast<int>(vertex_weights().rows()); }

  /// Shape parameters: a small vector that round-trips through JSON.
  virtual std::vector<float> sample_shape(Random& random) const = 0;
  /// A shape from the part of the shape space that training never draws (the quadruped's
  /// held-out species); by default the same as sample_shape.
  virtual std::vector<float> sample_held_out_shape(Random& random) const { return sample_shape(random); }
  virtual nlohmann::json shape_to_json(const std::vector<float>& shape) const = 0;
  virtual std::vector<float> shape_from_json(const nlohmann::json& json) const = 0;

  virtual ShapedBody shaped(const std::vector<float>& shape) const = 0;
  /// The body posed by LBS (plus pose-dependent corrections where the model has them).
  virtual PosedBody posed(const ShapedBody& body, const Pose& pose) const = 0;

  /// The body posed by the model's own full rig where it has one (MakeHuman: all 163 bones
  /// with their own weights, docs/design.md §12), every fine bone turned at random by up to
  /// `perturbation_degrees`; a model without one poses by posed().
  virtual PosedBody posed_natively(const ShapedBody& body, const Pose& pose, float perturbation_degrees, Random& random) const;
  virtual bool has_native_skinning() const { return false; }
  /// Whether the body may be restyled (body/proportions.h: its parts scaled about their joints).
  virtual bool restylable() const { return true; }

  /// A body with a pose space of its own (the quadruped: gaits, lying, rearing, …) draws a
  /// pose from it here (from its held-out part when `held_out`) and names where it came from
  /// in `source`; nullopt (the default): the pair generator's human sources.
  virtual std::optional<Pose> sample_own_pose(Random& random, bool held_out, std::string* source) const;

  /// Poses that come with the model for training (MakeHuman's BVH files less the held-out
  /// ones); empty when it has none.
  virtual const std::vector<Pose>& pose_library() const;
  /// Poses that come with the model but that training never uses: the native test
  /// protocol's (docs/training_data.md lists them).
  virtual const std::vector<Pose>& held_out_poses() const;

  /// The ground-truth rig: the skeleton's joints at `joints` [J,3] (rest or posed) with the
  /// model's weights.
  Rig rig(const JointPositions& joints) const;
};

/// The network resolution bodies are generated at unless told otherwise (chosen in
/// docs/network_resolution.md).
inline constexpr int kDefaultNetworkVertexCount = 2000;

/// `makehuman`, `makehuman:DIR` or `smpl:FILE.npz`, at `vertices` network resolution
/// (0: the model's full resolution). `subset_seed` 0 simplifies the rest mesh as it is (the
/// networks' own subset); any other seed simplifies a copy jittered by that seed, so each
/// seed gives another vertex subset of about the same count (MakeHuman; SMPL keeps its one
/// subset). `quadruped` is the procedural quadruped (quadruped_body.h). `boxes:BODY` and
/// `fine-boxes:BODY` rebuild BODY (default makehuman) from boxes (box_figure.h), about
/// `vertices` in all. `artist:FILE` is a skinned character's own mesh (artist_body.h).
/// Throws InvalidInputError for an unknown kind.
std::unique_ptr<BodyModel> open_body_model(const std::string& spec, int vertices, std::uint64_t subset_seed = 0);

}  // namespace skinpose
