#pragma once
/// \file pair_generator.h
/// Training and test pairs, the seed paper's protocol: source = (shape a, pose p),
/// reference = (shape b, pose q), ground-truth target = (shape a, pose q). Source and
/// reference vertex orders are permuted independently (the target follows the source's);
/// optional Gaussian noise on the inputs. Pair i depends only on (seed, i), so any thread
/// count, order or shard gives identical pairs.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "skinpose/body/body_model.h"
#include "skinpose/body/pose_sampler.h"
#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/rig.h"

namespace skinpose {

struct PairGeneratorOptions {
  /// The sampler's ranges; its yaw is applied by the generator to every pose, whatever its
  /// source, with the tilt below.
  PoseSamplerOptions poses;
  /// Random tilt of the whole body about a horizontal axis, up to ± this many degrees.
  float max_tilt_degrees = 0.0f;
  /// Probability that a body is turned round (180° about the vertical, on top of the yaw),
  /// so that training sees bodies that face away from the file's front, as real files and
  /// the held-out clips do. 0 draws nothing, so older sets keep their bytes.
  double turn_around_probability = 0.0;
  /// Probability that a pose comes from the body model's pose library (when it has one),
  /// mirrored half of the time, instead of the sampler.
  double library_probability = 0.15;
  /// Take library poses from the body's held-out poses, which training never sees (the
  /// native test protocol), instead of its training library.
  bool held_out_library = false;
  /// Probability that a library pose has its limbs recombined: each of its five limb groups
  /// (the arms, the legs, the trunk with the head) is, with probability 1/2, taken from
  /// another library pose or the sampler.
  double limb_recombination = 0.0;
  /// Draw shapes from the body's held-out part of its shape space (BodyModel::
  /// sample_held_out_shape; the quadruped's held-out species).
  bool held_out_shapes = false;
  /// Probability that a pose comes from motion capture (body/mocap_poses.h: the training
  /// clips, or the tuning clips where `held_out_library`), mirrored half of the time; drawn
  /// before the library. A human body only; 0 or no poses draws nothing, so older sets keep
  /// their bytes.
  double mocap_probability = 0.0;
  std::shared_ptr<const std::vector<Pose>> mocap_poses;
  /// Probability of an extreme anatomical pose (anatomical_poses.h), jittered by ±8°.
  double anatomical_probability = 0.0;
  /// Probability that a pair is posed by the body model's own full rig (MakeHuman's 163
  /// bones, BodyModel::posed_natively) instead of the 24-joint LBS, each fine bone turned
  /// at random by up to `bone_perturbation_degrees` (the reference's turns carry over to
  /// the target).
  double native_probability = 0.0;
  float bone_perturbation_degrees = 0.0f;
  /// Probability of a self pair: the reference is the source itself (the target is the
  /// source); and of the source's own body in another pose as the reference.
  double identical_pair_probability = 0.0;
  double same_body_probability = 0.0;
  bool permute_vertices = true;
  /// Standard deviation (meters) of Gaussian noise added to source and reference vertices.
  float input_noise = 0.0f;
  /// Probability that a body is restyled (body/proportions.h: its parts scaled by up to
  /// `stylised_max_scale`, a human head by up to its square, a quadruped's tail down to
  /// its inverse square), as stylised characters are built and as animals vary.
  /// 0 draws nothing, so older sets keep their bytes.
  double stylised_probability = 0.0;
  float stylised_max_scale = 1.6f;
  /// Restyled bodies' limbs thickened or thinned apart from their length, within
  /// [1/√T, T] of this T (sample_proportions); 1 draws nothing, so older sets keep their bytes.
  float stylised_max_thickness = 1.0f;
  /// Each pair's meshes (and rigs) midpoint-subdivided this many times after generating:
  /// a body of a few hundred vertices then reaches the networks as prepare_mesh brings a
  /// low-poly file to them (infer/facing.h), its flat faces split, not smoothed; or very fine
  /// test meshes (the resolution sweep).
  int midpoint_subdivisions = 0;
};

/// The two ways pairs are made (docs/design.md §12): our generator's training distribution, and the
/// native protocol that judges from outside it (MakeHuman's own skinning, held-out BVH and
/// extreme anatomical poses, per-bone perturbations).
PairGeneratorOptions native_protocol_options();

/// The parameters of one generated body.
struct BodyParameters {
  std::vector<float> shape;
  Pose pose;  ///< the skeleton's pose (before per-bone perturbation, for a natively posed pair)
  /// where the pose came from: "sampler", "library", "library, recombined" or an
  /// anatomical class ("lying", …), for breakdowns of the error by pose
  std::string pose_source;
  /// the joint scales of a restyled body (body/proportions.h); empty for the model's own
  std::vector<float> proportions;
  /// its limbs' thickness (Proportions::thickness); empty where none was drawn
  std::vector<float> thickness;
};

struct TrainingPair {
  std::uint64_t index = 0;
  bool native = false;                  ///< posed by the body's own full rig
  BodyParameters source_parameters;     ///< shape a, pose p
  BodyParameters reference_parameters;  ///< shape b, pose q
  Mesh source;                          ///< permuted, noisy
  Mesh reference;                       ///< permuted independently, noisy
  Mesh target;                          ///< shape a in pose q, in the source's vertex order
  Rig source_rig;                       ///< ground truth: shape a's joints in pose p, source order
  Rig reference_rig;                    ///< ground truth: shape b's joints in pose q, reference order
  /// source_order[i]: the body-model vertex that source vertex i is (likewise reference);
  /// −1 for a vertex midpoint subdivision added
  std::vector<std::int32_t> source_order;
  std::vector<std::int32_t> reference_order;
};

/// The pair with source, reference, target and both rigs midpoint-subdivided once; the target
/// shares the source's topology, so it splits the same edges.
void subdivide_pair(TrainingPair& pair);

/// A reference motion for sequence transfer: one reference body moving smoothly through key
/// poses, the source body to pose, and the ground truth (the source in every frame's pose).
struct Motion {
  Mesh source;                 ///< shape a in a sampled pose
  std::vector<Mesh> frames;    ///< shape b, one mesh per frame, one vertex order throughout
  std::vector<Mesh> targets;   ///< shape a in each frame's pose, source vertex order
};

class PairGenerator {
 public:
  PairGenerator(std::shared_ptr<const BodyModel> body, PairGeneratorOptions options = {});

  const BodyModel& body() const { return *body_; }
  const PairGeneratorOptions& options() const { return options_; }

  /// Pair `index` of the stream `seed`.
  TrainingPair generate(std::uint64_t seed, std::uint64_t index) const;
  /// Pairs first .. first+count-1 of the stream, made on `threads` threads.
  std::vector<TrainingPair> generate_batch(std::uint64_t seed, std::uint64_t first, int count, int threads) const;
  /// A motion of `frames` frames through `keys` sampled poses (each joint's rotation
  /// slerped between consecutive keys with smoothstep easing), from the stream `seed`.
  Motion generate_motion(std::uint64_t seed, int frames, int keys = 4) const;

 private:
  /// The body posed (natively with the turns drawn from `turns`) and re-grounded: its
  /// lowest point stays at the rest pose's height.
  PosedBody posed_on_ground(const ShapedBody& body, const Pose& pose, Random* turns = nullptr) const;
  /// A pose from the sampler, the library or an anatomical class; `source` names which.
  Pose sample_pose(Random& random, std::string* source = nullptr) const;
  Pose library_pose(Random& random) const;
  std::vector<float> sample_shape(Random& random) const;
  /// The body restyled with probability stylised_probability where it is restylable and its
  /// skeleton has parts to scale (its scales kept in `parameters`).
  ShapedBody restyled_at_times(ShapedBody body, Random& random, BodyParameters& parameters) const;

  std::shared_ptr<const BodyModel> body_;
  PairGeneratorOptions options_;
  PoseSampler poses_;
};

}  // namespace skinpose
