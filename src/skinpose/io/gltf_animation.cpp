#include "skinpose/io/gltf_animation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/io/gltf_document.h"
#include "skinpose/mesh/validate.h"

namespace skinpose {
namespace {

enum class Path { translation, rotation, scale };

/// One channel with its keys read: times [n] and values [n · (1 or 3 for cubic) · width].
struct Channel {
  int node = -1;
  Path path = Path::translation;
  std::string interpolation;
  std::vector<double> times, values;
  int width() const { return path == Path::rotation ? 4 : 3; }

  Eigen::VectorXd value(std::size_t key, int slot = 0) const {
    const int w = width(), per_key = interpolation == "CUBICSPLINE" ? 3 : 1;
    return Eigen::Map<const Eigen::VectorXd>(values.data() + (key * per_key + slot) * w, w);
  }

  /// The channel's value at time t, clamped to its first and last key.
  Eigen::VectorXd sample(double t) const {
    const bool cubic = interpolation == "CUBICSPLINE";
    const int slot = cubic ? 1 : 0;  // cubic keys are (in-tangent, value, out-tangent)
    if (times.size() == 1 || t <= times.front()) return value(0, slot);
    if (t >= times.back()) return value(times.size() - 1, slot);
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    const double dt = times[k + 1] - times[k], s = dt > 0 ? (t - times[k]) / dt : 0.0;
    if (interpolation == "STEP") return value(k, 0);
    if (cubic) {
      const double s2 = s * s, s3 = s2 * s;
      return (2 * s3 - 3 * s2 + 1) * value(k, 1) + (s3 - 2 * s2 + s) * dt * value(k, 2) + (-2 * s3 + 3 * s2) * value(k + 1, 1) +
             (s3 - s2) * dt * value(k + 1, 0);
    }
    if (path == Path::rotation) {
      const Eigen::VectorXd a = value(k), b = value(k + 1);
      const Eigen::Quaterniond q = Eigen::Quaterniond(a[3], a[0], a[1], a[2]).normalized().slerp(s, Eigen::Quaterniond(b[3], b[0], b[1], b[2]).normalized());
      return Eigen::Vector4d(q.x(), q.y(), q.z(), q.w());
    }
    return (1 - s) * value(k) + s * value(k + 1);
  }
};

std::vector<Channel> read_channels(const GltfDocument& document, const tinygltf::Animation& animation) {
  std::vector<Channel> channels;
  for (const tinygltf::AnimationChannel& gltf_channel : animation.channels) {
    Channel channel;
    if (gltf_channel.target_path == "translation") channel.path = Path::translation;
    else if (gltf_channel.target_path == "rotation") channel.path = Path::rotation;
    else if (gltf_channel.target_path == "scale") channel.path = Path::scale;
    else continue;  // morph weights do not move a skin
    channel.node = gltf_channel.target_node;
    if (channel.node < 0 || channel.node >= static_cast<int>(document.model.nodes.size())) {
      document.fail(fmt::format("animation channel targets missing node {}", channel.node));
    }
    if (gltf_channel.sampler < 0 || gltf_channel.sampler >= static_cast<int>(animation.samplers.size())) {
      document.fail(fmt::format("animation channel uses missing sampler {}", gltf_channel.sampler));
    }
    const tinygltf::AnimationSampler& sampler = animation.samplers[static_cast<std::size_t>(gltf_channel.sampler)];
    channel.interpolation = sampler.interpolation.empty() ? "LINEAR" : sampler.interpolation;
    if (channel.interpolation != "LINEAR" && channel.interpolation != "STEP" && channel.interpolation != "CUBICSPLINE") {
      document.fail(fmt::format("unknown animation interpolation '{}'", channel.interpolation));
    }
    channel.times = document.read_accessor(sampler.input, 1);
    channel.values = document.read_accessor(sampler.output, channel.width());
    const std::size_t per_key = channel.interpolation == "CUBICSPLINE" ? 3 : 1;
    if (channel.times.empty() || channel.values.size() != channel.times.size() * per_key * static_cast<std::size_t>(channel.width())) {
      document.fail("an animation sampler's key and value counts differ");
    }
    if (!std::is_sorted(channel.times.begin(), channel.times.end())) document.fail("an animation sampler's key times are not increasing");
    channels.push_back(std::move(channel));
  }
  return channels;
}

}  // namespace

AnimationFrames sample_gltf_animation(const std::filesystem::path& path, double frames_per_second, int animation, int max_frames) {
  const GltfDocument document = load_gltf_document(path);
  if (animation < 0 || animation >= static_cast<int>(document.model.animations.size())) {
    document.fail(document.model.animations.empty() ? std::string("has no animation") : fmt::format("has no animation {}", animation));
  }
  if (!(frames_per_second > 0)) document.fail(fmt::format("frames per second must be positive, got {}", frames_per_second));
  const tinygltf::Animation& gltf_animation = document.model.animations[static_cast<std::size_t>(animation)];
  const std::vector<Channel> channels = read_channels(document, gltf_animation);
  if (channels.empty()) document.fail("its animation moves no node");
  GltfMeshes meshes = read_gltf_meshes(document);
  validate_mesh(meshes.mesh, document.source);

  const std::vector<GltfNodeTransform> rest = gltf_rest_transforms(document);
  std::vector<Eigen::Matrix4d> rest_world_inverse = gltf_world_transforms(document, local_matrices(rest));
  for (Eigen::Matrix4d& matrix : rest_world_inverse) matrix = matrix.inverse().eval();

  double start = channels.front().times.front(), end = channels.front().times.back();
  for (const Channel& channel : channels) start = std::min(start, channel.times.front()), end = std::max(end, channel.times.back());
  const long long count = std::min<long long>(max_frames, static_cast<long long>(std::floor((end - start) * frames_per_second + 1e-6)) + 1);

  AnimationFrames out;
  out.name = gltf_animation.name.empty() ? fmt::format("animation {}", animation) : gltf_animation.name;
  for (long long f = 0; f < count; ++f) {
    const double t = start + static_cast<double>(f) / frames_per_second;
    std::vector<GltfNodeTransform> pose = rest;
    for (const Channel& channel : channels) {
      const Eigen::VectorXd v = channel.sample(t);
      GltfNodeTransform& target = pose[static_cast<std::size_t>(channel.node)];
      if (channel.path == Path::translation) target.translation = v;
      if (channel.path == Path::scale) target.scale = v;
      if (channel.path == Path::rotation) target.rotation = Eigen::Quaterniond(v[3], v[0], v[1], v[2]).normalized();
    }
    Mesh frame = meshes.mesh;
    const std::vector<Eigen::Matrix4d> world = gltf_world_transforms(document, local_matrices(pose));
    frame.vertices = pose_gltf_meshes(document, meshes, world, rest_world_inverse);
    if (frame.skin) {
      // Bound to this frame's pose, as read_gltf binds a file's skin to the pose it shows.
      const std::vector<int>& joint_nodes = document.model.skins[static_cast<std::size_t>(meshes.skin)].joints;
      for (std::size_t j = 0; j < joint_nodes.size(); ++j) {
        frame.skin->inverse_bind_matrices[j] = world[static_cast<std::size_t>(joint_nodes[j])].inverse().cast<float>();
      }
    }
    out.times.push_back(t);
    out.frames.push_back(std::move(frame));
  }
  return out;
}

}  // namespace skinpose
