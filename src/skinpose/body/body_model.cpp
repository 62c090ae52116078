#include "skinpose/body/body_model.h"

#include <map>
#include <mutex>

#include <fmt/format.h>

#include "skinpose/body/artist_body.h"
#include "skinpose/body/box_figure.h"
#include "skinpose/body/makehuman_body.h"
#include "skinpose/body/quadruped_body.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/body/smpl_body.h"
#include "skinpose/mesh/simplify.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

/// Moves every vertex by up to a third of a typical edge (MakeHuman units), so that the
/// simplifier's collapse order, and with it the kept subset, changes with the seed.
void jitter(Vertices& vertices, std::uint64_t seed) {
  constexpr double kAmplitude = 0.06;  // decimetres; hm08's body edges are about 0.1–0.3
  Random random(mix_seed(seed));
  for (Eigen::Index i = 0; i < vertices.size(); ++i) vertices.data()[i] += static_cast<float>(kAmplitude * random.uniform(-1.0, 1.0));
}

/// One MakeHumanData per folder while any body uses it: bodies at several vertex subsets
/// (training draws from many) read the folder once.
std::shared_ptr<const MakeHumanData> shared_makehuman_data(const std::filesystem::path& directory) {
  static std::mutex mutex;
  static std::map<std::filesystem::path, std::weak_ptr<const MakeHumanData>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<const MakeHumanData> data = cache[directory].lock();
  if (!data) {
    data = std::make_shared<const MakeHumanData>(directory);
    cache[directory] = data;
  }
  return data;
}

}  // namespace

const std::vector<Pose>& BodyModel::pose_library() const {
  static const std::vector<Pose> none;
  return none;
}

const std::vector<Pose>& BodyModel::held_out_poses() const {
  static const std::vector<Pose> none;
  return none;
}

std::optional<Pose> BodyModel::sample_own_pose(Random& /*random*/, bool /*held_out*/, std::string* /*source*/) const { return std::nullopt; }

PosedBody BodyModel::posed_natively(const ShapedBody& body, const Pose& pose, float /*perturbation_degrees*/, Random& /*random*/) const {
  return posed(body, pose);
}

Rig BodyModel::rig(const JointPositions& joints) const {
  Rig rig;
  rig.joint_names = skeleton().joint_names();
  rig.joint_parents = skeleton().joint_parents();
  rig.joints = joints;
  rig.vertex_joints = vertex_joints();
  rig.vertex_weights = vertex_weights();
  return rig;
}

std::unique_ptr<BodyModel> open_body_model(const std::string& spec, int vertices, std::uint64_t subset_seed) {
  const std::size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string argument = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "makehuman") {
    auto data = shared_makehuman_data(argument.empty() ? MakeHumanData::default_directory() : std::filesystem::path(argument));
    if (vertices <= 0 || vertices >= kMakeHumanBodyVertexCount) return std::make_unique<MakeHumanBody>(data);
    // The network-resolution template: the default body simplified once; its vertices are
    // a subset of the full body's, so every shape and the ground-truth rig carry over.
    Mesh rest;
    rest.vertices = data->base_vertices().topRows(kMakeHumanBodyVertexCount);
    rest.triangles = data->body_triangles();
    if (subset_seed != 0) jitter(rest.vertices, subset_seed);
    SimplifiedMesh simplified = simplify_to_vertex_count(rest, vertices);
    return std::make_unique<MakeHumanBody>(data, std::move(simplified.kept_vertices), std::move(simplified.mesh.triangles));
  }
  if (kind == "boxes" || kind == "fine-boxes") {
    // The base body only lends its parts' extents, so its network resolution is enough.
    std::shared_ptr<const BodyModel> base = open_body_model(argument.empty() ? "makehuman" : argument, kDefaultNetworkVertexCount, subset_seed);
    return std::make_unique<BoxFigureBody>(std::move(base), kind == "boxes" ? BoxLayout::coarse : BoxLayout::fine, vertices);
  }
  if (kind == "artist") {
    // MakeHuman lends its rest pose and pose library, so its network resolution is enough.
    if (argument.empty()) throw InvalidInputError(fmt::format("--body '{}': give artist:FILE, a skinned character mesh", spec));
    return std::make_unique<ArtistBody>(argument, open_body_model("makehuman", kDefaultNetworkVertexCount), vertices);
  }
  if (kind == "quadruped") {
    if (!argument.empty()) throw InvalidInputError(fmt::format("--body '{}': the quadruped takes no argument", spec));
    return std::make_unique<QuadrupedBody>(vertices, subset_seed);
  }
  if (kind == "smpl" || kind == "smal") {
    if (argument.empty()) throw InvalidInputError(fmt::format("--body {}:FILE.npz: the model file is missing", kind));
    return std::make_unique<SmplBody>(argument, vertices, 2.0f, kind == "smpl" ? SmplLayout::smpl : SmplLayout::smal);
  }
  throw InvalidInputError(fmt::format("--body '{}': expected makehuman, makehuman:DIR, smpl:FILE.npz, smal:FILE.npz, quadruped, boxes:BODY or fine-boxes:BODY (BODY rebuilt from boxes), or artist:FILE (a skinned character)", spec));
}

}  // namespace skinpose
