#include "support/test_meshes.h"

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/rig/skeleton.h"

namespace skinpose::test {

Mesh icosphere(int subdivisions) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<Eigen::Vector3f> points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> faces = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                                           {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                           {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                                           {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (auto& p : points) p.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoint.find(key);
      if (found != midpoint.end()) return found->second;
      points.push_back((points[a] + points[b]).normalized());
      return midpoint[key] = static_cast<int>(points.size()) - 1;
    };
    std::vector<std::array<int, 3>> refined;
    for (const auto& f : faces) {
      const int ab = middle(f[0], f[1]), bc = middle(f[1], f[2]), ca = middle(f[2], f[0]);
      refined.push_back({f[0], ab, ca});
      refined.push_back({f[1], bc, ab});
      refined.push_back({f[2], ca, bc});
      refined.push_back({ab, bc, ca});
    }
    faces = std::move(refined);
  }
  Mesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t v = 0; v < points.size(); ++v) mesh.vertices.row(static_cast<Eigen::Index>(v)) = points[v].transpose();
  mesh.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    mesh.triangles.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
  }
  return mesh;
}

Mesh grid(int nx, int ny) {
  Mesh mesh;
  mesh.vertices.resize((nx + 1) * (ny + 1), 3);
  auto index = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) mesh.vertices.row(index(i, j)) << static_cast<float>(i) / nx, static_cast<float>(j) / ny, 0.0f;
  }
  mesh.triangles.resize(2 * nx * ny, 3);
  int f = 0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      mesh.triangles.row(f++) << index(i, j), index(i + 1, j), index(i + 1, j + 1);
      mesh.triangles.row(f++) << index(i, j), index(i + 1, j + 1), index(i, j + 1);
    }
  }
  return mesh;
}

Mesh cube(bool open_top) {
  Mesh mesh;
  mesh.vertices.resize(8, 3);
  for (int v = 0; v < 8; ++v) mesh.vertices.row(v) << static_cast<float>(v & 1), static_cast<float>((v >> 1) & 1), static_cast<float>((v >> 2) & 1);
  // Quads, outward: x=0, x=1, y=0, y=1 (top, last), z=0, z=1.
  const int ordered[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  std::vector<int> faces_used = {0, 1, 2, 4, 5};
  if (!open_top) faces_used.insert(faces_used.begin() + 3, 3);
  mesh.triangles.resize(static_cast<Eigen::Index>(faces_used.size() * 2), 3);
  int f = 0;
  for (const int q : faces_used) {
    mesh.triangles.row(f++) << ordered[q][0], ordered[q][1], ordered[q][2];
    mesh.triangles.row(f++) << ordered[q][0], ordered[q][2], ordered[q][3];
  }
  return mesh;
}

Mesh seam_split_cube() {
  const Mesh closed = cube();
  Mesh split;
  split.vertices.resize(24, 3);
  split.triangles.resize(12, 3);
  for (int q = 0; q < 6; ++q) {
    // Triangles 2q and 2q+1 share corners 0 and 2 of the quad.
    const auto first = closed.triangles.row(2 * q);
    const auto second = closed.triangles.row(2 * q + 1);
    const int corners[4] = {first(0), first(1), first(2), second(2)};
    for (int c = 0; c < 4; ++c) split.vertices.row(4 * q + c) = closed.vertices.row(corners[c]);
    split.triangles.row(2 * q) << 4 * q, 4 * q + 1, 4 * q + 2;
    split.triangles.row(2 * q + 1) << 4 * q, 4 * q + 2, 4 * q + 3;
  }
  return split;
}

Mesh merged_objects(const std::vector<std::pair<std::string, Mesh>>& objects) {
  Mesh out;
  int vertices = 0, triangles = 0;
  for (const auto& [name, mesh] : objects) {
    out.objects.push_back({name, vertices, mesh.vertex_count(), triangles, mesh.triangle_count()});
    vertices += mesh.vertex_count();
    triangles += mesh.triangle_count();
  }
  out.vertices.resize(vertices, 3);
  out.triangles.resize(triangles, 3);
  for (std::size_t o = 0; o < objects.size(); ++o) {
    const MeshObject& object = out.objects[o];
    const Mesh& mesh = objects[o].second;
    out.vertices.middleRows(object.first_vertex, object.vertex_count) = mesh.vertices;
    out.triangles.middleRows(object.first_triangle, object.triangle_count) = (mesh.triangles.array() + object.first_vertex).matrix();
  }
  return out;
}

Mesh two_tetrahedra() {
  Mesh mesh;
  mesh.vertices.resize(8, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 0, 0, 6, 0, 0, 5, 1, 0, 5, 0, 1;
  mesh.triangles.resize(8, 3);
  mesh.triangles << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 4, 6, 5, 4, 5, 7, 4, 7, 6, 5, 6, 7;
  return mesh;
}

Mesh joined(const std::vector<std::tuple<Mesh, float, Eigen::RowVector3f>>& parts) {
  Mesh out;
  for (const auto& [mesh, scale, offset] : parts) {
    const Eigen::Index first = out.vertices.rows();
    out.vertices.conservativeResize(first + mesh.vertices.rows(), 3);
    out.vertices.bottomRows(mesh.vertices.rows()) = (scale * mesh.vertices).rowwise() + offset;
    const Eigen::Index faces = out.triangles.rows();
    out.triangles.conservativeResize(faces + mesh.triangles.rows(), 3);
    out.triangles.bottomRows(mesh.triangles.rows()) = mesh.triangles.array() + static_cast<std::int32_t>(first);
  }
  return out;
}

Skin chain_skin(int vertex_count, int joint_count) {
  Skin skin;
  for (int j = 0; j < joint_count; ++j) {
    skin.joint_names.push_back(fmt::format("joint_{}", j));
    skin.joint_parents.push_back(j - 1);
  }
  skin.inverse_bind_matrices.assign(static_cast<std::size_t>(joint_count), Eigen::Matrix4f::Identity());
  skin.vertex_joints = JointIndices::Zero(vertex_count, 1);
  skin.vertex_weights = JointWeights::Ones(vertex_count, 1);
  return skin;
}

ScratchDir::ScratchDir() {
  std::random_device entropy;
  root_ = std::filesystem::temp_directory_path() / fmt::format("skinpose-test-{:08x}{:08x}", entropy(), entropy());
  std::filesystem::create_directories(root_);
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(root_, ignored);
}

std::filesystem::path ScratchDir::write(std::string_view name, std::string_view content) const {
  const std::filesystem::path file = path(name);
  std::filesystem::create_directories(file.parent_path());
  std::ofstream stream(file, std::ios::binary);
  stream.write(content.data(), static_cast<std::streamsize>(content.size()));
  return file;
}

JointPositions standing_skeleton() {
  JointPositions joints(human_skeleton().joint_count(), 3);
  const auto set = [&](const char* name, float x, float y, float z) { joints.row(human_skeleton().index(name)) << x, y, z; };
  set("pelvis", 0, 1.0f, 0);
  set("spine1", 0, 1.1f, 0), set("spine2", 0, 1.25f, 0), set("spine3", 0, 1.4f, 0), set("neck", 0, 1.55f, 0), set("head", 0, 1.65f, 0);
  for (const float side : {1.0f, -1.0f}) {
    const std::string prefix = side > 0 ? "left_" : "right_";
    const auto at = [&](const char* name, float x, float y, float z) { set((prefix + name).c_str(), side * x, y, z); };
    at("hip", 0.1f, 0.95f, 0), at("knee", 0.1f, 0.5f, 0), at("ankle", 0.1f, 0.08f, 0), at("foot", 0.1f, 0.02f, 0.12f);
    at("collar", 0.08f, 1.45f, 0), at("shoulder", 0.18f, 1.45f, 0), at("elbow", 0.38f, 1.25f, 0), at("wrist", 0.55f, 1.08f, 0),
        at("hand", 0.62f, 1.01f, 0);
  }
  return joints;
}

namespace {

/// Appends an ellipsoid from `a` to `b` (radius `radius` across, reaching `radius` past both ends).
void append_ellipsoid(Mesh& body, const Eigen::Vector3f& a, const Eigen::Vector3f& b, float radius) {
  const Mesh sphere = icosphere(2);
  const Eigen::Vector3f axis = (b - a).norm() > 0 ? Eigen::Vector3f((b - a).normalized()) : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f side = axis.unitOrthogonal(), other = axis.cross(side);
  const float half_length = 0.5f * (b - a).norm() + radius;
  const Eigen::Vector3f center = 0.5f * (a + b);
  const Eigen::Index base = body.vertices.rows();
  body.vertices.conservativeResize(base + sphere.vertices.rows(), 3);
  for (Eigen::Index v = 0; v < sphere.vertices.rows(); ++v) {
    const Eigen::Vector3f p = sphere.vertices.row(v).transpose();
    body.vertices.row(base + v) = (center + half_length * p.x() * axis + radius * p.y() * side + radius * p.z() * other).transpose();
  }
  const Eigen::Index first = body.triangles.rows();
  body.triangles.conservativeResize(first + sphere.triangles.rows(), 3);
  body.triangles.bottomRows(sphere.triangles.rows()) = sphere.triangles.array() + static_cast<std::int32_t>(base);
  // (axis, side, axis × side) is right-handed, so the sphere's outward winding is kept.
}

}  // namespace

Mesh ellipsoid_body() {
  Mesh body = skinned_ellipsoid_body();
  body.skin.reset();
  return body;
}

Mesh skinned_ellipsoid_body() {
  const JointPositions joints = standing_skeleton();
  const auto& parents = human_skeleton().joint_parents();
  Mesh body;
  body.vertices.resize(0, 3);
  body.triangles.resize(0, 3);
  std::vector<int> owner;  // the joint each ellipsoid's vertices follow
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    const int parent = parents[static_cast<std::size_t>(j)];
    if (parent < 0) continue;
    const std::string_view name = human_skeleton().name(static_cast<std::size_t>(j));
    const bool limb = name.find("knee") != std::string_view::npos || name.find("ankle") != std::string_view::npos ||
                      name.find("elbow") != std::string_view::npos || name.find("wrist") != std::string_view::npos;
    const float radius = name.find("spine") != std::string_view::npos ? 0.12f : name.find("foot") != std::string_view::npos ? 0.04f : limb ? 0.055f : 0.05f;
    append_ellipsoid(body, joints.row(parent).transpose(), joints.row(j).transpose(), radius);
    owner.resize(static_cast<std::size_t>(body.vertices.rows()), parent);
  }
  const Eigen::Vector3f head = joints.row(human_skeleton().index("head")).transpose();
  append_ellipsoid(body, head + Eigen::Vector3f(0, 0.02f, 0.01f), head + Eigen::Vector3f(0, 0.1f, 0.01f), 0.09f);
  owner.resize(static_cast<std::size_t>(body.vertices.rows()), human_skeleton().index("head"));

  Skin skin;
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    skin.joint_names.emplace_back(human_skeleton().name(static_cast<std::size_t>(j)));
    skin.joint_parents.push_back(parents[static_cast<std::size_t>(j)]);
    Eigen::Matrix4f inverse_bind = Eigen::Matrix4f::Identity();
    inverse_bind.block<3, 1>(0, 3) = -joints.row(j).transpose();
    skin.inverse_bind_matrices.push_back(inverse_bind);
  }
  skin.vertex_joints = JointIndices::Zero(body.vertices.rows(), 1);
  skin.vertex_weights = JointWeights::Ones(body.vertices.rows(), 1);
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) skin.vertex_joints(v, 0) = owner[static_cast<std::size_t>(v)];
  body.skin = std::move(skin);
  return body;
}

}  // namespace skinpose::test
