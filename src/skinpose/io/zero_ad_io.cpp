#include "skinpose/io/zero_ad_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/io/zero_ad_skeleton.h"
#include "skinpose/util/error.h"
#include "skinpose/util/notice.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

namespace {

constexpr std::uint32_t kMaxCount = 1u << 24;  ///< no game asset comes near: a larger claim is a broken file

/// Little-endian reads that name the file when it ends early.
class Reader {
 public:
  Reader(const std::string& bytes, std::string source) : bytes_(bytes), source_(std::move(source)) {}

  template <typename T>
  T get() {
    if (sizeof(T) > bytes_.size() - offset_) throw ParseError(fmt::format("{}: the file ends early", source_));
    T value;
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  /// A count of records of `record` bytes each, checked against what is left.
  std::uint32_t count(std::size_t record, const char* what) {
    const auto n = get<std::uint32_t>();
    require(n, record, what);
    return n;
  }
  /// Throws unless `n` records of `record` bytes each are left (checked before anything is
  /// allocated for them).
  void require(std::uint32_t n, std::size_t record, const char* what) const {
    if (n > kMaxCount || n * record > bytes_.size() - offset_) throw ParseError(fmt::format("{}: {} {} do not fit in the file", source_, n, what));
  }
  void skip(std::size_t bytes) {
    if (bytes > bytes_.size() - offset_) throw ParseError(fmt::format("{}: the file ends early", source_));
    offset_ += bytes;
  }
  Eigen::Vector3f vector3() {
    const float x = get<float>(), y = get<float>(), z = get<float>();
    return {x, y, z};
  }
  /// A bone state: translation, then rotation as x, y, z, w.
  Eigen::Matrix4f state() {
    const Eigen::Vector3f translation = vector3();
    const float x = get<float>(), y = get<float>(), z = get<float>(), w = get<float>();
    const Eigen::Quaternionf rotation(w, x, y, z);
    if (!translation.allFinite() || !(rotation.norm() > 1e-6f) || !std::isfinite(rotation.norm())) {
      throw ParseError(fmt::format("{}: a bone state is not a finite rotation and translation", source_));
    }
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.topLeftCorner<3, 3>() = rotation.normalized().toRotationMatrix();
    m.topRightCorner<3, 1>() = translation;
    return m;
  }
  void magic(const char* expected, std::uint32_t low, std::uint32_t high) {
    char tag[4];
    for (char& c : tag) c = get<char>();
    if (std::memcmp(tag, expected, 4) != 0) throw ParseError(fmt::format("{}: not a {} file (no '{}' tag)", source_, expected[1] == 'S' ? "PSA" : "PMD", expected));
    const auto version = get<std::uint32_t>();
    if (version < low || version > high) throw ParseError(fmt::format("{}: version {} (this reader knows {} to {})", source_, version, low, high));
    version_ = version;
    get<std::uint32_t>();  // the size of the rest
  }
  std::uint32_t version() const { return version_; }

 private:
  const std::string& bytes_;
  std::string source_;
  std::size_t offset_ = 0;
  std::uint32_t version_ = 0;
};

constexpr int kInfluences = 4;
constexpr std::uint8_t kNoBone = 0xFF;

}  // namespace

bool is_zero_ad_pmd(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  char tag[4] = {};
  return file.read(tag, 4) && std::memcmp(tag, "PSMD", 4) == 0;
}

Mesh read_pmd(const std::filesystem::path& path) {
  const std::string source = path.string();
  const std::string bytes = read_file_bytes(path);
  Reader in(bytes, source);
  in.magic("PSMD", 3, 4);
  const std::uint32_t vertices = in.get<std::uint32_t>();
  const std::uint32_t uv_sets = in.version() >= 4 ? in.get<std::uint32_t>() : 1;
  if (vertices == 0 || vertices > kMaxCount || uv_sets > 16) throw ParseError(fmt::format("{}: {} vertices with {} UV sets", source, vertices, uv_sets));
  // position, normal, UVs, bones, weights
  in.require(vertices, (6 + 2 * uv_sets) * sizeof(float) + kInfluences * (sizeof(std::uint8_t) + sizeof(float)), "vertices");
  Mesh mesh;
  mesh.vertices.resize(vertices, 3);
  Skin skin;
  skin.vertex_joints = JointIndices::Zero(vertices, kInfluences);
  skin.vertex_weights = JointWeights::Zero(vertices, kInfluences);
  int bones_used = 0;
  for (std::uint32_t v = 0; v < vertices; ++v) {
    mesh.vertices.row(v) = in.vector3().transpose();
    in.skip(3 * sizeof(float) + uv_sets * 2 * sizeof(float));  // normal, UVs
    std::uint8_t bone[kInfluences];
    for (std::uint8_t& b : bone) b = in.get<std::uint8_t>();
    for (int k = 0; k < kInfluences; ++k) {
      const float weight = in.get<float>();
      if (bone[k] == kNoBone) continue;
      if (!std::isfinite(weight) || weight < 0.0f) throw ParseError(fmt::format("{}: vertex {} has weight {}", source, v, weight));
      skin.vertex_joints(v, k) = bone[k];
      skin.vertex_weights(v, k) = weight;
      bones_used = std::max(bones_used, bone[k] + 1);
    }
  }
  if (!mesh.vertices.allFinite()) throw ParseError(fmt::format("{}: a vertex position is not finite", source));
  const std::uint32_t faces = in.count(3 * sizeof(std::uint16_t), "faces");
  mesh.triangles.resize(faces, 3);
  for (std::uint32_t f = 0; f < faces; ++f) {
    for (int c = 0; c < 3; ++c) {
      const auto index = in.get<std::uint16_t>();
      if (index >= vertices) throw ParseError(fmt::format("{}: face {} uses vertex {} of {}", source, f, index, vertices));
      mesh.triangles(f, c) = index;
    }
  }
  const std::uint32_t bones = in.count(7 * sizeof(float), "bones");
  if (static_cast<int>(bones) < bones_used) throw ParseError(fmt::format("{}: vertices use bone {} of {}", source, bones_used - 1, bones));
  for (std::uint32_t b = 0; b < bones; ++b) {
    skin.joint_names.push_back(fmt::format("bone{}", b));
    skin.joint_parents.push_back(-1);
    skin.inverse_bind_matrices.push_back(in.state().inverse());
  }
  if (const std::filesystem::path names = pmd_skeleton_path(path); std::filesystem::exists(names)) {
    if (const auto tree = standard_skeleton(read_file_bytes(names), static_cast<int>(bones), names.string())) {
      skin.joint_names = tree->names;
      skin.joint_parents = tree->parents;
    } else {
      notice(fmt::format("{}: no standard skeleton of {} bones; the bones stay unnamed", names.string(), bones));
    }
  }
  // Rows are normalised as every reader's are; a vertex without a bone stays on bone 0.
  for (std::uint32_t v = 0; v < vertices && bones > 0; ++v) {
    const float sum = skin.vertex_weights.row(v).sum();
    if (sum > 0.0f) skin.vertex_weights.row(v) /= sum;
    else skin.vertex_weights(v, 0) = 1.0f;
  }
  if (bones > 0) mesh.skin = std::move(skin);
  return mesh;
}

std::vector<std::filesystem::path> pmd_animations(const std::filesystem::path& pmd) {
  std::vector<std::filesystem::path> out;
  const std::string prefix = pmd.stem().string() + "_";
  const std::filesystem::path folder = pmd.has_parent_path() ? pmd.parent_path() : std::filesystem::path(".");
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::filesystem::path& file = entry.path();
    if (file.extension() == ".psa" && file.filename().string().starts_with(prefix)) out.push_back(file);
  }
  std::sort(out.begin(), out.end());
  return out;
}

AnimationFrames sample_pmd_animation(const std::filesystem::path& path, double frames_per_second, int animation, int max_frames) {
  const Mesh rest = read_pmd(path);
  const std::vector<std::filesystem::path> animations = pmd_animations(path);
  if (animation < 0 || animation >= static_cast<int>(animations.size())) {
    throw InvalidInputError(fmt::format("{}: no animation {} ({} .psa files named {}_*.psa beside it)", path.string(), animation, animations.size(), path.stem().string()));
  }
  if (!rest.skin) throw InvalidInputError(fmt::format("{}: the mesh has no bones to animate", path.string()));
  const std::filesystem::path& file = animations[static_cast<std::size_t>(animation)];
  const std::string bytes = read_file_bytes(file);
  Reader in(bytes, file.string());
  in.magic("PSSA", 1, 1);
  const std::uint32_t name_length = in.count(1, "name bytes");
  std::string name;
  for (std::uint32_t i = 0; i < name_length; ++i) name.push_back(in.get<char>());
  const float frame_ms = in.get<float>();
  const auto bones = in.get<std::uint32_t>();
  const std::uint32_t keys = in.count(static_cast<std::size_t>(bones) * 7 * sizeof(float), "frames");
  if (static_cast<int>(bones) != rest.skin->joint_count()) {
    throw InvalidInputError(fmt::format("{}: {} bones, but {} has {}", file.string(), bones, path.string(), rest.skin->joint_count()));
  }
  if (keys == 0 || !(frame_ms > 0.0f) || !std::isfinite(frame_ms)) throw ParseError(fmt::format("{}: {} frames of {} ms", file.string(), keys, frame_ms));
  std::vector<std::vector<Eigen::Matrix4f>> states(keys, std::vector<Eigen::Matrix4f>(bones));
  for (auto& frame : states) {
    for (Eigen::Matrix4f& state : frame) state = in.state();
  }

  AnimationFrames out;
  out.name = name.empty() ? file.stem().string() : name;
  const double duration = (keys - 1) * frame_ms / 1000.0;
  // In double until capped: a broken frame length can ask for more frames than an int holds.
  const int count = static_cast<int>(std::min<double>(max_frames, std::floor(duration * frames_per_second + 1e-9) + 1));
  const Skin& skin = *rest.skin;
  for (int t = 0; t < count; ++t) {
    const double time = t / frames_per_second;
    // Keys are linear in translation and slerped in rotation.
    const double at = std::min(time * 1000.0 / frame_ms, static_cast<double>(keys - 1));
    const auto key = std::min(static_cast<std::uint32_t>(at), keys - 1);
    const auto next = std::min(key + 1, keys - 1);
    const auto u = static_cast<float>(at - key);
    std::vector<Eigen::Matrix4f> transforms(bones);
    Skin posed_skin = skin;  // bound to this frame's pose, as a file's skin is to the pose it shows
    for (std::uint32_t b = 0; b < bones; ++b) {
      const Eigen::Matrix4f& a = states[key][b];
      const Eigen::Matrix4f& c = states[next][b];
      const Eigen::Quaternionf q = Eigen::Quaternionf(Eigen::Matrix3f(a.topLeftCorner<3, 3>())).slerp(u, Eigen::Quaternionf(Eigen::Matrix3f(c.topLeftCorner<3, 3>())));
      Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
      m.topLeftCorner<3, 3>() = q.toRotationMatrix();
      m.topRightCorner<3, 1>() = (1.0f - u) * a.topRightCorner<3, 1>() + u * c.topRightCorner<3, 1>();
      transforms[b] = m * skin.inverse_bind_matrices[b];
      posed_skin.inverse_bind_matrices[b] = m.inverse();
    }
    Mesh frame;
    frame.triangles = rest.triangles;
    frame.skin = std::move(posed_skin);
    frame.vertices = Vertices::Zero(rest.vertex_count(), 3);
    for (int v = 0; v < rest.vertex_count(); ++v) {
      const Eigen::Vector4f p(rest.vertices(v, 0), rest.vertices(v, 1), rest.vertices(v, 2), 1.0f);
      Eigen::Vector4f posed = Eigen::Vector4f::Zero();
      for (int k = 0; k < kInfluences; ++k) posed += skin.vertex_weights(v, k) * (transforms[static_cast<std::size_t>(skin.vertex_joints(v, k))] * p);
      frame.vertices.row(v) = posed.head<3>().transpose();
    }
    out.times.push_back(time);
    out.frames.push_back(std::move(frame));
  }
  return out;
}

}  // namespace skinpose
