#include "skinpose/mesh/mesh_info.h"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "skinpose/mesh/topology.h"
#include "skinpose/util/error.h"

namespace skinpose {

MeshInfo describe_mesh(const Mesh& mesh, const std::string& file, const FrameOptions& frame) {
  MeshInfo info;
  info.file = file;
  info.vertices = mesh.vertex_count();
  info.triangles = mesh.triangle_count();
  info.bounds = bounding_box(mesh.vertices);
  info.surface_area = surface_area(mesh);
  const Components components = connected_components(mesh.vertex_count(), mesh.triangles);
  info.components = components.count - components.isolated_vertices;
  info.isolated_vertices = components.isolated_vertices;
  const EdgeIncidence incidence = edge_incidence(mesh.triangles);
  info.edges = incidence.edge_count;
  info.boundary_edges = incidence.boundary_edges;
  info.non_manifold_edges = incidence.non_manifold_edges;
  info.degenerate_triangles = count_degenerate_triangles(mesh);
  info.euler_characteristic = euler_characteristic(mesh.triangles);
  info.closed = info.triangles > 0 && info.boundary_edges == 0;
  info.skin_joints = mesh.skin ? mesh.skin->joint_count() : 0;
  for (const MeshObject& object : mesh.objects) info.objects.push_back(object.name);
  info.orientation = resolve_orientation(mesh, frame);
  try {
    info.meters_per_unit = canonical_frame(mesh, frame, file).scale;
  } catch (const InvalidInputError&) {
    info.meters_per_unit = 0;  // no area and no extent: info still describes it
  }
  return info;
}

std::string mesh_info_json(const MeshInfo& info) {
  const auto vector = [](const Eigen::Vector3f& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  nlohmann::json json = {
      {"file", info.file},
      {"vertices", info.vertices},
      {"triangles", info.triangles},
      {"edges", info.edges},
      {"bounds", {{"min", vector(info.bounds.lower)}, {"max", vector(info.bounds.upper)}}},
      {"surface_area", info.surface_area},
      {"components", info.components},
      {"isolated_vertices", info.isolated_vertices},
      {"boundary_edges", info.boundary_edges},
      {"non_manifold_edges", info.non_manifold_edges},
      {"degenerate_triangles", info.degenerate_triangles},
      {"euler_characteristic", info.euler_characteristic},
      {"closed", info.closed},
      {"skin", info.skin_joints > 0},
      {"skin_joints", info.skin_joints},
      {"objects", info.objects},
      {"up", axis_name(info.orientation.up)},
      {"front", axis_name(info.orientation.front)},
      {"orientation", info.orientation.evidence},
      {"meters_per_unit", info.meters_per_unit},
  };
  return json.dump(2);
}

std::string mesh_info_text(const MeshInfo& info) {
  const Eigen::Vector3f size = info.bounds.extent();
  std::string text = fmt::format("{}\n", info.file);
  text += fmt::format("  vertices      {}\n", info.vertices);
  text += fmt::format("  triangles     {}\n", info.triangles);
  text += fmt::format("  edges         {}\n", info.edges);
  text += fmt::format("  bounds        [{:.4g}, {:.4g}, {:.4g}] .. [{:.4g}, {:.4g}, {:.4g}]  (size {:.4g} x {:.4g} x {:.4g})\n",
                      info.bounds.lower.x(), info.bounds.lower.y(), info.bounds.lower.z(), info.bounds.upper.x(),
                      info.bounds.upper.y(), info.bounds.upper.z(), size.x(), size.y(), size.z());
  text += fmt::format("  surface area  {:.6g}\n", info.surface_area);
  text += fmt::format("  components    {}{}\n", info.components,
                      info.isolated_vertices > 0 ? fmt::format(" (+{} isolated vertices)", info.isolated_vertices) : "");
  text += fmt::format("  closed        {} ({} boundary edges, {} non-manifold edges, Euler characteristic {})\n",
                      info.closed ? "yes" : "no", info.boundary_edges, info.non_manifold_edges, info.euler_characteristic);
  text += fmt::format("  degenerate    {} triangles\n", info.degenerate_triangles);
  text += fmt::format("  skin          {}\n", info.skin_joints > 0 ? fmt::format("{} joints", info.skin_joints) : "none");
  if (!info.objects.empty()) {
    constexpr std::size_t kNamed = 6;
    const std::vector<std::string> named(info.objects.begin(), info.objects.begin() + static_cast<std::ptrdiff_t>(std::min(kNamed, info.objects.size())));
    text += fmt::format("  objects       {}: {}{}\n", info.objects.size(), fmt::join(named, ", "), info.objects.size() > kNamed ? ", …" : "");
  }
  text += fmt::format("  frame         up {}, front {} ({}); {}\n", axis_name(info.orientation.up), axis_name(info.orientation.front),
                      info.orientation.evidence, info.meters_per_unit > 0 ? fmt::format("{:g} m per unit", info.meters_per_unit) : "no size");
  return text;
}

}  // namespace skinpose
