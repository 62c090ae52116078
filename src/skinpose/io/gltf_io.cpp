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

int add_accessor(tinygltf::Model& model, int view, int component_type, int type, std::size_t count) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.componentType = component_type;
  accessor.type = type;
  accessor.count = count;
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size()) - 1;
}

void add_skin(tinygltf::Model& model, tinygltf::Primitive& primitive, int mesh_node, const Skin& skin) {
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
  model.nodes[mesh_node].skin = 0;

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
    primitive.attributes[fmt::format("JOINTS_{}", set)] = add_accessor(
        model, add_buffer_view(model, joint_values.data(), joint_values.size() * sizeof(std::uint16_t), TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, static_cast<std::size_t>(vertices));
    primitive.attributes[fmt::format("WEIGHTS_{}", set)] = add_accessor(
        model, add_buffer_view(model, weight_values.data(), weight_values.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, static_cast<std::size_t>(vertices));
  }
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

  tinygltf::Primitive primitive;
  primitive.mode = mesh.triangle_count() > 0 ? TINYGLTF_MODE_TRIANGLES : TINYGLTF_MODE_POINTS;
  const int position_view = add_buffer_view(model, mesh.vertices.data(), static_cast<std::size_t>(mesh.vertices.size()) * sizeof(float),
                                            TINYGLTF_TARGET_ARRAY_BUFFER);
  const int position = add_accessor(model, position_view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                    static_cast<std::size_t>(mesh.vertex_count()));
  const Eigen::Vector3f lower = mesh.vertices.colwise().minCoeff();
  const Eigen::Vector3f upper = mesh.vertices.colwise().maxCoeff();
  model.accessors[position].minValues = {lower.x(), lower.y(), lower.z()};  // required for POSITION
  model.accessors[position].maxValues = {upper.x(), upper.y(), upper.z()};
  primitive.attributes["POSITION"] = position;
  if (mesh.triangle_count() > 0) {
    const int index_view = add_buffer_view(model, mesh.triangles.data(), static_cast<std::size_t>(mesh.triangles.size()) * sizeof(std::int32_t),
                                           TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    primitive.indices = add_accessor(model, index_view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                     static_cast<std::size_t>(mesh.triangles.size()));
  }
  tinygltf::Node mesh_node;
  mesh_node.name = "mesh";
  mesh_node.mesh = 0;
  model.nodes.push_back(mesh_node);
  model.scenes[0].nodes.push_back(0);
  if (mesh.skin) add_skin(model, primitive, /*mesh_node=*/0, *mesh.skin);
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = "mesh";
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);

  write_file_atomically(path, [&](std::ostream& stream) {
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/!binary, /*writeBinary=*/binary)) {
      throw IoError(fmt::format("{}: glTF serialization failed", path.string()));
    }
  });
}

}  // namespace skinpose
