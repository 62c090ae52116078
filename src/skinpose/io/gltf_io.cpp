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
    if (!local.isIdentity(1e-12)) node.matrix.assign(local.data(), local.data() + 16);  // column-major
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

void write_gltf(const std::filesystem::path& path, const Mesh& mesh) {
  const bool binary = lowercase_extension(path) == ".glb";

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
    const int skin = add_skin(model, *mesh.skin);
    for (std::size_t o = 0; o < objects.size(); ++o) model.nodes[o].skin = skin;
  }
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);

  write_file_atomically(path, [&](std::ostream& stream) {
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/!binary, /*writeBinary=*/binary)) {
      throw IoError(fmt::format("{}: glTF serialization failed", path.string()));
    }
  });
}

}  // namespace skinpose
