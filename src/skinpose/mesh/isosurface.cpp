#include "skinpose/mesh/isosurface.h"

#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose {

namespace {

constexpr int kMaxPointsPerSide = 512;
constexpr float kZeroBand = 1e-7f;

/// The six tetrahedra of a cube around its diagonal 0 → 7, corners numbered x + 2y + 4z:
/// one per order of the three axes, walking 0 → +first → +second → 7.
constexpr std::array<std::array<int, 4>, 6> kTetrahedra = {{{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}}};

class Mesher {
 public:
  Mesher(const std::function<float(const Eigen::Vector3f&)>& field, const Eigen::Vector3f& lower, float spacing, const Eigen::Array3i& points)
      : lower_(lower), spacing_(spacing), points_(points) {
    values_.resize(static_cast<std::size_t>(points.prod()));
    for (int z = 0; z < points.z(); ++z) {
      for (int y = 0; y < points.y(); ++y) {
        for (int x = 0; x < points.x(); ++x) {
          const float value = field(position(x, y, z));
          values_[static_cast<std::size_t>(index(x, y, z))] = std::abs(value) < kZeroBand || !std::isfinite(value) ? kZeroBand : value;
        }
      }
    }
  }

  Mesh run() {
    for (int z = 0; z + 1 < points_.z(); ++z) {
      for (int y = 0; y + 1 < points_.y(); ++y) {
        for (int x = 0; x + 1 < points_.x(); ++x) cube(x, y, z);
      }
    }
    Mesh mesh;
    mesh.vertices.resize(static_cast<Eigen::Index>(vertices_.size()), 3);
    for (std::size_t v = 0; v < vertices_.size(); ++v) mesh.vertices.row(static_cast<Eigen::Index>(v)) = vertices_[v].transpose();
    mesh.triangles.resize(static_cast<Eigen::Index>(triangles_.size()), 3);
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
      for (int c = 0; c < 3; ++c) mesh.triangles(static_cast<Eigen::Index>(t), c) = triangles_[t][static_cast<std::size_t>(c)];
    }
    return mesh;
  }

 private:
  long long index(int x, int y, int z) const { return x + static_cast<long long>(points_.x()) * (y + static_cast<long long>(points_.y()) * z); }
  Eigen::Vector3f position(int x, int y, int z) const { return lower_ + spacing_ * Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)); }
  Eigen::Vector3f position(long long i) const {
    const long long x = i % points_.x(), y = (i / points_.x()) % points_.y(), z = i / (static_cast<long long>(points_.x()) * points_.y());
    return position(static_cast<int>(x), static_cast<int>(y), static_cast<int>(z));
  }
  float value(long long i) const { return values_[static_cast<std::size_t>(i)]; }

  /// The surface vertex on the grid edge a–b (one end inside, one outside), made once.
  int crossing(long long a, long long b) {
    if (a > b) std::swap(a, b);
    const auto key = static_cast<unsigned long long>(a) * static_cast<unsigned long long>(points_.prod()) + static_cast<unsigned long long>(b);
    const auto [entry, inserted] = crossings_.try_emplace(key, static_cast<int>(vertices_.size()));
    if (inserted) {
      const float fa = value(a), fb = value(b);
      const float t = fa / (fa - fb);
      vertices_.push_back(position(a) + t * (position(b) - position(a)));
    }
    return entry->second;
  }

  /// A triangle over the crossings, wound so that its normal points from the tetrahedron's
  /// inside corners to its outside ones.
  void emit(int a, int b, int c, const Eigen::Vector3f& outward) {
    const Eigen::Vector3f normal = (vertices_[static_cast<std::size_t>(b)] - vertices_[static_cast<std::size_t>(a)])
                                       .cross(vertices_[static_cast<std::size_t>(c)] - vertices_[static_cast<std::size_t>(a)]);
    if (normal.dot(outward) < 0.0f) std::swap(b, c);
    triangles_.push_back({a, b, c});
  }

  void tetrahedron(const std::array<long long, 4>& corner) {
    std::array<long long, 4> inside{}, outside{};
    int in = 0, out = 0;
    for (const long long c : corner) (value(c) < 0.0f ? inside[static_cast<std::size_t>(in++)] : outside[static_cast<std::size_t>(out++)]) = c;
    if (in == 0 || out == 0) return;
    Eigen::Vector3f inner = Eigen::Vector3f::Zero(), outer = Eigen::Vector3f::Zero();
    for (int i = 0; i < in; ++i) inner += position(inside[static_cast<std::size_t>(i)]) / static_cast<float>(in);
    for (int o = 0; o < out; ++o) outer += position(outside[static_cast<std::size_t>(o)]) / static_cast<float>(out);
    const Eigen::Vector3f outward = outer - inner;
    if (in == 1 || out == 1) {  // one corner cut off: a triangle
      const long long lone = in == 1 ? inside[0] : outside[0];
      const std::array<long long, 4>& others = in == 1 ? outside : inside;
      emit(crossing(lone, others[0]), crossing(lone, others[1]), crossing(lone, others[2]), outward);
      return;
    }
    // Two and two: a quad through the four crossing edges, in cyclic order.
    const int p = crossing(inside[0], outside[0]), q = crossing(inside[0], outside[1]);
    const int r = crossing(inside[1], outside[1]), s = crossing(inside[1], outside[0]);
    emit(p, q, r, outward);
    emit(p, r, s, outward);
  }

  void cube(int x, int y, int z) {
    std::array<long long, 8> corner{};
    for (int c = 0; c < 8; ++c) corner[static_cast<std::size_t>(c)] = index(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1));
    for (const auto& tet : kTetrahedra) {
      tetrahedron({corner[static_cast<std::size_t>(tet[0])], corner[static_cast<std::size_t>(tet[1])], corner[static_cast<std::size_t>(tet[2])],
                   corner[static_cast<std::size_t>(tet[3])]});
    }
  }

  Eigen::Vector3f lower_;
  float spacing_;
  Eigen::Array3i points_;
  std::vector<float> values_;
  std::unordered_map<unsigned long long, int> crossings_;
  std::vector<Eigen::Vector3f> vertices_;
  std::vector<std::array<int, 3>> triangles_;
};

}  // namespace

Mesh isosurface(const std::function<float(const Eigen::Vector3f&)>& field, const Eigen::Vector3f& lower, const Eigen::Vector3f& upper,
                float spacing) {
  if (!(spacing > 0.0f) || !lower.allFinite() || !upper.allFinite()) throw InvalidInputError("isosurface: the grid spacing must be positive and the box finite");
  Eigen::Array3i points;
  for (int axis = 0; axis < 3; ++axis) {
    const double count = std::ceil((upper[axis] - lower[axis]) / spacing) + 1.0;
    if (!(count >= 2.0) || count > kMaxPointsPerSide) {
      throw InvalidInputError(fmt::format("isosurface: {} grid points along axis {} (2 to {})", count, axis, kMaxPointsPerSide));
    }
    points[axis] = static_cast<int>(count);
  }
  return Mesher(field, lower, spacing, points).run();
}

}  // namespace skinpose
