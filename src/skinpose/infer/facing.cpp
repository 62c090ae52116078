#include "skinpose/infer/facing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "skinpose/infer/body_plan.h"
#include "skinpose/infer/skeleton_rig.h"
#include "skinpose/infer/user_frame.h"
#include "skinpose/mesh/hidden_parts.h"
#include "skinpose/mesh/subdivide.h"
#include "skinpose/rig/skeleton.h"

namespace skinpose {

namespace {

// Each cue over its median size per side (as read minus turned round) on 64 native tuning
// pairs, weighted 3 : 2 : 2 for the legs' toes, knee and foot, 1 for the elbow: the weights
// and margin that best kept front-facing meshes on those and 60 generated tuning pairs.
constexpr double kToes = 1.87, kKnees = 67.1, kFeet = 9.74, kElbows = 20.8;

struct Side {
  int hip, knee, ankle, foot, shoulder, elbow, wrist;
};

std::optional<int> joint_named(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<int>(it - names.begin());
}

std::optional<Side> side(const std::vector<std::string>& names, const std::string& prefix) {
  std::array<int, 7> joints{};
  const std::array<const char*, 7> parts{"hip", "knee", "ankle", "foot", "shoulder", "elbow", "wrist"};
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const std::optional<int> joint = joint_named(names, prefix + parts[p]);
    if (!joint) return std::nullopt;
    joints[p] = *joint;
  }
  return Side{joints[0], joints[1], joints[2], joints[3], joints[4], joints[5], joints[6]};
}

/// Whether the rig's trunk (pelvis to neck) is within 45° of the vertical: the turn is a
/// question for a body that stands, sits or kneels. A lying body's front points up or down,
/// and turning it about the vertical would only swap where its head and feet lie.
bool upright(const NetworkRig& rig, const std::vector<std::string>& names) {
  const std::optional<int> pelvis = joint_named(names, "pelvis"), neck = joint_named(names, "neck");
  if (!pelvis || !neck) return false;
  const Eigen::Vector3f trunk = (rig.joints.row(*neck) - rig.joints.row(*pelvis)).transpose();
  return trunk.y() > std::sqrt(0.5f) * trunk.norm();
}

}  // namespace

FacingCues facing_cues(const NetworkInput& mesh, const NetworkRig& rig, const std::vector<std::string>& joint_names) {
  FacingCues cues;
  const std::optional<Side> left = side(joint_names, "left_"), right = side(joint_names, "right_");
  if (!left || !right || mesh.vertex_count() == 0) return cues;
  const FeatureMatrix& v = mesh.vertices;
  const double height = static_cast<double>(v.col(1).maxCoeff() - v.col(1).minCoeff());
  if (height <= 0) return cues;
  std::vector<int> dominant(static_cast<std::size_t>(v.rows()));
  for (Eigen::Index i = 0; i < v.rows(); ++i) rig.weights.row(i).maxCoeff(&dominant[static_cast<std::size_t>(i)]);
  auto joint = [&](int j) -> Eigen::Vector3d { return rig.joints.row(j).transpose().cast<double>(); };
  const std::array<Side, 2> sides{*left, *right};
  for (std::size_t k = 0; k < sides.size(); ++k) {
    const Side& s = sides[k];
    const Eigen::Vector3d toe_direction = joint(s.foot) - joint(s.ankle);
    const double toes = toe_direction.norm() > 0 ? toe_direction.normalized().z() : 0.0;
    // A knee bends backwards, so a bent one sits ahead of the hip-ankle line; an elbow the other way.
    const double knee = (joint(s.knee) - 0.5 * (joint(s.hip) + joint(s.ankle))).z() / height;
    const double elbow = -(joint(s.elbow) - 0.5 * (joint(s.shoulder) + joint(s.wrist))).z() / height;
    // The foot's surface (its vertices) reaches further forwards of the ankle than behind it.
    double reach = 0;
    int count = 0;
    for (Eigen::Index i = 0; i < v.rows(); ++i) {
      const int d = dominant[static_cast<std::size_t>(i)];
      if (d != s.foot && d != s.ankle) continue;
      reach += static_cast<double>(v(i, 2)) - joint(s.ankle).z();
      ++count;
    }
    const double foot = count > 0 ? reach / count / height : 0.0;
    cues.legs[k] = kToes * toes + kKnees * knee + kFeet * foot;
    cues.arms[k] = kElbows * elbow;
  }
  cues.found = true;
  return cues;
}

bool faces_away(const FacingCues& as_read, const FacingCues& turned) {
  if (!as_read.found || !turned.found) return false;
  // Turned round, the net calls the body's left side right: compare side by body side.
  const double left_leg = as_read.legs[0] - turned.legs[1], right_leg = as_read.legs[1] - turned.legs[0];
  const double evidence = left_leg + right_leg + as_read.arms[0] - turned.arms[1] + as_read.arms[1] - turned.arms[0];
  return evidence < -kFacingTurnMargin && left_leg < 0 && right_leg < 0;
}

namespace {

/// Vertices the networks see: those of the seen triangles, and those of no triangle at all
/// (a point cloud's points; a mesh of a few faces among many points is refused later, not
/// subdivided here).
long long seen_vertex_count(const Mesh& mesh, const Triangles& seen) {
  std::vector<std::uint8_t> used(static_cast<std::size_t>(mesh.vertex_count()), 0);
  for (Eigen::Index k = 0; k < mesh.triangles.size(); ++k) used[static_cast<std::size_t>(mesh.triangles.data()[k])] = 1;
  long long count = std::count(used.begin(), used.end(), std::uint8_t{0});
  for (Eigen::Index k = 0; k < seen.size(); ++k) {
    std::uint8_t& mark = used[static_cast<std::size_t>(seen.data()[k])];
    count += mark == 1 ? 1 : 0;
    mark = 2;
  }
  return count;
}

/// Subdivision stops before it would make more triangles than this (a file of many
/// degenerate triangles on one vertex never gains vertices).
constexpr Eigen::Index kMaxDensifiedTriangles = 1'000'000;

/// What the networks see of a welded mesh: its vertices, and the triangles of the parts
/// `hidden` does not mark (mesh/hidden_parts.h).
///
/// The networks learnt bodies of 700-1500 vertices, and a low-poly figure (minetest's player:
/// seven boxes, 56 corners) reaches them as a few scattered points. Midpoint subdivision of
/// what they see adds vertices on its edges, the original ones keeping their indices (so the
/// way back to the file, WeldedMesh::original_to_welded, still holds), until they see
/// `minimum` vertices; `mesh` becomes that, with the hidden parts' triangles as they were.
Mesh seen_densified(Mesh& mesh, const std::vector<std::uint8_t>& hidden, int minimum) {
  SeenTriangles split = split_seen(mesh, hidden);
  Mesh seen;
  seen.vertices = mesh.vertices;
  seen.triangles = std::move(split.seen);
  const auto too_few = [&] { return seen.triangle_count() > 0 && seen_vertex_count(mesh, seen.triangles) < minimum; };
  if (!too_few()) return seen;
  for (int step = 0; step < 8 && too_few() && 4 * seen.triangle_count() <= kMaxDensifiedTriangles; ++step) {
    seen = subdivide_midpoints(seen).mesh;
    Mesh dense;  // as subdivision leaves it: no texture coordinates or objects
    dense.vertices = seen.vertices;
    dense.triangles.resize(seen.triangle_count() + split.hidden.rows(), 3);
    dense.triangles << seen.triangles, split.hidden;
    mesh = std::move(dense);
  }
  return seen;
}

}  // namespace

PreparedMesh prepare_mesh(const Mesh& file_mesh, const FrameOptions& options, const NetworkConfig& config, const std::string& name,
                          bool file_skeleton) {
  require_body_plan(file_mesh, config, name);
  const FrameOptions frame = with_body_plan(options, config);
  PreparedMesh prepared;
  prepared.frame = canonical_frame(file_mesh, frame, name);
  prepared.welded = weld_vertices(to_canonical(prepared.frame, file_mesh));
  if (file_skeleton && config.skeleton == human_skeleton()) prepared.skeleton_rig = welded_skeleton_rig(file_mesh, prepared.frame, prepared.welded);
  // The networks see the body, not the cards beside it or the body inside its shells; the
  // hidden parts' vertices take the rig of the nearest vertex they see.
  const std::vector<std::uint8_t> hidden = hidden_vertices(prepared.welded.mesh);
  // Fewer points than the networks' k neighbours are no body (prepare_network_mesh refuses
  // them): no subdivision.
  const int minimum = prepared.welded.mesh.vertex_count() > config.knn ? config.network_vertices / 2 : 0;
  const Mesh seen = seen_densified(prepared.welded.mesh, hidden, minimum);
  if (prepared.skeleton_rig) extend_to_added_vertices(*prepared.skeleton_rig, prepared.welded.mesh.vertices);
  prepared.network = prepare_network_mesh(seen, config, name);
  return prepared;
}

namespace {

/// Row vectors turned: v ← R v, i.e. rows ← rows Rᵀ.
template <class Matrix>
void rotate_rows(Matrix& rows, const Eigen::Matrix3f& rotation) {
  rows = (rows * rotation.transpose()).eval();
}

/// The mesh and its frame turned by `rotation` about the canonical frame's origin.
void turn_by(PreparedMesh& mesh, const Eigen::Matrix3f& rotation) {
  mesh.rotation = rotation * mesh.rotation;
  mesh.frame.rotation = rotation * mesh.frame.rotation;
  rotate_rows(mesh.welded.mesh.vertices, rotation);
  rotate_rows(mesh.network.simplified.mesh.vertices, rotation);
  rotate_rows(mesh.network.input.vertices, rotation);
  mesh.network.centre = rotation * mesh.network.centre;
  if (mesh.skeleton_rig) rotate_rows(mesh.skeleton_rig->joints, rotation);
}

}  // namespace

void rotate(PreparedMesh& mesh, const Eigen::Matrix3f& rotation) {
  turn_by(mesh, rotation);
  FeatureMatrix& input = mesh.network.input.vertices;
  if (input.rows() == 0) return;
  const Eigen::Vector3f shift = 0.5f * (input.colwise().minCoeff() + input.colwise().maxCoeff()).transpose();
  input.rowwise() -= shift.transpose();
  mesh.network.centre += shift;
}

void turn_around(PreparedMesh& mesh) {
  // A half turn about the vertical keeps a centred bounding box centred.
  turn_by(mesh, turn_around_rotation());
  mesh.turned = !mesh.turned;
}

std::vector<NetworkRig> rig_facing_forward(PoseNetworks& networks, const std::vector<PreparedMesh*>& all, bool detect_facing) {
  // Meshes with a skeleton rig take it; the others go through the network, in one batch.
  std::vector<NetworkRig> chosen(all.size());
  std::vector<PreparedMesh*> meshes;
  std::vector<std::size_t> slots;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i]->skeleton_rig) chosen[i] = network_skeleton_rig(*all[i], networks.config().skeleton.joint_count());
    else meshes.push_back(all[i]), slots.push_back(i);
  }
  if (meshes.empty()) return chosen;
  std::vector<const NetworkInput*> inputs;
  for (const PreparedMesh* m : meshes) inputs.push_back(&m->network.input);
  if (!detect_facing) {
    std::vector<NetworkRig> rigs = networks.rig(inputs);
    for (std::size_t i = 0; i < meshes.size(); ++i) chosen[slots[i]] = std::move(rigs[i]);
    return chosen;
  }
  // The turned copies go through the same batch; their kNN and 1-rings do not change.
  std::vector<NetworkInput> turned(meshes.size());
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    turned[i] = meshes[i]->network.input;
    rotate_rows(turned[i].vertices, turn_around_rotation());
    inputs.push_back(&turned[i]);
  }
  std::vector<NetworkRig> rigs = networks.rig(inputs);
  const std::vector<std::string>& names = networks.config().skeleton.joint_names();
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    NetworkRig& as_read = rigs[i];
    NetworkRig& turned_rig = rigs[i + meshes.size()];
    const bool decide = upright(as_read, names) && upright(turned_rig, names);
    if (decide && faces_away(facing_cues(meshes[i]->network.input, as_read, names), facing_cues(turned[i], turned_rig, names))) {
      turn_around(*meshes[i]);
      chosen[slots[i]] = std::move(turned_rig);
    } else {
      chosen[slots[i]] = std::move(as_read);
    }
  }
  return chosen;
}

}  // namespace skinpose
