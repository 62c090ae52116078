#include "skinpose/io/gltf_document.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <set>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/mesh/triangulate.h"
#include "skinpose/mesh/validate.h"
#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"

namespace skinpose {
namespace {

/// The most elements an accessor without data may declare: the indices of the largest
/// mesh skinpose reads (two triangles a vertex).
constexpr std::size_t kMaxZeroAccessorElements = 6 * static_cast<std::size_t>(kMaxVertexCount);

/// Images are irrelevant to pose transfer: accept them without decoding.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }

std::string first_line(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

double decode(const unsigned char* raw, int type, bool normalized) {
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

}  // namespace

void GltfDocument::fail(const std::string& message) const { throw InvalidInputError(fmt::format("{}: {}", source, message)); }

std::vector<double> GltfDocument::read_accessor(int index, int components) const {
  if (index < 0 || index >= static_cast<int>(model.accessors.size())) fail(fmt::format("missing accessor {}", index));
  const tinygltf::Accessor& acc = model.accessors[static_cast<std::size_t>(index)];
  const int actual = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type));
  if (actual != components) fail(fmt::format("accessor {} has {} components per element, expected {}", index, actual, components));
  if (acc.sparse.isSparse) fail(fmt::format("accessor {} is sparse, which is not supported", index));
  // Every size the file declares is checked before anything is allocated: a header may
  // claim anything, and unchecked products of its numbers can wrap around.
  if (acc.bufferView < 0) {  // all zeros by the spec: nothing in the file bounds the count
    if (acc.count > kMaxZeroAccessorElements) {
      fail(fmt::format("accessor {} declares {} elements without data (at most {})", index, acc.count, kMaxZeroAccessorElements));
    }
    return std::vector<double>(acc.count * static_cast<std::size_t>(components), 0.0);
  }
  if (acc.bufferView >= static_cast<int>(model.bufferViews.size())) fail(fmt::format("accessor {} references missing buffer view", index));
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(acc.bufferView)];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) fail(fmt::format("buffer view {} references missing buffer", acc.bufferView));
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  const int component_size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(acc.componentType));
  if (component_size <= 0) fail(fmt::format("accessor {} has unknown component type {}", index, acc.componentType));
  const std::size_t element_size = static_cast<std::size_t>(component_size * components);
  const std::size_t stride = view.byteStride > 0 ? view.byteStride : element_size;
  // `count` elements `stride` apart from `offset` fit in `size` bytes, without overflow.
  const auto fits = [&](std::size_t offset, std::size_t size) {
    return acc.count == 0 || (offset <= size && element_size <= size - offset && acc.count - 1 <= (size - offset - element_size) / stride);
  };
  if (view.byteOffset > data.size() || acc.byteOffset > data.size() || !fits(view.byteOffset + acc.byteOffset, data.size()) ||
      !fits(acc.byteOffset, view.byteLength)) {
    throw ParseError(fmt::format("{}: accessor {} reads past the end of its buffer (truncated file?)", source, index));
  }
  const std::size_t start = view.byteOffset + acc.byteOffset;
  std::vector<double> values(acc.count * static_cast<std::size_t>(components), 0.0);
  for (std::size_t e = 0; e < acc.count; ++e) {
    const unsigned char* element = data.data() + start + e * stride;
    for (int c = 0; c < components; ++c) values[e * components + c] = decode(element + c * component_size, acc.componentType, acc.normalized);
  }
  return values;
}

namespace {

class GltfReader {
 public:
  explicit GltfReader(const GltfDocument& document) : document_(document), model_(document.model), parent_of_(document.parent_of) {}

  GltfMeshes read() {
    for (const int root : document_.roots) visit(root, Eigen::Matrix4d::Identity(), 0);
    GltfMeshes out;
    out.mesh = assemble();
    out.vertex_nodes = std::move(vertex_nodes_);
    out.skin = skin_index_;
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { document_.fail(message); }
  /// `value` as a float; an error naming `what` where no float holds it (casting would be UB).
  float finite_float(double value, const char* what) const {
    if (!(std::abs(value) <= static_cast<double>(std::numeric_limits<float>::max()))) fail(fmt::format("{} {} is not a finite float", what, value));
    return static_cast<float>(value);
  }
  std::vector<double> read_accessor(int index, int components) const { return document_.read_accessor(index, components); }

  void visit(int node_index, const Eigen::Matrix4d& parent_world, int depth) {
    if (node_index < 0 || node_index >= static_cast<int>(model_.nodes.size())) fail(fmt::format("scene references missing node {}", node_index));
    if (depth > 1000) fail("node hierarchy is cyclic or deeper than 1000");
    const tinygltf::Node& node = model_.nodes[node_index];
    const Eigen::Matrix4d world = parent_world * gltf_node_transform(node).local();
    if (node.mesh >= 0) {
      if (node.mesh >= static_cast<int>(model_.meshes.size())) fail(fmt::format("node {} references missing mesh {}", node_index, node.mesh));
      if (node.skin >= 0) {
        if (skin_index_ >= 0 && skin_index_ != node.skin) fail("meshes bound to more than one skin are not supported");
        skin_index_ = node.skin;
      }
      const Eigen::Matrix4d placement = node.skin >= 0 ? Eigen::Matrix4d::Identity() : world;
      MeshObject object{object_name(node_index), vertex_total(), 0, triangle_total(), 0};
      for (const tinygltf::Primitive& primitive : model_.meshes[node.mesh].primitives) {
        append_primitive(primitive, placement);
        vertex_nodes_.resize(positions_.size() / 3, node_index);
      }
      object.vertex_count = vertex_total() - object.first_vertex;
      object.triangle_count = triangle_total() - object.first_triangle;
      objects_.push_back(std::move(object));
    }
    for (const int child : node.children) visit(child, world, depth + 1);
  }

  int vertex_total() const { return static_cast<int>(positions_.size() / 3); }
  int triangle_total() const { return static_cast<int>(triangles_.size() / 3); }
  /// The node's name, else its mesh's, else one made from its index.
  std::string object_name(int node_index) const {
    const tinygltf::Node& node = model_.nodes[node_index];
    if (!node.name.empty()) return node.name;
    const std::string& mesh = model_.meshes[node.mesh].name;
    return mesh.empty() ? fmt::format("mesh_{}", node_index) : mesh;
  }

  void append_primitive(const tinygltf::Primitive& primitive, const Eigen::Matrix4d& placement) {
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) fail("a primitive has no POSITION attribute");
    const std::vector<double> xyz = read_accessor(position->second, 3);
    const std::int32_t base = static_cast<std::int32_t>(positions_.size() / 3);
    const std::size_t count = xyz.size() / 3;
    check_vertex_count(static_cast<long long>(base + count), document_.source);
    for (std::size_t v = 0; v < count; ++v) {
      const Eigen::Vector4d p = placement * Eigen::Vector4d(xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2], 1.0);
      for (int c = 0; c < 3; ++c) positions_.push_back(finite_float(p[c], "position"));
    }

    std::vector<std::int32_t> order;
    if (primitive.indices >= 0) {
      for (const double index : read_accessor(primitive.indices, 1)) {
        // Written so that NaN fails too (it compares false both ways).
        if (!(index >= 0 && index < static_cast<double>(count))) fail(fmt::format("primitive index {} out of range ({} vertices)", index, count));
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
          // JOINTS_n are unsigned bytes or shorts; anything else (a float accessor) is refused.
          const double joint = joint_sets[s][4 * v + k];
          if (!(joint >= 0 && joint <= 65535)) fail(fmt::format("JOINTS_{} value {} is not a joint index", s, joint));
          slots.emplace_back(static_cast<std::int32_t>(joint), finite_float(weight_sets[s][4 * v + k], "weight"));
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
        for (int i = 0; i < 16; ++i) matrix(i % 4, i / 4) = finite_float(matrices[16 * j + i], "inverse bind matrix entry");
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
    mesh.format_y_up_z_front = true;  // glTF 2.0 §3.4: +Y up, the front faces +Z
    if (objects_.size() > 1) mesh.objects = objects_;
    if (skin_index_ >= 0) mesh.skin = read_skin();
    return mesh;
  }

  const GltfDocument& document_;
  const tinygltf::Model& model_;
  const std::vector<int>& parent_of_;
  std::vector<int> vertex_nodes_;
  std::vector<MeshObject> objects_;  ///< one per mesh node
  std::vector<float> positions_;
  std::vector<std::int32_t> triangles_;
  std::vector<std::vector<std::pair<std::int32_t, float>>> influences_;
  int skin_index_ = -1;
};

}  // namespace

GltfMeshes read_gltf_meshes(const GltfDocument& document) { return GltfReader(document).read(); }

GltfDocument load_gltf_document(const std::filesystem::path& path) {
  GltfDocument document;
  document.source = path.string();
  const std::string bytes = read_file_bytes(path);
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&skip_image, nullptr);
  std::string error;
  std::string warning;
  const std::string base_dir = std::filesystem::absolute(path).parent_path().string();
  const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  bool loaded = false;
  try {
    loaded = binary ? loader.LoadBinaryFromMemory(&document.model, &error, &warning, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                  static_cast<unsigned int>(bytes.size()), base_dir)
                    : loader.LoadASCIIFromString(&document.model, &error, &warning, bytes.data(), static_cast<unsigned int>(bytes.size()), base_dir);
  } catch (const std::exception& thrown) {
    // tinygltf indexes some arrays unchecked with at(): a GLB whose JSON names a missing
    // element throws std::out_of_range from inside the parser (found by fuzz_glb).
    throw ParseError(fmt::format("{}: not a readable glTF file: its parser stopped ({})", document.source, first_line(thrown.what())));
  }
  if (!loaded) throw ParseError(fmt::format("{}: not a readable glTF file: {}", document.source, first_line(error.empty() ? warning : error)));

  const int nodes = static_cast<int>(document.model.nodes.size());
  document.parent_of.assign(static_cast<std::size_t>(nodes), -1);
  for (int n = 0; n < nodes; ++n) {
    for (const int child : document.model.nodes[static_cast<std::size_t>(n)].children) {
      if (child < 0 || child >= nodes) document.fail(fmt::format("node {} has invalid child {}", n, child));
      document.parent_of[static_cast<std::size_t>(child)] = n;
    }
  }
  if (!document.model.scenes.empty()) {
    const int scene = document.model.defaultScene >= 0 ? document.model.defaultScene : 0;
    if (scene >= static_cast<int>(document.model.scenes.size())) document.fail(fmt::format("missing default scene {}", scene));
    document.roots = document.model.scenes[static_cast<std::size_t>(scene)].nodes;
  } else {
    for (int n = 0; n < nodes; ++n) {
      if (document.parent_of[static_cast<std::size_t>(n)] < 0) document.roots.push_back(n);
    }
  }
  for (const int root : document.roots) {
    if (root < 0 || root >= nodes) document.fail(fmt::format("scene references missing node {}", root));
  }
  return document;
}

Eigen::Matrix4d GltfNodeTransform::local() const {
  if (matrix) return *matrix;
  Eigen::Affine3d transform = Eigen::Affine3d::Identity();
  transform.translate(translation).rotate(rotation.normalized()).scale(scale);
  return transform.matrix();
}

GltfNodeTransform gltf_node_transform(const tinygltf::Node& node) {
  GltfNodeTransform transform;
  if (node.matrix.size() == 16) {
    Eigen::Matrix4d matrix;
    for (int i = 0; i < 16; ++i) matrix(i % 4, i / 4) = node.matrix[static_cast<std::size_t>(i)];  // column-major
    transform.matrix = matrix;
    return transform;
  }
  if (node.translation.size() == 3) transform.translation = Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]);
  if (node.rotation.size() == 4) transform.rotation = Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
  if (node.scale.size() == 3) transform.scale = Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]);
  return transform;
}

std::vector<GltfNodeTransform> gltf_rest_transforms(const GltfDocument& document) {
  std::vector<GltfNodeTransform> rest;
  for (const tinygltf::Node& node : document.model.nodes) rest.push_back(gltf_node_transform(node));
  return rest;
}

std::vector<Eigen::Matrix4d> local_matrices(const std::vector<GltfNodeTransform>& transforms) {
  std::vector<Eigen::Matrix4d> local;
  for (const GltfNodeTransform& transform : transforms) local.push_back(transform.local());
  return local;
}

std::vector<Eigen::Matrix4d> gltf_world_transforms(const GltfDocument& document, const std::vector<Eigen::Matrix4d>& local) {
  std::vector<Eigen::Matrix4d> world(local.size(), Eigen::Matrix4d::Identity());
  std::vector<std::pair<int, int>> stack;  // (node, depth)
  for (const int root : document.roots) {
    world[static_cast<std::size_t>(root)] = local[static_cast<std::size_t>(root)];
    stack.emplace_back(root, 0);
  }
  while (!stack.empty()) {
    const auto [node, depth] = stack.back();
    stack.pop_back();
    if (depth > 1000) document.fail("node hierarchy is cyclic or deeper than 1000");
    for (const int child : document.model.nodes[static_cast<std::size_t>(node)].children) {
      world[static_cast<std::size_t>(child)] = world[static_cast<std::size_t>(node)] * local[static_cast<std::size_t>(child)];
      stack.emplace_back(child, depth + 1);
    }
  }
  return world;
}

Vertices pose_gltf_meshes(const GltfDocument& document, const GltfMeshes& meshes, const std::vector<Eigen::Matrix4d>& world,
                          const std::vector<Eigen::Matrix4d>& rest_world_inverse) {
  const Mesh& bind = meshes.mesh;
  std::vector<Eigen::Matrix4d> joint_matrices;
  if (bind.skin) {
    const std::vector<int>& joint_nodes = document.model.skins[static_cast<std::size_t>(meshes.skin)].joints;
    for (std::size_t j = 0; j < joint_nodes.size(); ++j) {
      joint_matrices.push_back(world[static_cast<std::size_t>(joint_nodes[j])] * bind.skin->inverse_bind_matrices[j].cast<double>());
    }
  }
  Vertices posed(bind.vertex_count(), 3);
  for (Eigen::Index v = 0; v < bind.vertex_count(); ++v) {
    const Eigen::Vector4d at_rest(bind.vertices(v, 0), bind.vertices(v, 1), bind.vertices(v, 2), 1.0);
    Eigen::Matrix4d blend = Eigen::Matrix4d::Zero();
    double total = 0;
    if (bind.skin) {
      for (Eigen::Index k = 0; k < bind.skin->vertex_weights.cols(); ++k) {
        const double w = bind.skin->vertex_weights(v, k);
        const int joint = bind.skin->vertex_joints(v, k);
        if (w <= 0 || joint < 0 || joint >= static_cast<int>(joint_matrices.size())) continue;
        blend += w * joint_matrices[static_cast<std::size_t>(joint)];
        total += w;
      }
    }
    Eigen::Vector4d p;
    const std::size_t node = static_cast<std::size_t>(meshes.vertex_nodes[static_cast<std::size_t>(v)]);
    if (total > 0) {
      p = (blend / total) * at_rest;  // weights renormalised, as viewers do
    } else if (document.model.nodes[node].skin < 0) {
      p = world[node] * rest_world_inverse[node] * at_rest;  // unskinned: rigidly with its node
    } else {
      p = at_rest;
    }
    posed.row(v) = p.head<3>().cast<float>().transpose();
  }
  return posed;
}

}  // namespace skinpose
