#pragma once
/// \file pair_generator.h
/// Training and test pairs, the seed paper's protocol: source = (shape a, pose p),
/// reference = (shape b, pose q), ground-truth target = (shape a, pose q). Source and
/// reference vertex orders are permuted independently (the target follows the source's);
/// optional Gaussian noise on the inputs. Pair i depends only on (seed, i), so any thread
/// count, order or shard gives identical pairs.

#include <cstdint>
#include <memory>
#include <vector>

#include "skinpose/body/body_model.h"
#include "skinpose/body/pose_sampler.h"
#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/rig.h"

namespace skinpose {

struct PairGeneratorOptions {
  PoseSamplerOptions poses;
  /// Probability that a pose comes from the body model's pose library (when it has one),
  /// mirrored half of the time, instead of the sampler.
  double library_probability = 0.15;
  bool permute_vertices = true;
  /// Standard deviation (meters) of Gaussian noise added to source and reference vertices.
  float input_noise = 0.0f;
};

/// The parameters of one generated body.
struct BodyParameters {
  std::vector<float> shape;
  Pose pose;
};

struct TrainingPair {
  std::uint64_t index = 0;
  BodyParameters source_parameters;     ///< shape a, pose p
  BodyParameters reference_parameters;  ///< shape b, pose q
  Mesh source;                          ///< permuted, noisy
  Mesh reference;                       ///< permuted independently, noisy
  Mesh target;                          ///< shape a in pose q, in the source's vertex order
  Rig source_rig;                       ///< ground truth: shape a's joints in pose p, source order
  Rig reference_rig;                    ///< ground truth: shape b's joints in pose q, reference order
  /// source_order[i]: the body-model vertex that source vertex i is (likewise reference)
  std::vector<std::int32_t> source_order;
  std::vector<std::int32_t> reference_order;
};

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
  /// The body posed and re-grounded: its lowest point stays at the rest pose's height.
  PosedBody posed_on_ground(const ShapedBody& body, const Pose& pose) const;
  Pose sample_pose(Random& random) const;

  std::shared_ptr<const BodyModel> body_;
  PairGeneratorOptions options_;
  PoseSampler poses_;
};

}  // namespace skinpose
