#include "skinpose/io/mesh_bytes.h"

#include <vector>

namespace skinpose {
namespace {

template <typename Matrix>
void put_matrix(ByteWriter& out, const Matrix& matrix) {
  out.put<std::uint64_t>(static_cast<std::uint64_t>(matrix.cols()));
  out.put_array(matrix.data(), static_cast<std::uint64_t>(matrix.size()));
}

template <typename Matrix>
void get_matrix(ByteReader& in, Matrix& matrix) {
  const auto cols = in.get<std::uint64_t>();
  const std::uint64_t count = in.get_count(sizeof(typename Matrix::Scalar));
  const bool fits = cols == 0 ? count == 0 : count % cols == 0 && (Matrix::ColsAtCompileTime == Eigen::Dynamic || cols == static_cast<std::uint64_t>(Matrix::ColsAtCompileTime));
  if (!fits) throw ParseError("a mesh's bytes hold a matrix of the wrong shape");
  matrix.resize(static_cast<Eigen::Index>(cols == 0 ? 0 : count / cols), static_cast<Eigen::Index>(cols));
  in.get_values(matrix.data(), count);
}

}  // namespace

void put_mesh(ByteWriter& out, const Mesh& mesh) {
  put_matrix(out, mesh.vertices);
  put_matrix(out, mesh.triangles);
  put_matrix(out, mesh.texcoords);
  put_matrix(out, mesh.triangle_texcoords);
  out.put<std::uint8_t>(mesh.format_y_up_z_front);
  out.put<std::uint64_t>(mesh.objects.size());
  for (const MeshObject& object : mesh.objects) {
    out.put_string(object.name);
    const std::int32_t ranges[4] = {object.first_vertex, object.vertex_count, object.first_triangle, object.triangle_count};
    out.put_array(ranges, 4);
  }
  out.put<std::uint8_t>(mesh.skin.has_value());
  if (!mesh.skin) return;
  const Skin& skin = *mesh.skin;
  out.put<std::uint64_t>(skin.joint_names.size());
  for (const std::string& name : skin.joint_names) out.put_string(name);
  out.put_array(skin.joint_parents.data(), skin.joint_parents.size());
  std::vector<float> inverse_binds;  // 16 floats a joint, column-major
  for (const Eigen::Matrix4f& matrix : skin.inverse_bind_matrices) inverse_binds.insert(inverse_binds.end(), matrix.data(), matrix.data() + 16);
  out.put_array(inverse_binds.data(), inverse_binds.size());
  put_matrix(out, skin.vertex_joints);
  put_matrix(out, skin.vertex_weights);
}

Mesh get_mesh(ByteReader& in) {
  Mesh mesh;
  get_matrix(in, mesh.vertices);
  get_matrix(in, mesh.triangles);
  get_matrix(in, mesh.texcoords);
  get_matrix(in, mesh.triangle_texcoords);
  mesh.format_y_up_z_front = in.get<std::uint8_t>() != 0;
  // Each object takes at least its name's count and its ranges' count.
  mesh.objects.resize(in.get_count(2 * sizeof(std::uint64_t)));
  for (MeshObject& object : mesh.objects) {
    object.name = in.get_string();
    std::int32_t ranges[4];
    if (in.get_count(sizeof(std::int32_t)) != 4) throw ParseError("a mesh's bytes hold a cut object");
    in.get_values(ranges, 4);
    object = {std::move(object.name), ranges[0], ranges[1], ranges[2], ranges[3]};
  }
  if (in.get<std::uint8_t>() == 0) return mesh;
  Skin& skin = mesh.skin.emplace();
  skin.joint_names.resize(in.get_count(sizeof(std::uint64_t)));
  for (std::string& name : skin.joint_names) name = in.get_string();
  skin.joint_parents.resize(in.get_count(sizeof(int)));
  in.get_values(skin.joint_parents.data(), skin.joint_parents.size());
  std::vector<float> inverse_binds(in.get_count(sizeof(float)));
  in.get_values(inverse_binds.data(), inverse_binds.size());
  if (inverse_binds.size() % 16 != 0) throw ParseError("a mesh's bytes hold a cut inverse bind matrix");
  for (std::size_t at = 0; at < inverse_binds.size(); at += 16) skin.inverse_bind_matrices.emplace_back(Eigen::Map<const Eigen::Matrix4f>(inverse_binds.data() + at));
  get_matrix(in, skin.vertex_joints);
  get_matrix(in, skin.vertex_weights);
  return mesh;
}

void put_animation(ByteWriter& out, const AnimationFrames& animation) {
  out.put_string(animation.name);
  out.put_array(animation.times.data(), animation.times.size());
  out.put<std::uint64_t>(animation.frames.size());
  for (const Mesh& frame : animation.frames) put_mesh(out, frame);
}

AnimationFrames get_animation(ByteReader& in) {
  AnimationFrames animation;
  animation.name = in.get_string();
  animation.times.resize(in.get_count(sizeof(double)));
  in.get_values(animation.times.data(), animation.times.size());
  // Each frame takes at least its matrices' shapes and counts.
  animation.frames.resize(in.get_count(8 * sizeof(std::uint64_t)));
  for (Mesh& frame : animation.frames) frame = get_mesh(in);
  return animation;
}

}  // namespace skinpose
