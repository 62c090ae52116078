#include "skinpose/render/mesh_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

#include "skinpose/mesh/geometry.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

const Eigen::Vector3f kClay(0.78f, 0.74f, 0.70f);
const Eigen::Vector3f kBackground(0.96f, 0.96f, 0.97f);

Eigen::Vector3f hsv(float hue, float saturation, float value) {
  const float h = std::fmod(hue, 1.0f) * 6.0f;
  const int sector = static_cast<int>(h);
  const float f = h - static_cast<float>(sector);
  const float p = value * (1 - saturation), q = value * (1 - saturation * f), t = value * (1 - saturation * (1 - f));
  switch (sector % 6) {
    case 0: return {value, t, p};
    case 1: return {q, value, p};
    case 2: return {p, value, t};
    case 3: return {p, q, value};
    case 4: return {t, p, value};
    default: return {value, p, q};
  }
}

Vertices vertex_normals(const Vertices& vertices, const Triangles& triangles) {
  Vertices normals = Vertices::Zero(vertices.rows(), 3);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    const Eigen::Vector3f a = vertices.row(triangles(f, 0)), b = vertices.row(triangles(f, 1)), c = vertices.row(triangles(f, 2));
    const Eigen::RowVector3f n = (b - a).cross(c - a).transpose();  // area-weighted
    for (int k = 0; k < 3; ++k) normals.row(triangles(f, k)) += n;
  }
  for (Eigen::Index v = 0; v < normals.rows(); ++v) {
    const float length = normals.row(v).norm();
    normals.row(v) = length > 0 ? Eigen::RowVector3f(normals.row(v) / length) : Eigen::RowVector3f(0, 0, 1);
  }
  return normals;
}

}  // namespace

Eigen::Vector3f joint_color(int joint) {
  return hsv(0.61803398875f * static_cast<float>(joint) + 0.05f, 0.55f + 0.25f * static_cast<float>(joint % 2), 0.92f);
}

Image render_panels(const std::vector<RenderPanel>& panels, const RenderOptions& options) {
  if (panels.empty()) throw InvalidInputError("render: no meshes to draw");
  const int columns = options.columns > 0 ? std::min<int>(options.columns, static_cast<int>(panels.size())) : static_cast<int>(panels.size());
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  const int width = options.panel_width, height = options.panel_height;
  Image image(columns * width, rows * height, 0);
  std::vector<float> depth(static_cast<std::size_t>(image.width) * image.height, -std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    for (int c = 0; c < 3; ++c) image.rgb[i + c] = static_cast<std::uint8_t>(255.0f * kBackground[c]);
  }

  const Eigen::Matrix3f turn = Eigen::AngleAxisf(options.yaw_degrees * static_cast<float>(std::numbers::pi / 180.0), Eigen::Vector3f::UnitY()).toRotationMatrix();
  // One scale for all panels: the largest extent must fit a panel with a margin.
  std::vector<Vertices> turned(panels.size());
  float extent = 0.0f;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    if (panels[p].mesh == nullptr || panels[p].mesh->vertex_count() == 0) throw InvalidInputError("render: empty mesh");
    turned[p] = panels[p].mesh->vertices * turn.transpose();
    const BoundingBox box = bounding_box(turned[p]);
    extent = std::max({extent, box.extent().y() / static_cast<float>(height), box.extent().x() / static_cast<float>(width)});
  }
  const float scale = 0.9f / std::max(extent, 1e-12f);
  const Eigen::Vector3f light = Eigen::Vector3f(-0.4f, 0.6f, 1.0f).normalized();

  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Mesh& mesh = *panels[p].mesh;
    const Vertices& vertices = turned[p];
    const Vertices normals = vertex_normals(vertices, mesh.triangles);
    const BoundingBox box = bounding_box(vertices);
    const int origin_x = static_cast<int>(p % columns) * width, origin_y = static_cast<int>(p / columns) * height;
    auto to_screen = [&](Eigen::Index v) {
      return Eigen::Vector3f(origin_x + 0.5f * width + scale * (vertices(v, 0) - box.center().x()),
                             origin_y + 0.5f * height - scale * (vertices(v, 1) - box.center().y()), vertices(v, 2));
    };
    auto color_of = [&](Eigen::Index v) -> Eigen::Vector3f { return panels[p].colors.rows() > 0 ? Eigen::Vector3f(panels[p].colors.row(v)) : kClay; };
    auto shade = [&](const Eigen::Vector3f& normal, const Eigen::Vector3f& base) {
      const float lambert = std::max(0.0f, normal.normalized().dot(light));
      return Eigen::Vector3f((0.35f + 0.65f * lambert) * base);
    };
    auto put = [&](int x, int y, float z, const Eigen::Vector3f& color) {
      if (x < origin_x || x >= origin_x + width || y < origin_y || y >= origin_y + height) return;
      float& stored = depth[static_cast<std::size_t>(y) * image.width + x];
      if (z <= stored) return;
      stored = z;
      std::uint8_t* out = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>(std::clamp(color[c], 0.0f, 1.0f) * 255.0f + 0.5f);
    };
    if (mesh.triangle_count() == 0) {
      for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
        const Eigen::Vector3f s = to_screen(v);
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) put(static_cast<int>(s.x()) + dx, static_cast<int>(s.y()) + dy, s.z(), shade({0, 0, 1}, color_of(v)));
        }
      }
      continue;
    }
    for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
      const Eigen::Index a = mesh.triangles(f, 0), b = mesh.triangles(f, 1), c = mesh.triangles(f, 2);
      const Eigen::Vector3f sa = to_screen(a), sb = to_screen(b), sc = to_screen(c);
      const float area = (sb.x() - sa.x()) * (sc.y() - sa.y()) - (sb.y() - sa.y()) * (sc.x() - sa.x());
      if (std::abs(area) < 1e-12f) continue;
      const int x0 = std::max(origin_x, static_cast<int>(std::floor(std::min({sa.x(), sb.x(), sc.x()}))));
      const int x1 = std::min(origin_x + width - 1, static_cast<int>(std::ceil(std::max({sa.x(), sb.x(), sc.x()}))));
      const int y0 = std::max(origin_y, static_cast<int>(std::floor(std::min({sa.y(), sb.y(), sc.y()}))));
      const int y1 = std::min(origin_y + height - 1, static_cast<int>(std::ceil(std::max({sa.y(), sb.y(), sc.y()}))));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const float px = static_cast<float>(x) + 0.5f, py = static_cast<float>(y) + 0.5f;
          const float wa = ((sb.x() - px) * (sc.y() - py) - (sb.y() - py) * (sc.x() - px)) / area;
          const float wb = ((sc.x() - px) * (sa.y() - py) - (sc.y() - py) * (sa.x() - px)) / area;
          const float wc = 1.0f - wa - wb;
          if (wa < 0 || wb < 0 || wc < 0) continue;
          const float z = wa * sa.z() + wb * sb.z() + wc * sc.z();
          Eigen::Vector3f normal = wa * normals.row(a) + wb * normals.row(b) + wc * normals.row(c);
          if (normal.z() < 0) normal = -normal;  // back faces of open meshes still read
          put(x, y, z, shade(normal, wa * color_of(a) + wb * color_of(b) + wc * color_of(c)));
        }
      }
    }
  }
  return image;
}

}  // namespace skinpose
