#include "skinpose/io/gltf_io.h"

#include <vector>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <tiny_gltf.h>

#include "skinpose/io/gltf_document.h"
#include "skinpose/mesh/validate.h"
#include "skinpose/util/atomic_file.h"
#include "skinpose/util/error.h"
#include "skinpose/util/file_extension.h"

namespace skinpose {

namespace {

/// Appends raw bytes to the buffer (4-byte aligned) and returns a new buffer view over them.
int add_buffer_view(tinygltf::Model& model, const void* data, std::size_t size, int target) {
  std::vector<unsigned char>& buffer = model.buffers[0].data;
  while (buffer.size() % 4 != 0) buffer.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = size;
  view.target = target;
  const auto* bytes = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), bytes, bytes + size);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int add_accessor(tinygltf::Model& model, int view, int component_type, int type, std::size_t count, std::size_t byte_offset = 0) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.byteOffset = byte_offset;
  accessor.componentType = component_type;
  accessor.type = type;
  accessor.count = count;
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size()) - 1;
}

/// A node's local transform: translation and rotation where it is rigid (an animation may
/// then key them; glTF forbids animating a matrix), else the matrix.
void set_local_transform(tinygltf::Node& node, const Eigen::Matrix4d& local) {
  if (local.isIdentity(1e-12)) return;
  const Eigen::Matrix3d linear = local.topLeftCorner<3, 3>();
  if (!(linear.transpose() * linear).isIdentity(1e-6) || linear.determinant() < 0) {
    node.matrix.assign(local.data(), local.data() + 16);  // column-major
    return;
  }
  const Eigen::Vector3d t = local.topRightCorner<3, 1>();
  if (!t.isZero(1e-12)) node.translation = {t.x(), t.y(), t.z()};
  const Eigen::Quaterniond q(linear);
  if (!linear.isIdentity(1e-12)) node.rotation = {q.x(), q.y(), q.z(), q.w()};
}

/// The skin's joints as named, parented nodes at their bind pose (scene roots where they
/// have no parent) and a glTF skin with its inverse bind matrices; returns the skin's index.
int add_skin(tinygltf::Model& model, const Skin& skin) {
  const int joints = skin.joint_count();
  const int first_joint_node = static_cast<int>(model.nodes.size());
  std::vector<Eigen::Matrix4d> bind_world(joints);
  for (int j = 0; j < joints; ++j) bind_world[j] = skin.inverse_bind_matrices[j].cast<double>().inverse();
  for (int j = 0; j < joints; ++j) {
    tinygltf::Node node;
    node.name = skin.joint_names[j];
    const int parent = skin.joint_parents[j];
    const Eigen::Matrix4d local = parent >= 0 ? Eigen::Matrix4d(bind_world[parent].inverse() * bind_world[j]) : bind_world[j];
    set_local_transform(node, local);
    model.nodes.push_back(node);
  }
  tinygltf::Skin gltf_skin;
  for (int j = 0; j < joints; ++j) {
    const int parent = skin.joint_parents[j];
    if (parent >= 0) model.nodes[first_joint_node + parent].children.push_back(first_joint_node + j);
    else model.scenes[0].nodes.push_back(first_joint_node + j);
    gltf_skin.joints.push_back(first_joint_node + j);
  }
  std::vector<float> matrices;
  for (const Eigen::Matrix4f& matrix : skin.inverse_bind_matrices) matrices.insert(matrices.end(), matrix.data(), matrix.data() + 16);
  gltf_skin.inverseBindMatrices = add_accessor(model, add_buffer_view(model, matrices.data(), matrices.size() * sizeof(float), 0),
                                               TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, static_cast<std::size_t>(joints));
  model.skins.push_back(gltf_skin);
  return static_cast<int>(model.skins.size()) - 1;
}

/// The buffer views of every vertex's influences, a JOINTS_n and a WEIGHTS_n view per set
/// of four slots; each object's accessors read its range of them.
struct InfluenceViews {
  std::vector<int> joints, weights;
};

InfluenceViews add_influence_views(tinygltf::Model& model, const Skin& skin) {
  InfluenceViews views;
  const Eigen::Index vertices = skin.vertex_joints.rows();
  const Eigen::Index slots = skin.vertex_joints.cols();
  for (Eigen::Index set = 0; set * 4 < slots; ++set) {
    std::vector<std::uint16_t> joint_values(static_cast<std::size_t>(vertices) * 4, 0);
    std::vector<float> weight_values(static_cast<std::size_t>(vertices) * 4, 0.0f);
    for (Eigen::Index v = 0; v < vertices; ++v) {
      for (Eigen::Index k = 0; k < 4 && set * 4 + k < slots; ++k) {
        const float weight = skin.vertex_weights(v, set * 4 + k);
        joint_values[v * 4 + k] = weight > 0.0f ? static_cast<std::uint16_t>(skin.vertex_joints(v, set * 4 + k)) : 0;
        weight_values[v * 4 + k] = weight;
      }
    }
    views.joints.push_back(add_buffer_view(model, joint_values.data(), joint_values.size() * sizeof(std::uint16_t), TINYGLTF_TARGET_ARRAY_BUFFER));
    views.weights.push_back(add_buffer_view(model, weight_values.data(), weight_values.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER));
  }
  return views;
}

}  // namespace

Mesh read_gltf(const std::filesystem::path& path) {
  const GltfDocument document = load_gltf_document(path);
  GltfMeshes meshes = read_gltf_meshes(document);
  validate_mesh(meshes.mesh, document.source);
  if (!meshes.mesh.skin) return std::move(meshes.mesh);
  // A skinned mesh shows in the pose of its joints' nodes, which need not be its bind pose
  // (a root that turns a Z-up character upright is common): pose it so, and bind the skin
  // to that pose so that its vertices stay in bind space.
  const std::vector<Eigen::Matrix4d> world = gltf_world_transforms(document, local_matrices(gltf_rest_transforms(document)));
  std::vector<Eigen::Matrix4d> world_inverse(world.size());
  for (std::size_t n = 0; n < world.size(); ++n) world_inverse[n] = world[n].inverse();
  Mesh mesh = meshes.mesh;
  mesh.vertices = pose_gltf_meshes(document, meshes, world, world_inverse);
  const std::vector<int>& joint_nodes = document.model.skins[static_cast<std::size_t>(meshes.skin)].joints;
  for (std::size_t j = 0; j < joint_nodes.size(); ++j) {
    mesh.skin->inverse_bind_matrices[j] = world_inverse[static_cast<std::size_t>(joint_nodes[j])].cast<float>();
  }
  validate_mesh(mesh, document.source);
  return mesh;
}

namespace {

/// Where write_gltf put things, for an animation to add to them.
struct GltfLayout {
  std::vector<MeshObject> objects;  ///< node o and mesh o are object o's
  int first_joint_node = -1;        ///< the skin's joint nodes, in joint order
};

tinygltf::Model gltf_model(const Mesh& mesh, GltfLayout& layout) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "skinpose";
  model.buffers.emplace_back();
  model.scenes.emplace_back();
  model.defaultScene = 0;

  // One buffer view per attribute over every vertex, and one accessor per object into it:
  // each object becomes a mesh of its own, its node named as the object.
  const int position_view = add_buffer_view(model, mesh.vertices.data(), static_cast<std::size_t>(mesh.vertices.size()) * sizeof(float),
                                            TINYGLTF_TARGET_ARRAY_BUFFER);
  const std::vector<MeshObject> objects =
      mesh.objects.empty() ? std::vector<MeshObject>{{"mesh", 0, mesh.vertex_count(), 0, mesh.triangle_count()}} : mesh.objects;
  Triangles local = mesh.triangles;  // each object's indices count from its first vertex
  for (const MeshObject& object : objects) local.middleRows(object.first_triangle, object.triangle_count).array() -= object.first_vertex;
  const int index_view = mesh.triangle_count() > 0 ? add_buffer_view(model, local.data(), static_cast<std::size_t>(local.size()) * sizeof(std::int32_t),
                                                                      TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER)
                                                   : -1;
  const InfluenceViews influences = mesh.skin ? add_influence_views(model, *mesh.skin) : InfluenceViews{};
  for (const MeshObject& object : objects) {
    const auto first = static_cast<std::size_t>(object.first_vertex), count = static_cast<std::size_t>(object.vertex_count);
    tinygltf::Primitive primitive;
    primitive.mode = object.triangle_count > 0 ? TINYGLTF_MODE_TRIANGLES : TINYGLTF_MODE_POINTS;
    const int position = add_accessor(model, position_view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, count, first * 3 * sizeof(float));
    const auto own = mesh.vertices.middleRows(object.first_vertex, object.vertex_count);
    const Eigen::Vector3f lower = own.colwise().minCoeff(), upper = own.colwise().maxCoeff();
    model.accessors[position].minValues = {lower.x(), lower.y(), lower.z()};  // required for POSITION
    model.accessors[position].maxValues = {upper.x(), upper.y(), upper.z()};
    primitive.attributes["POSITION"] = position;
    if (object.triangle_count > 0) {
      primitive.indices = add_accessor(model, index_view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, static_cast<std::size_t>(object.triangle_count) * 3,
                                       static_cast<std::size_t>(object.first_triangle) * 3 * sizeof(std::int32_t));
    }
    for (std::size_t set = 0; set < influences.joints.size(); ++set) {
      primitive.attributes[fmt::format("JOINTS_{}", set)] =
          add_accessor(model, influences.joints[set], TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, count, first * 4 * sizeof(std::uint16_t));
      primitive.attributes[fmt::format("WEIGHTS_{}", set)] =
          add_accessor(model, influences.weights[set], TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, count, first * 4 * sizeof(float));
    }
    tinygltf::Mesh gltf_mesh;
    gltf_mesh.name = object.name;
    gltf_mesh.primitives.push_back(primitive);
    model.meshes.push_back(gltf_mesh);
    tinygltf::Node node;
    node.name = object.name;
    node.mesh = static_cast<int>(model.meshes.size()) - 1;
    model.nodes.push_back(node);
    model.scenes[0].nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
  }
  if (mesh.skin) {
    layout.first_joint_node = static_cast<int>(model.nodes.size());
    const int skin = add_skin(model, *mesh.skin);
    for (std::size_t o = 0; o < objects.size(); ++o) model.nodes[o].skin = skin;
  }
  layout.objects = objects;
  return model;
}

void write_gltf_model(const std::filesystem::path& path, tinygltf::Model& model) {
  const bool binary = lowercase_extension(path) == ".glb";
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);
  write_file_atomically(path, [&](std::ostream& stream) {
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/!binary, /*writeBinary=*/binary)) {
      throw IoError(fmt::format("{}: glTF serialization failed", path.string()));
    }
  });
}

/// glTF's tinygltf::Value of a JSON value (for extras).
tinygltf::Value gltf_value(const nlohmann::json& json) {
  if (json.is_object()) {
    tinygltf::Value::Object object;
    for (const auto& [key, value] : json.items()) object[key] = gltf_value(value);
    return tinygltf::Value(object);
  }
  if (json.is_array()) {
    tinygltf::Value::Array array;
    for (const nlohmann::json& value : json) array.push_back(gltf_value(value));
    return tinygltf::Value(array);
  }
  if (json.is_boolean()) return tinygltf::Value(json.get<bool>());
  if (json.is_number_integer()) return tinygltf::Value(json.get<int>());
  if (json.is_number()) return tinygltf::Value(json.get<double>());
  if (json.is_string()) return tinygltf::Value(json.get<std::string>());
  return {};
}

/// One sampler keyed at `times` (seconds) with `values` (count per key × width floats).
int add_sampler(tinygltf::Model& model, tinygltf::Animation& animation, int time_accessor, const std::vector<float>& values, int type,
                std::size_t keys, const std::string& interpolation) {
  tinygltf::AnimationSampler sampler;
  sampler.input = time_accessor;
  sampler.output = add_accessor(model, add_buffer_view(model, values.data(), values.size() * sizeof(float), 0), TINYGLTF_COMPONENT_TYPE_FLOAT, type,
                                type == TINYGLTF_TYPE_SCALAR ? values.size() : keys);
  sampler.interpolation = interpolation;
  animation.samplers.push_back(sampler);
  return static_cast<int>(animation.samplers.size()) - 1;
}

void add_channel(tinygltf::Animation& animation, int sampler, int node, const std::string& path) {
  tinygltf::AnimationChannel channel;
  channel.sampler = sampler;
  channel.target_node = node;
  channel.target_path = path;
  animation.channels.push_back(channel);
}

}  // namespace

void write_gltf(const std::filesystem::path& path, const Mesh& mesh) {
  GltfLayout layout;
  tinygltf::Model model = gltf_model(mesh, layout);
  write_gltf_model(path, model);
}

void write_animated_gltf(const std::filesystem::path& path, const Mesh& mesh, const SkinAnimation& animation) {
  const std::string file = path.string();
  if (const std::string extension = lowercase_extension(path); extension != ".glb" && extension != ".gltf") {
    throw IoError(fmt::format("{}: an animation is written as .glb or .gltf", file));
  }
  if (!mesh.skin) throw InvalidInputError(fmt::format("{}: an animated glTF needs a skinned mesh", file));
  const std::size_t frames = animation.times.size();
  const int joints = mesh.skin->joint_count();
  std::vector<int> roots;
  for (int j = 0; j < joints; ++j) {
    if (mesh.skin->joint_parents[static_cast<std::size_t>(j)] < 0) roots.push_back(j);
  }
  if (frames == 0 || animation.rotations.size() != frames || animation.root_translations.size() != frames ||
      (!animation.morph_offsets.empty() && animation.morph_offsets.size() != frames)) {
    throw InvalidInputError(fmt::format("{}: an animation needs one time, one set of rotations and root translations (and of morph offsets, if any) per frame", file));
  }
  for (std::size_t t = 0; t < frames; ++t) {
    if (animation.rotations[t].size() != static_cast<std::size_t>(joints) || animation.root_translations[t].size() != roots.size() ||
        (!animation.morph_offsets.empty() && animation.morph_offsets[t].rows() != mesh.vertex_count()) ||
        (t > 0 && !(animation.times[t] > animation.times[t - 1]))) {
      throw InvalidInputError(fmt::format("{}: frame {} of the animation does not fit the mesh's skin, or its time does not increase", file, t));
    }
  }

  GltfLayout layout;
  tinygltf::Model model = gltf_model(mesh, layout);
  tinygltf::Animation gltf_animation;
  gltf_animation.name = animation.name;
  gltf_animation.extras = gltf_value(animation.extras);
  std::vector<float> times(animation.times.begin(), animation.times.end());
  const int time_accessor = add_accessor(model, add_buffer_view(model, times.data(), times.size() * sizeof(float), 0), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                         TINYGLTF_TYPE_SCALAR, frames);
  model.accessors[static_cast<std::size_t>(time_accessor)].minValues = {times.front()};  // required for a sampler's input
  model.accessors[static_cast<std::size_t>(time_accessor)].maxValues = {times.back()};
  for (int j = 0; j < joints; ++j) {
    std::vector<float> values;
    for (std::size_t t = 0; t < frames; ++t) {
      const Eigen::Quaternionf q = animation.rotations[t][static_cast<std::size_t>(j)].normalized();
      values.insert(values.end(), {q.x(), q.y(), q.z(), q.w()});
    }
    add_channel(gltf_animation, add_sampler(model, gltf_animation, time_accessor, values, TINYGLTF_TYPE_VEC4, frames, "LINEAR"),
                layout.first_joint_node + j, "rotation");
  }
  for (std::size_t r = 0; r < roots.size(); ++r) {
    std::vector<float> values;
    for (std::size_t t = 0; t < frames; ++t) {
      const Eigen::Vector3f& v = animation.root_translations[t][r];
      values.insert(values.end(), {v.x(), v.y(), v.z()});
    }
    add_channel(gltf_animation, add_sampler(model, gltf_animation, time_accessor, values, TINYGLTF_TYPE_VEC3, frames, "LINEAR"),
                layout.first_joint_node + roots[r], "translation");
  }
  if (!animation.morph_offsets.empty()) {
    // One morph target per frame, weighted 1 at its own frame and 0 elsewhere (STEP keys).
    for (std::size_t t = 0; t < frames; ++t) {
      const Vertices& offsets = animation.morph_offsets[t];
      const int view = add_buffer_view(model, offsets.data(), static_cast<std::size_t>(offsets.size()) * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
      for (std::size_t o = 0; o < layout.objects.size(); ++o) {
        const MeshObject& object = layout.objects[o];
        const int accessor = add_accessor(model, view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, static_cast<std::size_t>(object.vertex_count),
                                          static_cast<std::size_t>(object.first_vertex) * 3 * sizeof(float));
        const auto own = offsets.middleRows(object.first_vertex, object.vertex_count);
        const Eigen::Vector3f lower = own.colwise().minCoeff(), upper = own.colwise().maxCoeff();
        model.accessors[static_cast<std::size_t>(accessor)].minValues = {lower.x(), lower.y(), lower.z()};
        model.accessors[static_cast<std::size_t>(accessor)].maxValues = {upper.x(), upper.y(), upper.z()};
        model.meshes[o].primitives[0].targets.push_back({{"POSITION", accessor}});
      }
    }
    std::vector<float> weights(frames * frames, 0.0f);
    for (std::size_t t = 0; t < frames; ++t) weights[t * frames + t] = 1.0f;
    const int sampler = add_sampler(model, gltf_animation, time_accessor, weights, TINYGLTF_TYPE_SCALAR, frames, "STEP");
    for (std::size_t o = 0; o < layout.objects.size(); ++o) {
      model.meshes[o].weights.assign(frames, 0.0);
      add_channel(gltf_animation, sampler, static_cast<int>(o), "weights");
    }
  }
  model.animations.push_back(gltf_animation);
  write_gltf_model(path, model);
}

}  // namespace skinpose
