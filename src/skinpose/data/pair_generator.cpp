#include "skinpose/data/pair_generator.h"

#include <numeric>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/body/anatomical_poses.h"
#include "skinpose/body/proportions.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/mesh/subdivide.h"
#include "skinpose/util/error.h"
#include "skinpose/util/parallel_for.h"
#include "skinpose/util/random.h"

namespace skinpose {

namespace {

std::vector<std::int32_t> random_order(int count, Random& random, bool permute) {
  std::vector<std::int32_t> order(static_cast<std::size_t>(count));
  std::iota(order.begin(), order.end(), 0);
  if (!permute) return order;
  for (int i = count - 1; i > 0; --i) std::swap(order[i], order[random.below(static_cast<std::uint64_t>(i) + 1)]);
  return order;
}

/// The mesh with vertex i = original vertex order[i]; triangles follow.
Mesh reordered(const Vertices& vertices, const Triangles& triangles, const std::vector<std::int32_t>& order) {
  Mesh mesh;
  mesh.vertices.resize(vertices.rows(), 3);
  std::vector<std::int32_t> new_index(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    mesh.vertices.row(static_cast<Eigen::Index>(i)) = vertices.row(order[i]);
    new_index[order[i]] = static_cast<std::int32_t>(i);
  }
  mesh.triangles.resize(triangles.rows(), 3);
  for (Eigen::Index i = 0; i < triangles.size(); ++i) mesh.triangles.data()[i] = new_index[triangles.data()[i]];
  return mesh;
}

Rig reordered(const Rig& rig, const std::vector<std::int32_t>& order) {
  Rig out = rig;
  for (std::size_t i = 0; i < order.size(); ++i) {
    out.vertex_joints.row(static_cast<Eigen::Index>(i)) = rig.vertex_joints.row(order[i]);
    out.vertex_weights.row(static_cast<Eigen::Index>(i)) = rig.vertex_weights.row(order[i]);
  }
  return out;
}

/// The five limb groups that recombination swaps between poses.
const std::vector<std::vector<int>>& limb_groups() {
  static const std::vector<std::vector<int>> groups = [] {
    std::vector<std::vector<int>> out;
    for (const std::vector<const char*>& names :
         {std::vector<const char*>{"left_collar", "left_shoulder", "left_elbow", "left_wrist", "left_hand"},
          {"right_collar", "right_shoulder", "right_elbow", "right_wrist", "right_hand"},
          {"left_hip", "left_knee", "left_ankle", "left_foot"},
          {"right_hip", "right_knee", "right_ankle", "right_foot"},
          {"spine1", "spine2", "spine3", "neck", "head"}}) {
      out.emplace_back();
      for (const char* name : names) out.back().push_back(human_skeleton().index(name));
    }
    return out;
  }();
  return groups;
}

Eigen::Matrix3f turn_about(const Eigen::Vector3f& axis, double degrees) {
  return Eigen::AngleAxisf(static_cast<float>(degrees * EIGEN_PI / 180.0), axis.normalized()).toRotationMatrix();
}

void add_noise(Vertices& vertices, float sigma, Random& random) {
  if (sigma <= 0.0f) return;
  for (Eigen::Index i = 0; i < vertices.size(); ++i) vertices.data()[i] += sigma * static_cast<float>(random.normal());
}

}  // namespace

PairGeneratorOptions native_protocol_options() {
  PairGeneratorOptions options;
  options.library_probability = 0.5;  // held-out BVH poses, else an extreme anatomical pose
  options.held_out_library = true;
  options.held_out_shapes = true;
  options.anatomical_probability = 1.0;
  options.native_probability = 1.0;
  options.bone_perturbation_degrees = 10.0f;
  return options;
}

namespace {

PoseSamplerOptions without_yaw(PoseSamplerOptions options) {
  options.max_yaw_degrees = 0.0f;  // the generator turns every pose itself
  return options;
}

}  // namespace

PairGenerator::PairGenerator(std::shared_ptr<const BodyModel> body, PairGeneratorOptions options)
    : body_(std::move(body)), options_(options), poses_(without_yaw(options.poses)) {
  if (options_.mocap_probability > 0.0 && options_.mocap_poses && !options_.mocap_poses->empty() &&
      options_.mocap_poses->front().joint_count() != body_->skeleton().joint_count()) {
    throw InvalidInputError(fmt::format("motion-capture poses are of {} joints, the {} skeleton has {}", options_.mocap_poses->front().joint_count(),
                                        body_->skeleton().family(), body_->skeleton().joint_count()));
  }
}

PosedBody PairGenerator::posed_on_ground(const ShapedBody& body, const Pose& pose, Random* turns) const {
  PosedBody posed = turns != nullptr ? body_->posed_natively(body, pose, options_.bone_perturbation_degrees, *turns) : body_->posed(body, pose);
  const float lift = body.vertices.col(1).minCoeff() - posed.vertices.col(1).minCoeff();
  posed.vertices.col(1).array() += lift;
  posed.joints.col(1).array() += lift;
  return posed;
}

ShapedBody PairGenerator::restyled_at_times(ShapedBody body, Random& random, BodyParameters& parameters) const {
  const Skeleton& skeleton = body_->skeleton();
  if (options_.stylised_probability <= 0.0 || !body_->restylable() || scaled_parts(skeleton).empty() || !random.chance(options_.stylised_probability)) {
    return body;
  }
  const Proportions proportions = sample_proportions(random, skeleton, options_.stylised_max_scale, options_.stylised_max_thickness);
  parameters.proportions = proportions.scales;
  parameters.thickness = proportions.thickness;
  return restyled(body, proportions, skeleton.joint_parents(), body_->vertex_joints(), body_->vertex_weights());
}

std::vector<float> PairGenerator::sample_shape(Random& random) const {
  return options_.held_out_shapes ? body_->sample_held_out_shape(random) : body_->sample_shape(random);
}

Pose PairGenerator::library_pose(Random& random) const {
  const std::vector<Pose>& library = options_.held_out_library ? body_->held_out_poses() : body_->pose_library();
  const Pose& pose = library[random.below(library.size())];
  return random.chance(0.5) ? mirrored(pose, body_->skeleton()) : pose;
}

Pose PairGenerator::sample_pose(Random& random, std::string* source) const {
  const std::vector<Pose>& library = options_.held_out_library ? body_->held_out_poses() : body_->pose_library();
  Pose pose;
  std::string from = "sampler";
  if (std::optional<Pose> own = body_->sample_own_pose(random, options_.held_out_library, &from)) {
    pose = std::move(*own);
  } else if (options_.mocap_probability > 0.0 && options_.mocap_poses && !options_.mocap_poses->empty() &&
             random.chance(options_.mocap_probability)) {
    const std::vector<Pose>& clips = *options_.mocap_poses;
    pose = clips[random.below(clips.size())];
    if (random.chance(0.5)) pose = mirrored(pose, body_->skeleton());
    from = "mocap";
  } else if (!library.empty() && random.chance(options_.library_probability)) {
    pose = library_pose(random);
    from = "library";
    if (random.chance(options_.limb_recombination)) {
      from = "library, recombined";
      for (const std::vector<int>& group : limb_groups()) {
        if (!random.chance(0.5)) continue;
        const Pose other = random.chance(0.5) ? library_pose(random) : poses_.sample(random);
        for (const int j : group) pose.rotations[j] = other.rotations[j];
      }
    }
  } else if (random.chance(options_.anatomical_probability)) {
    const auto which = static_cast<AnatomicalPose>(random.below(kAnatomicalPoseCount));
    pose = anatomical_pose(which, /*jitter_degrees=*/8.0f, random);
    from = anatomical_pose_name(which);
  } else {
    pose = poses_.sample(random);
  }
  // The whole body turns: a yaw about the vertical (turned round at times), then a small tilt
  // about a horizontal axis.
  double yaw = random.uniform(-1.0, 1.0) * options_.poses.max_yaw_degrees;
  if (options_.turn_around_probability > 0.0 && random.chance(options_.turn_around_probability)) yaw += 180.0;
  Eigen::Matrix3f orientation = turn_about(Eigen::Vector3f::UnitY(), yaw);
  if (options_.max_tilt_degrees > 0.0f) {
    const double heading = random.uniform(0.0, 2.0 * EIGEN_PI);
    const Eigen::Vector3f axis(static_cast<float>(std::cos(heading)), 0.0f, static_cast<float>(std::sin(heading)));
    orientation = turn_about(axis, random.uniform(-1.0, 1.0) * options_.max_tilt_degrees) * orientation;
  }
  pose.rotations[0] = orientation * pose.rotations[0];
  if (source != nullptr) *source = from;
  return pose;
}

void subdivide_pair(TrainingPair& pair) {
  const Subdivision source = subdivide_midpoints(pair.source);
  const Subdivision reference = subdivide_midpoints(pair.reference);
  pair.target.vertices = subdivided_vertices(pair.target.vertices, source);
  pair.target.triangles = source.mesh.triangles;
  pair.source_rig = subdivided_rig(pair.source_rig, source);
  pair.reference_rig = subdivided_rig(pair.reference_rig, reference);
  pair.source = source.mesh;
  pair.reference = reference.mesh;
  pair.source_order.resize(static_cast<std::size_t>(pair.source.vertex_count()), -1);
  pair.reference_order.resize(static_cast<std::size_t>(pair.reference.vertex_count()), -1);
}

TrainingPair PairGenerator::generate(std::uint64_t seed, std::uint64_t index) const {
  Random random(item_seed(seed, index));
  TrainingPair pair;
  pair.index = index;
  pair.source_parameters.shape = sample_shape(random);
  pair.source_parameters.pose = sample_pose(random, &pair.source_parameters.pose_source);
  pair.reference_parameters.shape = sample_shape(random);
  pair.reference_parameters.pose = sample_pose(random, &pair.reference_parameters.pose_source);
  pair.native = body_->has_native_skinning() && random.chance(options_.native_probability);
  const bool identical = random.chance(options_.identical_pair_probability);
  const bool same_body = identical || random.chance(options_.same_body_probability);
  if (same_body) pair.reference_parameters.shape = pair.source_parameters.shape;
  if (identical) pair.reference_parameters = pair.source_parameters;
  // The per-bone turns of a native pair: the reference's also pose the target, and a self
  // pair's reference takes the source's.
  Random source_turns(random.next_u64());
  Random reference_turns = identical ? source_turns : Random(random.next_u64());
  Random target_turns = reference_turns;

  const ShapedBody source_body = restyled_at_times(body_->shaped(pair.source_parameters.shape), random, pair.source_parameters);
  if (same_body) {
    pair.reference_parameters.proportions = pair.source_parameters.proportions;
    pair.reference_parameters.thickness = pair.source_parameters.thickness;
  }
  const ShapedBody reference_body =
      same_body ? source_body : restyled_at_times(body_->shaped(pair.reference_parameters.shape), random, pair.reference_parameters);
  const PosedBody source = posed_on_ground(source_body, pair.source_parameters.pose, pair.native ? &source_turns : nullptr);
  const PosedBody reference = posed_on_ground(reference_body, pair.reference_parameters.pose, pair.native ? &reference_turns : nullptr);
  const PosedBody target = posed_on_ground(source_body, pair.reference_parameters.pose, pair.native ? &target_turns : nullptr);

  pair.source_order = random_order(body_->vertex_count(), random, options_.permute_vertices);
  pair.reference_order = random_order(body_->vertex_count(), random, options_.permute_vertices);
  pair.source = reordered(source.vertices, body_->triangles(), pair.source_order);
  pair.reference = reordered(reference.vertices, body_->triangles(), pair.reference_order);
  pair.target = reordered(target.vertices, body_->triangles(), pair.source_order);
  add_noise(pair.source.vertices, options_.input_noise, random);
  add_noise(pair.reference.vertices, options_.input_noise, random);
  pair.source_rig = reordered(body_->rig(source.joints), pair.source_order);
  pair.reference_rig = reordered(body_->rig(reference.joints), pair.reference_order);
  for (int s = 0; s < options_.midpoint_subdivisions; ++s) subdivide_pair(pair);
  return pair;
}

Motion PairGenerator::generate_motion(std::uint64_t seed, int frames, int keys) const {
  if (frames < 1 || keys < 2) throw InvalidInputError("motion: at least 1 frame and 2 key poses");
  Random random(item_seed(seed, 0));
  const std::vector<float> source_shape = sample_shape(random);
  const Pose source_pose = sample_pose(random);
  const std::vector<float> reference_shape = sample_shape(random);
  std::vector<Pose> key_poses;
  for (int k = 0; k < keys; ++k) {
    std::optional<Pose> own = body_->sample_own_pose(random, options_.held_out_library, nullptr);
    key_poses.push_back(own ? std::move(*own) : poses_.sample(random));
  }
  const ShapedBody source_body = body_->shaped(source_shape);
  const ShapedBody reference_body = body_->shaped(reference_shape);
  const std::vector<std::int32_t> source_order = random_order(body_->vertex_count(), random, options_.permute_vertices);
  const std::vector<std::int32_t> reference_order = random_order(body_->vertex_count(), random, options_.permute_vertices);
  Motion motion;
  motion.source = reordered(posed_on_ground(source_body, source_pose).vertices, body_->triangles(), source_order);
  for (int t = 0; t < frames; ++t) {
    const double along = frames == 1 ? 0.0 : static_cast<double>(t) * (keys - 1) / (frames - 1);
    const int key = std::min(static_cast<int>(along), keys - 2);
    const double u = along - key, eased = u * u * (3 - 2 * u);  // smoothstep: no jolt at the keys
    Pose pose = Pose::rest(body_->skeleton());
    for (int j = 0; j < pose.joint_count(); ++j) {
      const Eigen::Quaternionf a(key_poses[static_cast<std::size_t>(key)].rotations[static_cast<std::size_t>(j)]);
      const Eigen::Quaternionf b(key_poses[static_cast<std::size_t>(key) + 1].rotations[static_cast<std::size_t>(j)]);
      pose.rotations[static_cast<std::size_t>(j)] = a.slerp(static_cast<float>(eased), b).toRotationMatrix();
    }
    motion.frames.push_back(reordered(posed_on_ground(reference_body, pose).vertices, body_->triangles(), reference_order));
    motion.targets.push_back(reordered(posed_on_ground(source_body, pose).vertices, body_->triangles(), source_order));
  }
  return motion;
}

std::vector<TrainingPair> PairGenerator::generate_batch(std::uint64_t seed, std::uint64_t first, int count, int threads) const {
  std::vector<TrainingPair> pairs(static_cast<std::size_t>(count));
  parallel_for(count, threads, [&](long long i) { pairs[static_cast<std::size_t>(i)] = generate(seed, first + static_cast<std::uint64_t>(i)); });
  return pairs;
}

}  // namespace skinpose
