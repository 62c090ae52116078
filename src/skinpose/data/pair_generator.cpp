#include "skinpose/data/pair_generator.h"

#include <numeric>

#include <Eigen/Geometry>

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

void add_noise(Vertices& vertices, float sigma, Random& random) {
  if (sigma <= 0.0f) return;
  for (Eigen::Index i = 0; i < vertices.size(); ++i) vertices.data()[i] += sigma * static_cast<float>(random.normal());
}

}  // namespace

PairGenerator::PairGenerator(std::shared_ptr<const BodyModel> body, PairGeneratorOptions options)
    : body_(std::move(body)), options_(options), poses_(options.poses) {}

PosedBody PairGenerator::posed_on_ground(const ShapedBody& body, const Pose& pose) const {
  PosedBody posed = body_->posed(body, pose);
  const float lift = body.vertices.col(1).minCoeff() - posed.vertices.col(1).minCoeff();
  posed.vertices.col(1).array() += lift;
  posed.joints.col(1).array() += lift;
  return posed;
}

Pose PairGenerator::sample_pose(Random& random) const {
  const std::vector<Pose>& library = body_->pose_library();
  if (library.empty() || !random.chance(options_.library_probability)) return poses_.sample(random);
  const Pose& pose = library[random.below(library.size())];
  return random.chance(0.5) ? mirrored(pose) : pose;
}

TrainingPair PairGenerator::generate(std::uint64_t seed, std::uint64_t index) const {
  Random random(item_seed(seed, index));
  TrainingPair pair;
  pair.index = index;
  pair.source_parameters.shape = body_->sample_shape(random);
  pair.source_parameters.pose = sample_pose(random);
  pair.reference_parameters.shape = body_->sample_shape(random);
  pair.reference_parameters.pose = sample_pose(random);

  const ShapedBody source_body = body_->shaped(pair.source_parameters.shape);
  const ShapedBody reference_body = body_->shaped(pair.reference_parameters.shape);
  const PosedBody source = posed_on_ground(source_body, pair.source_parameters.pose);
  const PosedBody reference = posed_on_ground(reference_body, pair.reference_parameters.pose);
  const PosedBody target = posed_on_ground(source_body, pair.reference_parameters.pose);

  pair.source_order = random_order(body_->vertex_count(), random, options_.permute_vertices);
  pair.reference_order = random_order(body_->vertex_count(), random, options_.permute_vertices);
  pair.source = reordered(source.vertices, body_->triangles(), pair.source_order);
  pair.reference = reordered(reference.vertices, body_->triangles(), pair.reference_order);
  pair.target = reordered(target.vertices, body_->triangles(), pair.source_order);
  add_noise(pair.source.vertices, options_.input_noise, random);
  add_noise(pair.reference.vertices, options_.input_noise, random);
  pair.source_rig = reordered(body_->rig(source.joints), pair.source_order);
  pair.reference_rig = reordered(body_->rig(reference.joints), pair.reference_order);
  return pair;
}

Motion PairGenerator::generate_motion(std::uint64_t seed, int frames, int keys) const {
  if (frames < 1 || keys < 2) throw InvalidInputError("motion: at least 1 frame and 2 key poses");
  Random random(item_seed(seed, 0));
  const std::vector<float> source_shape = body_->sample_shape(random);
  const Pose source_pose = sample_pose(random);
  const std::vector<float> reference_shape = body_->sample_shape(random);
  std::vector<Pose> key_poses;
  for (int k = 0; k < keys; ++k) key_poses.push_back(poses_.sample(random));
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
    Pose pose;
    for (int j = 0; j < kJointCount; ++j) {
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
