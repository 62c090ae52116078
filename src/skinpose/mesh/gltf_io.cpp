#include "skinpose/mesh/gltf_io.h"

#include <cstring>
#include <map>
#include <set>
#include <vector>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <tiny_gltf.h>

#include "skinpose/mesh/triangulate.h"
#include "skinpose/mesh/validate.h"
#include "skinpose/util/atomic_file.h"
#include "skinpose/util/error.h"
#include "skinpose/util/file_extension.h"
#include "skinpose/util/read_file.h"

namespace skinpose {

namespace {

/// Images are irrelevant to pose transfer: accept them without decoding.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

class GltfReader {
 public:
  GltfReader(const tinygltf::Model& model, std::string source)
      : model_(model), source_(std::move(source)) {}

  Mesh read() {
    collect_parents();
    std::vector<int> roots;
    if (!model_.scenes.empty()) {
      const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      roots = model_.scenes.at(static_cast<std::size_t>(scene)).nodes;
    } else {
      for (int n = 0; n < static_cast<int>(model_.nodes.size()); ++n) {
        if (parent_of_[n] < 0) roots.push_back(n);
      }
    }
    for (const int root : roots) visit(root, Eigen::Matrix4d::Identity(), 0);
    return assemble();
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw InvalidInputError(fmt::format("{}: {}", source_, message));
  }

  void collect_parents() {
    parent_of_.assign(model_.nodes.size(), -1);
    for (int n = 0; n < static_cast<int>(model_.nodes.size()); ++n) {
      for (const int child : model_.nodes[n].children) {
        if (child < 0 || child >= static_cast<int>(model_.nodes.size())) fail(fmt::format("node {} has invalid child {}", n, child));
        parent_of_[child] = n;
      }
    }
  }

  static Eigen::Matrix4d local_matrix(const tinygltf::Node& node) {
    Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
    if (node.matrix.size() == 16) {
      for (int i = 0; i < 16; ++i) matrix(i % 4, i / 4) = node.matrix[i];  // column-major
      return matrix;
    }
    Eigen::Affine3d transform = Eigen::Affine3d::Identity();
    if (node.translation.size() == 3) transform.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) {
      transform.rotate(Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]).normalized());
    }
    if (node.scale.size() == 3) transform.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
    return transform.matrix();
  }

  void visit(int node_index, const Eigen::Matrix4d& parent_world, int depth) {
    if (node_index < 0 || node_index >= static_cast<int>(model_.nodes.size())) fail(fmt::format("scene references missing node {}", node_index));
    if (depth > 1000) fail("node hierarchy is cyclic or deeper than 1000");
    const tinygltf::Node& node = model_.nodes[node_index];
    const Eigen::Matrix4d world = parent_world * local_matrix(node);
    if (node.mesh >= 0) {
      if (node.mesh >= static_cast<int>(model_.meshes.size())) fail(fmt::format("node {} references missing mesh {}", node_index, node.mesh));
      if (node.skin >= 0) {
        if (skin_index_ >= 0 && skin_index_ != node.skin) fail("meshes bound to more than one skin are not supported");
        skin_index_ = node.skin;
      }
      const Eigen::Matrix4d placement = node.skin >= 0 ? Eigen::Matrix4d::Identity() : world;
      for (const tinygltf::Primitive& primitive : model_.meshes[node.mesh].primitives) {
        append_primitive(primitive, placement);
      }
    }
    for (const int child : node.children) visit(child, world, depth + 1);
  }

  const tinygltf::Accessor& accessor(int index) const {
    if (index < 0 || index >= static_cast<int>(model_.accessors.size())) fail(fmt::format("missing accessor {}", index));
    return model_.accessors[index];
  }

  /// An accessor's elements as doubles, [count * components], normalized integers mapped
  /// to [0,1] or [-1,1] as the spec says.
  std::vector<double> read_accessor(int index, int components) const {
    const tinygltf::Accessor& acc = accessor(index);
    const int actual = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type));
    if (actual != components) fail(fmt::format("accessor {} has {} components per element, expected {}", index, actual, components));
    if (acc.sparse.isSparse) fail(fmt::format("accessor {} is sparse, which is not supported", index));
    std::vector<double> values(acc.count * static_cast<std::size_t>(components), 0.0);
    if (acc.bufferView < 0) return values;  // all zeros by the spec
    if (acc.bufferView >= static_cast<int>(model_.bufferViews.size())) fail(fmt::format("accessor {} references missing buffer view", index));
    const tinygltf::BufferView& view = model_.bufferViews[acc.bufferView];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model_.buffers.size())) fail(fmt::format("buffer view {} references missing buffer", acc.bufferView));
    const std::vector<unsigned char>& data = model_.buffers[view.buffer].data;
    const int component_size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(acc.componentType));
    if (component_size <= 0) fail(fmt::format("accessor {} has unknown component type {}", index, acc.componentType));
    const std::size_t element_size = static_cast<std::size_t>(component_size * components);
    const std::size_t stride = view.byteStride > 0 ? view.byteStride : element_size;
    const std::size_t start = view.byteOffset + acc.byteOffset;
    if (acc.count > 0 && (start + stride * (acc.count - 1) + element_size > data.size() ||
                          acc.byteOffset + stride * (acc.count - 1) + element_size > view.byteLength)) {
      throw ParseError(fmt::format("{}: accessor {} reads past the end of its buffer (truncated file?)", source_, index));
    }
    for (std::size_t e = 0; e < acc.count; ++e) {
      const unsigned char* element = data.data() + start + e * stride;
      for (int c = 0; c < components; ++c) {
        values[e * components + c] = decode(element + c * component_size, acc.componentType, acc.normalized);
      }
    }
    return values;
  }

  static double decode(const unsigned char* raw, int type, bool normalized) {
    auto load = [raw]<typename T>(T) { T value; std::memcpy(&value, raw, sizeof(T)); return value; };
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: return load(float{});
      case TINYGLTF_COMPONENT_TYPE_DOUBLE: return load(double{});
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: { const double v = load(std::uint8_t{}); return normalized ? v / 255.0 : v; }
      case TINYGLTF_COMPONENT_TYPE_BYTE: { const double v = load(std::int8_t{}); return normalized ? std::max(v / 127.0, -1.0) : v; }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { const double v = load(std::uint16_t{}); return normalized ? v / 65535.0 : v; }
      case TINYGLTF_COMPONENT_TYPE_SHORT: { const double v = load(std::int16_t{}); return normalized ? std::max(v / 32767.0, -1.0) : v; }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load(std::uint32_t{});
      case TINYGLTF_COMPONENT_TYPE_INT: return load(std::int32_t{});
      default: return 0.0;
    }
  }

  void append_primitive(const tinygltf::Primitive& primitive, const Eigen::Matrix4d& placement) {
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) fail("a primitive has no POSITION attribute");
    const std::vector<double> xyz = read_accessor(position->second, 3);
    const std::int32_t base = static_cast<std::int32_t>(positions_.size() / 3);
    const std::size_t count = xyz.size() / 3;
    check_vertex_count(static_cast<long long>(base + count), source_);
    for (std::size_t v = 0; v < count; ++v) {
      const Eigen::Vector4d p = placement * Eigen::Vector4d(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2], 1.0);
      for (int c = 0; c < 3; ++c) positions_.push_back(static_cast<float>(p[c]));
    }

    std::vector<std::int32_t> order;
    if (primitive.indices >= 0) {
      for (const double index : read_accessor(primitive.indices, 1)) {
        if (index < 0 || index >= static_cast<double>(count)) fail(fmt::format("primitive index {} out of range ({} vertices)", index, count));
        order.push_back(base + static_cast<std::int32_t>(index));
      }
    } else {
      for (std::size_t v = 0; v < count; ++v) order.push_back(base + static_cast<std::int32_t>(v));
    }
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (order.size() % 3 != 0) fail(fmt::format("triangle primitive has {} indices, not a multiple of 3", order.size()));
      triangles_.insert(triangles_.end(), order.begin(), order.end());
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (std::size_t i = 2; i < order.size(); ++i) {
        const bool flip = (i % 2) == 1;  // keep a consistent winding along the strip
        triangles_.insert(triangles_.end(), {order[i - 2], flip ? order[i] : order[i - 1], flip ? order[i - 1] : order[i]});
      }
    } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
      append_triangle_fan(order, triangles_);
    } else if (mode != TINYGLTF_MODE_POINTS) {
      fail("line primitives are not supported (expected triangles or points)");
    }
    append_influences(primitive, count);
  }

  void append_influences(const tinygltf::Primitive& primitive, std::size_t count) {
    std::vector<std::vector<double>> joint_sets;
    std::vector<std::vector<double>> weight_sets;
    for (int set = 0;; ++set) {
      const auto joints = primitive.attributes.find(fmt::format("JOINTS_{}", set));
      const auto weights = primitive.attributes.find(fmt::format("WEIGHTS_{}", set));
      if (joints == primitive.attributes.end() || weights == primitive.attributes.end()) break;
      joint_sets.push_back(read_accessor(joints->second, 4));
      weight_sets.push_back(read_accessor(weights->second, 4));
      if (joint_sets.back().size() != count * 4 || weight_sets.back().size() != count * 4) {
        fail(fmt::format("JOINTS_{0}/WEIGHTS_{0} count differs from POSITION count", set));
      }
    }
    for (std::size_t v = 0; v < count; ++v) {
      std::vector<std::pair<std::int32_t, float>> slots;
      for (std::size_t s = 0; s < joint_sets.size(); ++s) {
        for (int k = 0; k < 4; ++k) {
          slots.emplace_back(static_cast<std::int32_t>(joint_sets[s][4 * v + k]), static_cast<float>(weight_sets[s][4 * v + k]));
        }
      }
      influences_.push_back(std::move(slots));
    }
  }

  Skin read_skin() const {
    if (skin_index_ >= static_cast<int>(model_.skins.size())) fail(fmt::format("missing skin {}", skin_index_));
    const tinygltf::Skin& gltf_skin = model_.skins[skin_index_];
    Skin skin;
    std::map<int, int> joint_of_node;
    std::set<std::string> used_names;
    for (int j = 0; j < static_cast<int>(gltf_skin.joints.size()); ++j) {
      const int node = gltf_skin.joints[j];
      if (node < 0 || node >= static_cast<int>(model_.nodes.size())) fail(fmt::format("skin joint {} references missing node {}", j, node));
      joint_of_node[node] = j;
      std::string name = model_.nodes[node].name.empty() ? fmt::format("joint_{}", j) : model_.nodes[node].name;
      if (!used_names.insert(name).second) name = fmt::format("{}_{}", name, j);  // names must be unique
      used_names.insert(name);
      skin.joint_names.push_back(std::move(name));
    }
    for (const int node : gltf_skin.joints) {
      int parent = parent_of_[node];
      while (parent >= 0 && !joint_of_node.contains(parent)) parent = parent_of_[parent];
      skin.joint_parents.push_back(parent >= 0 ? joint_of_node.at(parent) : -1);
    }
    if (gltf_skin.inverseBindMatrices >= 0) {
      const std::vector<double> matrices = read_accessor(gltf_skin.inverseBindMatrices, 16);
      if (matrices.size() != gltf_skin.joints.size() * 16) fail("inverse bind matrix count differs from joint count");
      for (std::size_t j = 0; j < gltf_skin.joints.size(); ++j) {
        Eigen::Matrix4f matrix;
        for (int i = 0; i < 16; ++i) matrix(i % 4, i / 4) = static_cast<float>(matrices[16 * j + i]);
        skin.inverse_bind_matrices.push_back(matrix);
      }
    } else {
      skin.inverse_bind_matrices.assign(gltf_skin.joints.size(), Eigen::Matrix4f::Identity());
    }
    std::size_t slots = 0;
    for (const auto& vertex : influences_) slots = std::max(slots, vertex.size());
    skin.vertex_joints = JointIndices::Zero(static_cast<Eigen::Index>(influences_.size()), static_cast<Eigen::Index>(slots));
    skin.vertex_weights = JointWeights::Zero(static_cast<Eigen::Index>(influences_.size()), static_cast<Eigen::Index>(slots));
    for (std::size_t v = 0; v < influences_.size(); ++v) {
      for (std::size_t k = 0; k < influences_[v].size(); ++k) {
        skin.vertex_joints(static_cast<Eigen::Index>(v), static_cast<Eigen::Index>(k)) = influences_[v][k].first;
        skin.vertex_weights(static_cast<Eigen::Index>(v), static_cast<Eigen::Index>(k)) = influences_[v][k].second;
      }
    }
    return skin;
  }

  Mesh assemble() const {
    Mesh mesh;
    mesh.vertices = Eigen::Map<const Vertices>(positions_.data(), static_cast<Eigen::Index>(positions_.size() / 3), 3);
    mesh.triangles = to_triangles(triangles_);
    if (skin_index_ >= 0) mesh.skin = read_skin();
    return mesh;
  }

  const tinygltf::Model& model_;
  std::string source_;
  std::vector<int> parent_of_;
  std::vector<float> positions_;
  std::vector<std::int32_t> triangles_;
  std::vector<std::vector<std::pair<std::int32_t, float>>> influences_;
  int skin_index_ = -1;
};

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
  const std::string source = path.string();
  const std::string bytes = read_file_bytes(path);
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skip_image, nullptr);
  tinygltf::Model model;
  std::string error;
  std::string warning;
  const std::string base_dir = std::filesystem::absolute(path).parent_path().string();
  const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  const bool loaded =
      binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), base_dir)
             : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(), static_cast<unsigned int>(bytes.size()), base_dir);
  if (!loaded) {
    throw ParseError(fmt::format("{}: not a readable glTF file: {}", source, first_line(error.empty() ? warning : error)));
  }
  Mesh mesh = GltfReader(model, source).read();
  validate_mesh(mesh, source);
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
