#include "skinpose/body/quadruped_body.h"

#include <algorithm>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/rig/lbs.h"
#include "skinpose/body/quadruped_poses.h"
#include "skinpose/mesh/isosurface.h"
#include "skinpose/mesh/simplify.h"
#include "skinpose/mesh/topology.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

constexpr float kGridPointsAlongLength = 200.0f;  ///< marching grid: about 1 cm for a horse

const std::array<const char*, 6> kFactorNames = {"size", "legs", "neck", "tail", "girth", "head"};

/// The surface of the mean shape's field, its largest connected piece only (a thin tip the
/// grid cuts off would float free).
Mesh template_surface(const QuadrupedFrame& frame) {
  Eigen::Vector3f lower = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity()), upper = -lower;
  float margin = 0.0f;
  for (std::size_t b = 0; b < frame.bones.size(); ++b) {
    lower = lower.cwiseMin(frame.bones[b].start).cwiseMin(frame.bones[b].end);
    upper = upper.cwiseMax(frame.bones[b].start).cwiseMax(frame.bones[b].end);
    margin = std::max(margin, frame.radii[b].maxCoeff());
  }
  lower.array() -= 1.5f * margin;
  upper.array() += 1.5f * margin;
  const float spacing = (upper - lower).maxCoeff() / kGridPointsAlongLength;
  const Mesh raw = isosurface([&](const Eigen::Vector3f& p) { return quadruped_field(frame, p); }, lower, upper, spacing);
  const Components components = connected_components(raw.vertex_count(), raw.triangles);
  std::vector<int> size(static_cast<std::size_t>(components.count), 0);
  for (const int c : components.labels) ++size[static_cast<std::size_t>(c)];
  const int largest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<int> index(static_cast<std::size_t>(raw.vertex_count()), -1);
  Mesh mesh;
  std::vector<Eigen::Vector3f> kept;
  for (int v = 0; v < raw.vertex_count(); ++v) {
    if (components.labels[static_cast<std::size_t>(v)] != largest) continue;
    index[static_cast<std::size_t>(v)] = static_cast<int>(kept.size());
    kept.push_back(raw.vertices.row(v).transpose());
  }
  mesh.vertices.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t v = 0; v < kept.size(); ++v) mesh.vertices.row(static_cast<Eigen::Index>(v)) = kept[v].transpose();
  std::vector<Eigen::Vector3i> faces;
  for (Eigen::Index f = 0; f < raw.triangles.rows(); ++f) {
    if (index[static_cast<std::size_t>(raw.triangles(f, 0))] >= 0) {
      faces.emplace_back(index[static_cast<std::size_t>(raw.triangles(f, 0))], index[static_cast<std::size_t>(raw.triangles(f, 1))],
                         index[static_cast<std::size_t>(raw.triangles(f, 2))]);
    }
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) mesh.triangles.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  return mesh;
}

/// Where `point` sits along the bone (0–1, clamped) and the bone's axis point there.
float along_bone(const Bone& bone, const Eigen::Vector3f& point) {
  const Eigen::Vector3f axis = bone.end - bone.start;
  const float length2 = axis.squaredNorm();
  return length2 > 0.0f ? std::clamp((point - bone.start).dot(axis) / length2, 0.0f, 1.0f) : 0.0f;
}

float radius_at(const QuadrupedFrame& frame, std::size_t joint, float t) { return frame.radii[joint][0] + t * (frame.radii[joint][1] - frame.radii[joint][0]); }

QuadrupedShape to_shape(const std::vector<float>& shape) {
  if (shape.size() != static_cast<std::size_t>(kQuadrupedShapeSize)) {
    throw InvalidInputError(fmt::format("quadruped shape: {} values, expected {}", shape.size(), kQuadrupedShapeSize));
  }
  QuadrupedShape out{};
  std::copy(shape.begin(), shape.end(), out.begin());
  return out;
}

}  // namespace

QuadrupedBody::QuadrupedBody(int vertices, std::uint64_t subset_seed) : template_frame_(quadruped_frame(mean_quadruped_shape())) {
  Mesh surface = template_surface(template_frame_);
  if (subset_seed != 0) {  // another subset: the collapse order follows the jitter (a tenth of a grid step)
    Random random(mix_seed(subset_seed));
    const float step = (surface.vertices.colwise().maxCoeff() - surface.vertices.colwise().minCoeff()).maxCoeff() / kGridPointsAlongLength;
    Mesh jittered = surface;
    for (Eigen::Index i = 0; i < jittered.vertices.size(); ++i) jittered.vertices.data()[i] += 0.1f * step * static_cast<float>(random.uniform(-1.0, 1.0));
    SimplifiedMesh simplified = simplify_to_vertex_count(jittered, vertices > 0 ? vertices : kQuadrupedFullVertexCount);
    for (std::size_t i = 0; i < simplified.kept_vertices.size(); ++i) {
      simplified.mesh.vertices.row(static_cast<Eigen::Index>(i)) = surface.vertices.row(simplified.kept_vertices[i]);
    }
    surface = std::move(simplified.mesh);
  } else {
    surface = simplify_to_vertex_count(surface, vertices > 0 ? vertices : kQuadrupedFullVertexCount).mesh;
  }
  triangles_ = surface.triangles;
  heat_ = heat_bone_weights(surface, template_frame_.bones);
  geodesic_ = geodesic_bone_weights(surface, template_frame_.bones);

  const Eigen::Index count = surface.vertices.rows(), slots = heat_.joints.cols();
  along_.resize(count, slots);
  offsets_.resize(static_cast<std::size_t>(count * slots));
  for (Eigen::Index v = 0; v < count; ++v) {
    const Eigen::Vector3f point = surface.vertices.row(v).transpose();
    for (Eigen::Index k = 0; k < slots; ++k) {
      const auto j = static_cast<std::size_t>(heat_.joints(v, k));
      const Bone& bone = template_frame_.bones[j];
      const float t = along_bone(bone, point);
      along_(v, k) = t;
      offsets_[static_cast<std::size_t>(v * slots + k)] = (point - (bone.start + t * (bone.end - bone.start))) / radius_at(template_frame_, j, t);
    }
  }
}

std::string QuadrupedBody::description() const { return fmt::format("quadruped ({} vertices)", heat_.weights.rows()); }

std::vector<float> QuadrupedBody::sample_shape(Random& random) const {
  const QuadrupedShape shape = sample_quadruped_shape(random, false);
  return {shape.begin(), shape.end()};
}

std::vector<float> QuadrupedBody::sample_held_out_shape(Random& random) const {
  const QuadrupedShape shape = sample_quadruped_shape(random, true);
  return {shape.begin(), shape.end()};
}

nlohmann::json QuadrupedBody::shape_to_json(const std::vector<float>& shape) const {
  const QuadrupedShape s = to_shape(shape);
  nlohmann::json species = nlohmann::json::object(), factors = nlohmann::json::object();
  for (int i = 0; i < kSpeciesCount; ++i) species[std::string(species_name(static_cast<Species>(i)))] = s[static_cast<std::size_t>(i)];
  for (std::size_t i = 0; i < kFactorNames.size(); ++i) factors[kFactorNames[i]] = s[kSpeciesCount + i];
  return {{"species", species}, {"factors", factors}};
}

std::vector<float> QuadrupedBody::shape_from_json(const nlohmann::json& json) const {
  std::vector<float> shape(static_cast<std::size_t>(kQuadrupedShapeSize));
  try {
    for (int i = 0; i < kSpeciesCount; ++i) shape[static_cast<std::size_t>(i)] = json.at("species").at(std::string(species_name(static_cast<Species>(i)))).get<float>();
    for (std::size_t i = 0; i < kFactorNames.size(); ++i) shape[kSpeciesCount + i] = json.at("factors").at(kFactorNames[i]).get<float>();
  } catch (const nlohmann::json::exception& error) {
    throw InvalidInputError(fmt::format("quadruped shape: {}", error.what()));
  }
  return shape;
}

ShapedBody QuadrupedBody::shaped(const std::vector<float>& shape) const {
  const QuadrupedFrame frame = quadruped_frame(to_shape(shape));
  const std::size_t joints = frame.bones.size();
  // Each bone's turn from the template's direction to this shape's.
  std::vector<Eigen::Matrix3f> turn(joints);
  for (std::size_t j = 0; j < joints; ++j) {
    const Eigen::Vector3f from = template_frame_.bones[j].end - template_frame_.bones[j].start, to = frame.bones[j].end - frame.bones[j].start;
    turn[j] = Eigen::Quaternionf::FromTwoVectors(from, to).toRotationMatrix();
  }
  const Eigen::Index count = along_.rows(), slots = along_.cols();
  ShapedBody body;
  body.joints = frame.joints;
  body.vertices = Vertices::Zero(count, 3);
  for (Eigen::Index v = 0; v < count; ++v) {
    Eigen::Vector3f point = Eigen::Vector3f::Zero();
    for (Eigen::Index k = 0; k < slots; ++k) {
      const float w = heat_.weights(v, k);
      if (w <= 0.0f) continue;
      const auto j = static_cast<std::size_t>(heat_.joints(v, k));
      const Bone& bone = frame.bones[j];
      const float t = along_(v, k);
      point += w * (bone.start + t * (bone.end - bone.start) + radius_at(frame, j, t) * (turn[j] * offsets_[static_cast<std::size_t>(v * slots + k)]));
    }
    body.vertices.row(v) = point.transpose();
  }
  return body;
}

PosedBody QuadrupedBody::posed(const ShapedBody& body, const Pose& pose) const {
  const Transforms transforms = skinning_transforms(body.joints, skeleton().joint_parents(), pose.rotations);
  return {skin_vertices(body.vertices, heat_.joints, heat_.weights, transforms), posed_joints(body.joints, transforms)};
}

PosedBody QuadrupedBody::posed_natively(const ShapedBody& body, const Pose& pose, float perturbation_degrees, Random& random) const {
  Pose turned = pose;
  for (std::size_t j = 1; j < turned.rotations.size(); ++j) {
    const Eigen::Vector3f axis = Eigen::Vector3f(static_cast<float>(random.uniform(-1.0, 1.0)), static_cast<float>(random.uniform(-1.0, 1.0)),
                                                 static_cast<float>(random.uniform(-1.0, 1.0)));
    const float angle = static_cast<float>(random.uniform(0.0, 1.0)) * perturbation_degrees * static_cast<float>(EIGEN_PI / 180.0);
    if (axis.norm() > 1e-3f) turned.rotations[j] = turned.rotations[j] * Eigen::AngleAxisf(angle, axis.normalized()).toRotationMatrix();
  }
  const Transforms transforms = skinning_transforms(body.joints, skeleton().joint_parents(), turned.rotations);
  return {skin_vertices(body.vertices, geodesic_.joints, geodesic_.weights, transforms), posed_joints(body.joints, transforms)};
}

std::optional<Pose> QuadrupedBody::sample_own_pose(Random& random, bool held_out, std::string* source) const {
  return sample_quadruped_pose(random, held_out, source);
}

}  // namespace skinpose
