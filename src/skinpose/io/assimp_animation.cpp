#include "skinpose/io/assimp_animation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/io/assimp_scene.h"
#include "skinpose/io/mesh_bytes.h"
#include "skinpose/mesh/validate.h"
#include "skinpose/util/error.h"

namespace skinpose {
namespace {

/// assimp's default when a file gives no rate (its own viewer's choice).
constexpr double kDefaultTicksPerSecond = 25.0;

/// The key pair around tick t and how far t is between them; held outside the keys.
template <typename Key>
std::pair<unsigned, double> bracket(const Key* keys, unsigned count, double t) {
  if (count == 1 || t <= keys[0].mTime) return {0, 0.0};
  if (t >= keys[count - 1].mTime) return {count - 1, 0.0};
  const Key* after = std::upper_bound(keys, keys + count, t, [](double time, const Key& key) { return time < key.mTime; });
  const auto k = static_cast<unsigned>(after - keys) - 1;
  const double dt = keys[k + 1].mTime - keys[k].mTime;
  return {k, dt > 0 ? (t - keys[k].mTime) / dt : 0.0};
}

Eigen::Vector3d sample_vector(const aiVectorKey* keys, unsigned count, double t, const Eigen::Vector3d& otherwise) {
  if (count == 0) return otherwise;
  const auto [k, s] = bracket(keys, count, t);
  const aiVector3D& a = keys[k].mValue;
  const aiVector3D& b = keys[std::min(k + 1, count - 1)].mValue;
  return (1 - s) * Eigen::Vector3d(a.x, a.y, a.z) + s * Eigen::Vector3d(b.x, b.y, b.z);
}

Eigen::Quaterniond sample_rotation(const aiQuatKey* keys, unsigned count, double t, const Eigen::Quaterniond& otherwise) {
  if (count == 0) return otherwise;
  const auto [k, s] = bracket(keys, count, t);
  const aiQuaternion& a = keys[k].mValue;
  const aiQuaternion& b = keys[std::min(k + 1, count - 1)].mValue;
  return Eigen::Quaterniond(a.w, a.x, a.y, a.z).normalized().slerp(s, Eigen::Quaterniond(b.w, b.x, b.y, b.z).normalized());
}

/// The channel's local transform at tick t: T · R · S, a channel without keys of a kind
/// keeping its node's own translation, rotation or scale.
Eigen::Matrix4d channel_local(const aiNodeAnim& channel, const aiNode& node, double t) {
  aiVector3D scale, position;
  aiQuaternion rotation;
  node.mTransformation.Decompose(scale, rotation, position);
  const Eigen::Vector3d s = sample_vector(channel.mScalingKeys, channel.mNumScalingKeys, t, {scale.x, scale.y, scale.z});
  const Eigen::Quaterniond r =
      sample_rotation(channel.mRotationKeys, channel.mNumRotationKeys, t, Eigen::Quaterniond(rotation.w, rotation.x, rotation.y, rotation.z));
  const Eigen::Vector3d p = sample_vector(channel.mPositionKeys, channel.mNumPositionKeys, t, {position.x, position.y, position.z});
  Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
  local.topLeftCorner<3, 3>() = r.toRotationMatrix() * s.asDiagonal();
  local.topRightCorner<3, 1>() = p;
  return local;
}

AnimationFrames play(const AssimpScene& scene, double frames_per_second, int animation, int max_frames) {
  const aiScene& ai = *scene.scene;
  const auto fail = [&](const std::string& problem) { throw InvalidInputError(fmt::format("{}: {}", scene.source, problem)); };
  if (animation < 0 || animation >= static_cast<int>(ai.mNumAnimations)) {
    fail(ai.mNumAnimations == 0 ? std::string("has no animation") : fmt::format("has no animation {}", animation));
  }
  if (!(frames_per_second > 0)) fail(fmt::format("frames per second must be positive, got {}", frames_per_second));
  const aiAnimation& clip = *ai.mAnimations[animation];
  std::vector<std::pair<const aiNodeAnim*, const aiNode*>> channels;
  double first = INFINITY, last = -INFINITY;
  for (unsigned c = 0; c < clip.mNumChannels; ++c) {
    const aiNodeAnim& channel = *clip.mChannels[c];
    const aiNode* node = ai.mRootNode->FindNode(channel.mNodeName);
    if (node == nullptr) continue;  // moves nothing that is drawn
    channels.emplace_back(&channel, node);
    const auto span = [&](const auto* keys, unsigned count) {
      if (count > 0) first = std::min(first, keys[0].mTime), last = std::max(last, keys[count - 1].mTime);
    };
    span(channel.mPositionKeys, channel.mNumPositionKeys);
    span(channel.mRotationKeys, channel.mNumRotationKeys);
    span(channel.mScalingKeys, channel.mNumScalingKeys);
  }
  if (channels.empty() || !(last >= first)) fail("its animation moves no node");
  const double ticks_per_second = clip.mTicksPerSecond > 0 ? clip.mTicksPerSecond : kDefaultTicksPerSecond;
  const double seconds = (last - first) / ticks_per_second;
  const long long count = std::min<long long>(max_frames, static_cast<long long>(std::floor(seconds * frames_per_second + 1e-6)) + 1);

  AnimationFrames out;
  out.name = clip.mName.length > 0 ? clip.mName.C_Str() : fmt::format("animation {}", animation);
  for (long long f = 0; f < count; ++f) {
    const double t = first / ticks_per_second + static_cast<double>(f) / frames_per_second;
    NodePose pose;
    for (const auto& [channel, node] : channels) pose[node] = channel_local(*channel, *node, t * ticks_per_second);
    out.times.push_back(t);
    out.frames.push_back(assimp_scene_mesh(scene, pose, /*with_skin=*/true));
  }
  return out;
}

}  // namespace

AnimationFrames sample_assimp_animation(const std::filesystem::path& path, double frames_per_second, int animation, int max_frames) {
  AnimationFrames out;
  read_assimp_isolated(
      path, [&](const AssimpScene& scene, ByteWriter& bytes) { put_animation(bytes, play(scene, frames_per_second, animation, max_frames)); },
      [&](ByteReader& bytes) { out = get_animation(bytes); });
  if (!out.frames.empty()) validate_mesh(out.frames.front(), path.string());  // the frames share its triangles
  return out;
}

}  // namespace skinpose
