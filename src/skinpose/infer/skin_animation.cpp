#include "skinpose/infer/skin_animation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "skinpose/rig/lbs.h"
#include "skinpose/rig/skinning_fit.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

/// A frame whose joints sit within this share of the source's height of where their parents
/// carry them is already articulated (float error): its own rotations play it.
constexpr float kJoined = 1e-4f;

std::vector<int> root_joints(const Rig& rig) {
  std::vector<int> roots;
  for (int j = 0; j < rig.joint_count(); ++j) {
    if (rig.joint_parents[static_cast<std::size_t>(j)] < 0) roots.push_back(j);
  }
  return roots;
}

/// A transform's rotation, made orthonormal (smoothing and fitting leave it within float error).
Eigen::Quaternionf rotation_of(const Eigen::Matrix4f& transform) { return Eigen::Quaternionf(transform.topLeftCorner<3, 3>()).normalized(); }

/// Bind-space offsets that skinning at frame t carries onto `difference` (posed space): the
/// inverse of each vertex's blended rotation, a pseudo-inverse where the blend is degenerate.
Vertices bind_space_offsets(const Rig& rig, const Transforms& skinning, const Vertices& difference) {
  Vertices offsets(difference.rows(), 3);
  for (Eigen::Index v = 0; v < difference.rows(); ++v) {
    Eigen::Matrix3f blend = Eigen::Matrix3f::Zero();
    for (Eigen::Index k = 0; k < rig.vertex_weights.cols(); ++k) {
      const float w = rig.vertex_weights(v, k);
      if (w > 0) blend += w * skinning[static_cast<std::size_t>(rig.vertex_joints(v, k))].topLeftCorner<3, 3>();
    }
    offsets.row(v) = blend.completeOrthogonalDecomposition().solve(Eigen::Vector3f(difference.row(v).transpose())).transpose();
  }
  return offsets;
}

/// Local rotations of a frame's transforms (each joint's relative to its parent's) and the
/// root's move: the frame itself where its joints stay joined.
ArticulatedPose keyed_as_given(const Rig& rig, const Transforms& frame) {
  ArticulatedPose pose;
  for (std::size_t j = 0; j < frame.size(); ++j) {
    const int parent = rig.joint_parents[j];
    const Eigen::Quaternionf global = rotation_of(frame[j]);
    pose.local_rotations.push_back((parent < 0 ? global : rotation_of(frame[static_cast<std::size_t>(parent)]).conjugate() * global).toRotationMatrix());
  }
  const Eigen::Vector3f root = rig.joints.row(0).transpose();
  pose.translation = frame[0].topLeftCorner<3, 3>() * root + frame[0].topRightCorner<3, 1>() - root;
  return pose;
}

Vertices play(const Rig& rig, const Vertices& rest, const ArticulatedPose& pose) {
  return skin_vertices(rest, rig.vertex_joints, rig.vertex_weights, skinning_transforms(rig.joints, rig.joint_parents, pose.local_rotations, pose.translation));
}

}  // namespace

Vertices play_skin_animation(const Rig& rig, const Vertices& rest, const SkinAnimation& animation, std::size_t t) {
  ArticulatedPose pose;
  for (const Eigen::Quaternionf& rotation : animation.rotations[t]) pose.local_rotations.push_back(rotation.toRotationMatrix());
  // The glTF root node's translation is its rest position plus lbs.h's root translation.
  pose.translation = animation.root_translations[t][0] - rig.joints.row(0).transpose();
  return play(rig, rest, pose);
}

AnimatedRig animated_rig(const Mesh& source, const Rig& rig, const std::vector<Transforms>& transforms, const std::vector<Mesh>& frames,
                         const std::vector<double>& times, bool exact) {
  const std::size_t count = transforms.size();
  if (count == 0 || frames.size() != count || times.size() != count) {
    throw InvalidInputError(fmt::format("animated rig: {} transforms, {} frames and {} times; one of each per frame", count, frames.size(), times.size()));
  }
  if (rig.vertex_count() != source.vertex_count()) {
    throw InvalidInputError(fmt::format("animated rig: the rig has {} vertices, the source {}", rig.vertex_count(), source.vertex_count()));
  }
  const std::vector<int> roots = root_joints(rig);
  if (roots.size() != 1 || roots.front() != 0) throw InvalidInputError("animated rig: the rig needs one root joint, its first");

  AnimatedRig out;
  out.mesh = source;
  out.mesh.skin = rig_skin(rig);
  out.animation.times = times;
  const float height = (source.vertices.colwise().maxCoeff() - source.vertices.colwise().minCoeff()).maxCoeff();
  double squared_sum = 0;
  long long terms = 0;
  for (std::size_t t = 0; t < count; ++t) {
    if (transforms[t].size() != static_cast<std::size_t>(rig.joint_count()) || frames[t].vertex_count() != source.vertex_count()) {
      throw InvalidInputError(fmt::format("animated rig: frame {} does not have the rig's joints or the source's vertices", t));
    }
    // The frame's own rotations, joined up the hierarchy: exact where they keep the joints
    // together (a fitted pose). Where they pull joints apart (the networks' own), also those
    // fitted to the frame's result, and whichever plays nearer it.
    ArticulatedPose pose = keyed_as_given(rig, transforms[t]);
    Vertices played = play(rig, source.vertices, pose);
    double squared = (frames[t].vertices - played).rowwise().squaredNorm().cast<double>().sum();
    if (joint_gap(transforms[t], rig.joints, rig.joint_parents) > kJoined * height) {
      const ArticulatedPose fitted =
          fit_articulated_pose(source.vertices, frames[t].vertices, rig.vertex_joints, rig.vertex_weights, rig.joints, rig.joint_parents);
      Vertices fitted_played = play(rig, source.vertices, fitted);
      if (const double fitted_squared = (frames[t].vertices - fitted_played).rowwise().squaredNorm().cast<double>().sum(); fitted_squared < squared) {
        pose = fitted, played = std::move(fitted_played), squared = fitted_squared;
      }
    }
    std::vector<Eigen::Quaternionf> local;
    for (const Eigen::Matrix3f& rotation : pose.local_rotations) local.push_back(Eigen::Quaternionf(rotation).normalized());
    out.animation.rotations.push_back(std::move(local));
    out.animation.root_translations.push_back({rig.joints.row(0).transpose() + pose.translation});

    const Vertices difference = frames[t].vertices - played;
    out.max_error_mm_per_m = std::max(out.max_error_mm_per_m, 1000.0 * difference.rowwise().norm().maxCoeff() / height);
    squared_sum += squared;
    terms += difference.rows();
    if (exact) {
      const Transforms skinning = skinning_transforms(rig.joints, rig.joint_parents, pose.local_rotations, pose.translation);
      out.animation.morph_offsets.push_back(bind_space_offsets(rig, skinning, difference));
    }
  }
  out.rms_error_mm_per_m = 1000.0 * std::sqrt(squared_sum / static_cast<double>(std::max(terms, 1LL))) / height;
  out.animation.extras = {{"generator", "skinpose transfer --reference-sequence"},
                          {"plain_skinning_error_mm_per_m", {{"max", out.max_error_mm_per_m}, {"rms", out.rms_error_mm_per_m}}},
                          {"morph_targets", exact ? "one per frame: with them the animation is the per-frame result" : "none"}};
  return out;
}

}  // namespace skinpose
