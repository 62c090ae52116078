#include "skinpose/mesh/orientation.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <fmt/format.h>

#include "skinpose/mesh/joint_names.h"
#include "skinpose/util/error.h"

namespace skinpose {

Axis parse_axis(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "x" || lower == "+x") return Axis::positive_x;
  if (lower == "-x") return Axis::negative_x;
  if (lower == "y" || lower == "+y") return Axis::positive_y;
  if (lower == "-y") return Axis::negative_y;
  if (lower == "z" || lower == "+z") return Axis::positive_z;
  if (lower == "-z") return Axis::negative_z;
  throw InvalidInputError(fmt::format("axis '{}': expected one of x, y, z, -x, -y, -z", text));
}

std::string axis_name(Axis axis) {
  switch (axis) {
    case Axis::positive_x: return "+x";
    case Axis::negative_x: return "-x";
    case Axis::positive_y: return "+y";
    case Axis::negative_y: return "-y";
    case Axis::positive_z: return "+z";
    case Axis::negative_z: return "-z";
  }
  return "+y";
}

Eigen::Vector3f axis_vector(Axis axis) {
  switch (axis) {
    case Axis::positive_x: return Eigen::Vector3f::UnitX();
    case Axis::negative_x: return -Eigen::Vector3f::UnitX();
    case Axis::positive_y: return Eigen::Vector3f::UnitY();
    case Axis::negative_y: return -Eigen::Vector3f::UnitY();
    case Axis::positive_z: return Eigen::Vector3f::UnitZ();
    case Axis::negative_z: return -Eigen::Vector3f::UnitZ();
  }
  return Eigen::Vector3f::UnitY();
}

Axis default_front(Axis up) {
  switch (up) {
    case Axis::negative_y: return Axis::negative_z;
    case Axis::positive_z: return Axis::negative_y;
    case Axis::negative_z: return Axis::positive_y;
    default: return Axis::positive_z;
  }
}

namespace {

Axis signed_axis(int index, bool positive) {
  constexpr std::array positives = {Axis::positive_x, Axis::positive_y, Axis::positive_z};
  constexpr std::array negatives = {Axis::negative_x, Axis::negative_y, Axis::negative_z};
  return positive ? positives[static_cast<std::size_t>(index)] : negatives[static_cast<std::size_t>(index)];
}

/// The signed axis nearest to `direction`, not along `excluded` (-1: any).
Axis nearest_axis(const Eigen::Vector3f& direction, int excluded = -1) {
  int best = -1;
  for (int a = 0; a < 3; ++a) {
    if (a != excluded && (best < 0 || std::abs(direction[a]) > std::abs(direction[best]))) best = a;
  }
  return signed_axis(best, direction[best] >= 0);
}

int axis_index(Axis axis) { return static_cast<int>(axis) / 2; }

// ---- skeleton ---------------------------------------------------------------------------

enum class Part { none, head, hand, foot, neck, arm, leg };

Part part_of(const std::vector<std::string>& tokens) {
  for (const std::string& t : tokens) {
    if (t == "head") return Part::head;
    if (t == "neck") return Part::neck;
    if (t == "foot" || t == "ankle" || t == "toe" || t == "toes") return Part::foot;
    if (t == "hand" || t == "wrist") return Part::hand;
  }
  // Whole limbs (minetest's Arm_Left, Leg_Right): cues only where hands and feet are missing.
  for (const std::string& t : tokens) {
    if (t == "arm" || t == "upperarm") return Part::arm;
    if (t == "leg" || t == "thigh" || t == "upleg") return Part::leg;
  }
  return Part::none;
}

struct Mean {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  void add(const Eigen::Vector3d& p) { sum += p, ++count; }
  Eigen::Vector3d value() const { return sum / std::max(count, 1); }
};

// ---- shape ------------------------------------------------------------------------------

constexpr double kHeightAxisMargin = 0.35;  ///< Y stays the height axis above this share of the largest variance
constexpr double kToeMargin = 0.02;         ///< toes past the shins, as a share of the height
constexpr double kSidewaysToeMargin = 0.05; ///< the same, for a +Y body to face ±X
constexpr double kDepthMargin = 0.3;        ///< a T- or A-posed body's depth variance against its width's
constexpr double kLongestFoot = 0.25;       ///< a foot's length along the depth axis, as a share of the height, at most
constexpr double kHeadSlice = 0.15;         ///< an animal's top, as a share of its height
constexpr double kHeadLean = 0.1;           ///< how far off the middle (a share of its length) the top must sit to tell the head end

/// Each vertex's share of the surface (a third of its triangles' areas); 1 each for a point cloud.
std::vector<double> vertex_weights(const Mesh& mesh) {
  std::vector<double> weights(static_cast<std::size_t>(mesh.vertex_count()), mesh.triangle_count() > 0 ? 0.0 : 1.0);
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).cast<double>().transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).cast<double>().transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).cast<double>().transpose();
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) weights[static_cast<std::size_t>(mesh.triangles(f, k))] += third;
  }
  double total = 0;
  for (const double w : weights) total += w;
  if (!(total > 0)) std::fill(weights.begin(), weights.end(), 1.0);  // all triangles degenerate
  return weights;
}

/// The vertices whose height (coordinate along `axis`, measured from `end` towards the other
/// end, as a fraction of `length`) lies in [from, to]; widened until it holds three.
std::vector<Eigen::Index> slice(const Mesh& mesh, int axis, double end, double direction, double length, double from, double to) {
  std::vector<Eigen::Index> out;
  for (double widen = 1.0; widen <= 4.0; widen *= 2.0) {
    out.clear();
    for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
      const double t = (mesh.vertices(v, axis) - end) * direction / length;
      if (t >= from * widen && t <= to * widen) out.push_back(v);
    }
    if (out.size() >= 3) break;
  }
  return out;
}

/// The diagonal of a slice's bounds across the height axis.
double spread_across(const Mesh& mesh, const std::vector<Eigen::Index>& vertices, int axis) {
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(1e300), upper = Eigen::Vector3d::Constant(-1e300);
  for (const Eigen::Index v : vertices) {
    const Eigen::Vector3d p = mesh.vertices.row(v).cast<double>().transpose();
    lower = lower.cwiseMin(p), upper = upper.cwiseMax(p);
  }
  if (vertices.empty()) return 0;
  Eigen::Vector3d extent = upper - lower;
  extent[axis] = 0;
  return extent.norm();
}

/// The default axes, as the shape tells them (each answer below overwrites what it finds).
Orientation told_by_shape(std::string evidence) {
  Orientation out;
  out.source = Orientation::Source::shape;
  out.evidence = std::move(evidence);
  return out;
}

/// The axes of a standing body: its height, depth (front/back) and width (left/right).
struct BodyAxes {
  int height, depth, width;
};

/// How far one foot's toes reach past its own shin along the depth axis, less how far its heel
/// does (toes reach far past the shin, heels only a little), in the height's units: > 0 when
/// the toes point towards +depth. `side` picks the vertices of the feet and shins slices on
/// one side of `middle` across the width. Empty when the foot is not one: nothing found, or
/// longer than a foot can be (a shin lying along the floor, as in kneeling).
std::optional<double> toe_reach(const Mesh& mesh, const std::vector<double>& weights, BodyAxes axes, double middle, double side,
                                const std::vector<Eigen::Index>& feet, const std::vector<Eigen::Index>& shins, double length) {
  const auto on_side = [&](const std::vector<Eigen::Index>& all) {
    std::vector<Eigen::Index> out;
    for (const Eigen::Index v : all) {
      if ((mesh.vertices(v, axes.width) - middle) * side > 0) out.push_back(v);
    }
    return out;
  };
  const std::vector<Eigen::Index> foot = on_side(feet), shin = on_side(shins);
  double shin_depth = 0, shin_total = 0;
  for (const Eigen::Index v : shin) shin_depth += weights[static_cast<std::size_t>(v)] * mesh.vertices(v, axes.depth), shin_total += weights[static_cast<std::size_t>(v)];
  if (!(shin_total > 0) || foot.empty()) return std::nullopt;
  shin_depth /= shin_total;
  double ahead = 0, behind = 0;
  for (const Eigen::Index v : foot) {
    ahead = std::max(ahead, mesh.vertices(v, axes.depth) - shin_depth);
    behind = std::max(behind, shin_depth - mesh.vertices(v, axes.depth));
  }
  if (ahead + behind > kLongestFoot * length) return std::nullopt;
  return ahead - behind;
}

/// Both feet's toe_reach where they agree (the smaller), else 0: each foot is measured
/// against its own shin, so a stride, whose shins stand at different depths, reads as clearly
/// as feet side by side.
double toes_ahead(const Mesh& mesh, const std::vector<double>& weights, BodyAxes axes, double middle, double feet_end, double inward, double length) {
  const std::vector<Eigen::Index> feet = slice(mesh, axes.height, feet_end, inward, length, 0.0, 0.04);
  const std::vector<Eigen::Index> shins = slice(mesh, axes.height, feet_end, inward, length, 0.08, 0.15);
  const std::optional<double> left = toe_reach(mesh, weights, axes, middle, 1.0, feet, shins, length);
  const std::optional<double> right = toe_reach(mesh, weights, axes, middle, -1.0, feet, shins, length);
  if (!left || !right || (*left > 0) != (*right > 0)) return 0.0;
  return *left > 0 ? std::min(*left, *right) : std::max(*left, *right);
}

}  // namespace

std::optional<Orientation> orientation_from_skeleton(const Skin& skin) {
  Mean head, neck, feet, legs, left, right;
  // Positions of the left and right parts, per part, so that only parts found on both sides count.
  std::array<Mean, 7> left_parts, right_parts;
  for (int j = 0; j < skin.joint_count(); ++j) {
    const std::vector<std::string> tokens = name_tokens(skin.joint_names[static_cast<std::size_t>(j)]);
    const Part part = part_of(tokens);
    if (part == Part::none) continue;
    const Eigen::Matrix4d bind_world = skin.inverse_bind_matrices[static_cast<std::size_t>(j)].cast<double>().inverse();
    const Eigen::Vector3d position = bind_world.block<3, 1>(0, 3);
    if (!position.allFinite()) continue;
    if (part == Part::head) head.add(position);
    if (part == Part::neck) neck.add(position);
    if (part == Part::foot) feet.add(position);
    if (part == Part::leg) legs.add(position);
    const JointSide side = side_of(tokens);
    if (side == JointSide::left) left_parts[static_cast<std::size_t>(part)].add(position);
    if (side == JointSide::right) right_parts[static_cast<std::size_t>(part)].add(position);
  }
  for (const Part part : {Part::hand, Part::foot}) {
    const auto p = static_cast<std::size_t>(part);
    if (left_parts[p].count > 0 && right_parts[p].count > 0) left.add(left_parts[p].value()), right.add(right_parts[p].value());
  }
  // A figure of whole limbs: its arms' and legs' tops tell left from right, its legs' the bottom.
  const bool whole_limbs = left.count == 0 || feet.count == 0;
  for (const Part part : {Part::arm, Part::leg}) {
    const auto p = static_cast<std::size_t>(part);
    if (whole_limbs && left_parts[p].count > 0 && right_parts[p].count > 0) left.add(left_parts[p].value()), right.add(right_parts[p].value());
  }
  if (feet.count == 0) feet = legs;
  if (head.count == 0) head = neck;  // rigs whose head is a mesh, not a bone
  if (head.count == 0 || feet.count == 0 || left.count == 0) return std::nullopt;
  const Eigen::Vector3f up = (head.value() - feet.value()).cast<float>();
  const Eigen::Vector3f leftward = (left.value() - right.value()).cast<float>();
  if (!(up.norm() > 0) || !(leftward.norm() > 0)) return std::nullopt;
  Orientation out;
  out.source = Orientation::Source::skeleton;
  out.up = nearest_axis(up);
  // The character faces left × up: +X left and +Y up face +Z.
  out.front = nearest_axis(leftward.cross(up), axis_index(out.up));
  out.evidence = whole_limbs ? "from the skeleton: head, arms and legs" : "from the skeleton: head, feet, left and right";
  return out;
}

Orientation orientation_from_shape(const Mesh& mesh) {
  Orientation out = told_by_shape("default: no vertices");
  if (mesh.vertex_count() == 0) return out;
  const std::vector<double> weights = vertex_weights(mesh);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double total = 0;
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    mean += weights[static_cast<std::size_t>(v)] * mesh.vertices.row(v).cast<double>().transpose();
    total += weights[static_cast<std::size_t>(v)];
  }
  mean /= total;
  Eigen::Vector3d variance = Eigen::Vector3d::Zero();
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    variance += weights[static_cast<std::size_t>(v)] * (mesh.vertices.row(v).cast<double>().transpose() - mean).cwiseAbs2();
  }
  // Most files stand along +Y, and a posed body can fool every cue below (lying, kneeling,
  // hands overhead), so the shape overrides +Y up and +Z front only on clear evidence: Y
  // gives way as the height axis only when it spreads far less than another (a file turned
  // on its side, where Y is a standing body's depth), and a +Y file is never turned over.
  int height = 1;
  if (variance[1] < kHeightAxisMargin * variance.maxCoeff()) variance.maxCoeff(&height);
  const int a = (height + 1) % 3, b = (height + 2) % 3;
  const int depth = variance[a] < variance[b] ? a : b, width = depth == a ? b : a;

  const double lower = mesh.vertices.col(height).minCoeff(), upper = mesh.vertices.col(height).maxCoeff();
  const double length = upper - lower;
  if (!(length > 0)) {
    out.evidence = "default: flat along every axis";
    return out;
  }
  bool feet_low = true;
  if (height != 1) {
    const double spread_low = spread_across(mesh, slice(mesh, height, lower, 1.0, length, 0.0, 0.05), height);
    const double spread_high = spread_across(mesh, slice(mesh, height, upper, -1.0, length, 0.0, 0.05), height);
    feet_low = spread_low >= spread_high;
  }
  out.up = signed_axis(height, feet_low);

  const double feet_end = feet_low ? lower : upper, inward = feet_low ? 1.0 : -1.0;
  const double lopsided = toes_ahead(mesh, weights, {height, depth, width}, mean[width], feet_end, inward, length);  // > 0: toes towards +depth
  const Axis fallback = default_front(out.up);
  // A +Y body faces ±X only when plainly so: a T- or A-posed build (arms make it far wider
  // than deep) with toes well along X. Along Z, both feet's toes decide.
  const bool y_sideways = height == 1 && depth == 0;
  const double margin = y_sideways ? kSidewaysToeMargin : kToeMargin;
  const bool clear = std::abs(lopsided) > margin * length && (!y_sideways || variance[depth] < kDepthMargin * variance[width]);
  const std::string axis_words = height == 1 ? "+Y stands" : "height axis, feet end";
  if (clear) {
    out.front = signed_axis(depth, lopsided > 0);
    out.evidence = "from the shape: " + axis_words + ", toes";
  } else {
    out.front = axis_index(fallback) == depth || height == 1 ? fallback : signed_axis(depth, true);
    out.evidence = "from the shape: " + axis_words + "; front by default, the feet say little";
  }
  return out;
}

Orientation orientation_from_four_legged_shape(const Mesh& mesh) {
  Orientation out = told_by_shape("default: no vertices");
  if (mesh.vertex_count() == 0) return out;
  const Eigen::Vector3f lower = mesh.vertices.colwise().minCoeff(), upper = mesh.vertices.colwise().maxCoeff();
  const Eigen::Vector3f extent = upper - lower;
  const int length_axis = extent[0] > extent[2] ? 0 : 2;
  const double middle = 0.5 * (lower[length_axis] + upper[length_axis]);
  const std::vector<double> weights = vertex_weights(mesh);
  double top = 0, total = 0;
  for (const Eigen::Index v : slice(mesh, 1, upper[1], -1.0, extent[1], 0.0, kHeadSlice)) {
    top += weights[static_cast<std::size_t>(v)] * (mesh.vertices(v, length_axis) - middle);
    total += weights[static_cast<std::size_t>(v)];
  }
  const double lean = total > 0 ? top / total : 0.0;
  const bool clear = std::abs(lean) > kHeadLean * extent[length_axis];
  out.front = signed_axis(length_axis, !clear || lean > 0);
  out.evidence = clear ? "from the shape: four legs, +Y stands; the head end, the higher"
                       : "from the shape: four legs, +Y stands; along its length, the head end unclear";
  return out;
}

Orientation detect_orientation(const Mesh& mesh, Stance stance) {
  if (mesh.skin) {
    if (std::optional<Orientation> found = orientation_from_skeleton(*mesh.skin)) return *found;
  }
  if (mesh.format_y_up_z_front) {
    Orientation out;
    out.source = Orientation::Source::format;
    out.evidence = "glTF's convention: +Y up, +Z front";
    return out;
  }
  return stance == Stance::four_legged ? orientation_from_four_legged_shape(mesh) : orientation_from_shape(mesh);
}

}  // namespace skinpose
