#include "skinpose/io/assimp_scene.h"

#include <algorithm>
#include <map>
#include <new>
#include <vector>

#include <Eigen/LU>
#include <assimp/postprocess.h>
#include <fmt/format.h>

#include "skinpose/mesh/validate.h"
#include "skinpose/util/error.h"
#include "skinpose/util/isolated_call.h"
#include "skinpose/util/notice.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out;
}

namespace {

class AssimpReader {
 public:
  AssimpReader(const aiScene& scene, std::string source, const NodePose& pose) : scene_(scene), source_(std::move(source)), pose_(pose) {}

  Mesh read() {
    visit(*scene_.mRootNode, Eigen::Matrix4d::Identity());
    Mesh mesh;
    mesh.vertices = Eigen::Map<const Vertices>(positions_.data(), static_cast<Eigen::Index>(positions_.size() / 3), 3);
    mesh.triangles = Eigen::Map<const Triangles>(triangles_.data(), static_cast<Eigen::Index>(triangles_.size() / 3), 3);
    if (objects_.size() > 1) mesh.objects = objects_;
    if (!joint_names_.empty()) mesh.skin = build_skin(mesh.vertex_count());
    return mesh;
  }

 private:
  void visit(const aiNode& node, const Eigen::Matrix4d& parent_world) {
    const Eigen::Matrix4d world = parent_world * local(node);
    // A node's meshes (assimp splits an object by material) are one object, named as the node.
    MeshObject object{node.mName.C_Str(), vertex_total(), 0, triangle_total(), 0};
    for (unsigned m = 0; m < node.mNumMeshes; ++m) append_mesh(*scene_.mMeshes[node.mMeshes[m]], world);
    object.vertex_count = vertex_total() - object.first_vertex;
    object.triangle_count = triangle_total() - object.first_triangle;
    if (node.mNumMeshes > 0) {
      if (object.name.empty()) object.name = scene_.mMeshes[node.mMeshes[0]]->mName.C_Str();
      if (object.name.empty()) object.name = fmt::format("mesh_{}", objects_.size());
      objects_.push_back(std::move(object));
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) visit(*node.mChildren[c], world);
  }

  int vertex_total() const { return static_cast<int>(positions_.size() / 3); }
  int triangle_total() const { return static_cast<int>(triangles_.size() / 3); }

  void append_mesh(const aiMesh& mesh, const Eigen::Matrix4d& world) {
    const auto base = static_cast<std::int32_t>(positions_.size() / 3);
    check_vertex_count(static_cast<long long>(base) + mesh.mNumVertices, source_);
    influences_.resize(influences_.size() + mesh.mNumVertices);
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices == 1) continue;  // a point: its vertex is kept
      if (face.mNumIndices != 3) {
        throw InvalidInputError(fmt::format("{}: mesh '{}' has line primitives (expected triangles or points)", source_, mesh.mName.C_Str()));
      }
      for (int c = 0; c < 3; ++c) triangles_.push_back(base + static_cast<std::int32_t>(face.mIndices[c]));
    }
    // A skinned vertex shows where its bones' nodes put it (bone world × offset, the offset
    // taking mesh space to bone space at bind time), which need not be the bind pose; the
    // skin is bound to the pose shown, so the vertices are its bind pose.
    std::vector<Eigen::Matrix4d> blend(mesh.mNumVertices, Eigen::Matrix4d::Zero());
    std::vector<double> total(mesh.mNumVertices, 0.0);
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
      const aiBone& bone = *mesh.mBones[b];
      const std::string name = bone.mName.C_Str();
      const aiNode* bone_node = scene_.mRootNode->FindNode(bone.mName);
      // A bone without a node stays at its bind pose.
      const Eigen::Matrix4d bone_world = bone_node != nullptr ? node_world(*bone_node) : Eigen::Matrix4d(world * to_eigen(bone.mOffsetMatrix).inverse());
      auto [entry, inserted] = joint_of_name_.try_emplace(name, static_cast<int>(joint_names_.size()));
      if (inserted) {
        joint_names_.push_back(name);
        inverse_bind_.push_back(bone_world.inverse().cast<float>());
      }
      const Eigen::Matrix4d skinning = bone_world * to_eigen(bone.mOffsetMatrix);
      for (unsigned w = 0; w < bone.mNumWeights; ++w) {
        const aiVertexWeight& weight = bone.mWeights[w];
        if (weight.mVertexId >= mesh.mNumVertices) {
          throw InvalidInputError(fmt::format("{}: bone '{}' weights vertex {} of a mesh of {}", source_, name, weight.mVertexId, mesh.mNumVertices));
        }
        influences_[base + weight.mVertexId].emplace_back(entry->second, weight.mWeight);
        if (weight.mWeight > 0) {
          blend[weight.mVertexId] += weight.mWeight * skinning;
          total[weight.mVertexId] += weight.mWeight;
        }
      }
    }
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      const Eigen::Matrix4d& placement = total[v] > 0 ? Eigen::Matrix4d(blend[v] / total[v]) : world;
      const Eigen::Vector4d placed = placement * Eigen::Vector4d(p.x, p.y, p.z, 1.0);
      for (int c = 0; c < 3; ++c) positions_.push_back(static_cast<float>(placed[c]));
    }
  }

  Eigen::Matrix4d local(const aiNode& node) const {
    const auto posed = pose_.find(&node);
    return posed != pose_.end() ? posed->second : to_eigen(node.mTransformation);
  }

  Eigen::Matrix4d node_world(const aiNode& node) const {
    Eigen::Matrix4d world = Eigen::Matrix4d::Identity();
    for (const aiNode* up = &node; up != nullptr; up = up->mParent) world = local(*up) * world;
    return world;
  }

  Skin build_skin(int vertex_count) const {
    Skin skin;
    skin.joint_names = joint_names_;
    skin.inverse_bind_matrices = inverse_bind_;
    for (const std::string& name : joint_names_) {
      const aiNode* node = scene_.mRootNode->FindNode(name.c_str());
      int parent = -1;
      for (const aiNode* up = node ? node->mParent : nullptr; up != nullptr && parent < 0; up = up->mParent) {
        const auto found = joint_of_name_.find(up->mName.C_Str());
        if (found != joint_of_name_.end()) parent = found->second;
      }
      skin.joint_parents.push_back(parent);
    }
    std::size_t slots = 0;
    for (const auto& vertex : influences_) slots = std::max(slots, vertex.size());
    skin.vertex_joints = JointIndices::Zero(vertex_count, static_cast<Eigen::Index>(slots));
    skin.vertex_weights = JointWeights::Zero(vertex_count, static_cast<Eigen::Index>(slots));
    for (int v = 0; v < vertex_count; ++v) {
      for (std::size_t k = 0; k < influences_[v].size(); ++k) {
        skin.vertex_joints(v, static_cast<Eigen::Index>(k)) = influences_[v][k].first;
        skin.vertex_weights(v, static_cast<Eigen::Index>(k)) = influences_[v][k].second;
      }
    }
    return skin;
  }

  const aiScene& scene_;
  std::string source_;
  const NodePose& pose_;
  std::vector<float> positions_;
  std::vector<std::int32_t> triangles_;
  std::vector<std::vector<std::pair<int, float>>> influences_;
  std::vector<MeshObject> objects_;  ///< one per node with meshes
  std::vector<std::string> joint_names_;
  std::vector<Eigen::Matrix4f> inverse_bind_;
  std::map<std::string, int> joint_of_name_;
};

/// Keys after their animation's end, which assimp's validation refuses though viewers play
/// such files (minetest's character.b3d has one frame past its 220): moved to the end.
/// Returns how many moved.
long long clamp_keys_past_the_end(aiScene& scene) {
  long long clamped = 0;
  const auto clamp = [&](auto* keys, unsigned count, double end) {
    for (unsigned k = 0; k < count; ++k) {
      if (keys[k].mTime > end) keys[k].mTime = end, ++clamped;
    }
  };
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    const aiAnimation& animation = *scene.mAnimations[a];
    if (animation.mDuration <= 0) continue;  // no duration: validation checks nothing
    for (unsigned c = 0; c < animation.mNumChannels; ++c) {
      aiNodeAnim& channel = *animation.mChannels[c];
      clamp(channel.mPositionKeys, channel.mNumPositionKeys, animation.mDuration);
      clamp(channel.mRotationKeys, channel.mNumRotationKeys, animation.mDuration);
      clamp(channel.mScalingKeys, channel.mNumScalingKeys, animation.mDuration);
    }
  }
  return clamped;
}

}  // namespace

AssimpScene load_assimp_scene(const std::filesystem::path& path) {
  AssimpScene out{std::make_unique<Assimp::Importer>(), nullptr, path.string(), {}};
  const std::string& source = out.source;
  require_readable_file(path);  // the same errors as every other format
  Assimp::Importer& importer = *out.importer;
  // No JoinIdenticalVertices: vertex order and count stay as the importer produced them.
  const auto refuse = [&] {
    std::string reason = importer.GetErrorString();
    reason = reason.substr(0, reason.find('\n'));
    if (reason == "std::bad_alloc") throw std::bad_alloc();  // assimp caught it: the memory limit's error says more
    throw ParseError(fmt::format("{}: not a readable mesh file: {}", source, reason.empty() ? "incomplete scene" : reason));
  };
  const aiScene* scene = importer.ReadFile(source, aiProcess_Triangulate);
  if (scene == nullptr || scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) refuse();
  // The scene stays the importer's; mending its key times before validation is what
  // assimp's own post-processing steps do to it in place.
  if (const long long clamped = clamp_keys_past_the_end(const_cast<aiScene&>(*scene)); clamped > 0) {
    out.notes.push_back(fmt::format("{}: {} animation key{} past the animation's end moved to its end", source, clamped, clamped == 1 ? "" : "s"));
  }
  out.scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure);
  if (out.scene == nullptr) refuse();
  return out;
}

void read_assimp_isolated(const std::filesystem::path& path, const std::function<void(const AssimpScene&, ByteWriter&)>& convert,
                          const std::function<void(ByteReader&)>& receive) {
  require_readable_file(path);  // the same errors as every other format, without a child
  const std::string bytes = isolated_call(
      [&] {
        const AssimpScene scene = load_assimp_scene(path);
        ByteWriter out;
        out.put<std::uint64_t>(scene.notes.size());
        for (const std::string& note : scene.notes) out.put_string(note);
        convert(scene, out);
        return out.take();
      },
      reader_limits(), path.string(), "assimp");
  ByteReader in(bytes, path.string());
  const std::uint64_t notes = in.get_count(sizeof(std::uint64_t));
  for (std::uint64_t n = 0; n < notes; ++n) notice(in.get_string());
  receive(in);
  if (!in.at_end()) throw ParseError(path.string() + ": its reader's reply has bytes left over");
}

Mesh assimp_scene_mesh(const AssimpScene& scene, const NodePose& pose, bool with_skin) {
  Mesh mesh = AssimpReader(*scene.scene, scene.source, pose).read();
  if (!with_skin) mesh.skin.reset();
  return mesh;
}

}  // namespace skinpose
