#include "skinpose/body/artist_body.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/io/mesh_io.h"
#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/mesh/simplify.h"
#include "skinpose/mesh/weld.h"
#include "skinpose/rig/bone_alignment.h"
#include "skinpose/rig/human_bones.h"
#include "skinpose/rig/lbs.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/util/error.h"
#include "skinpose/util/random.h"

namespace skinpose {

namespace {

constexpr float kShortest = 1.5f, kTallest = 1.95f;

}  // namespace

ArtistBody::ArtistBody(const std::filesystem::path& file, std::shared_ptr<const BodyModel> base, int vertices)
    : file_(file), base_(std::move(base)) {
  const std::string name = file.string();
  if (base_->skeleton() != human_skeleton()) throw InvalidInputError(fmt::format("{}: an artist's body needs a human base body", name));
  const WeldedMesh welded = weld_vertices(read_mesh(file));
  std::optional<Rig> rig = human_rig(welded.mesh);
  if (!rig) throw InvalidInputError(fmt::format("{}: its skeleton does not name a person's hips, shoulders and head", name));
  // Into meters, Y up, facing +Z, as its skeleton says.
  FrameOptions options;
  options.detect_axes = true;
  const CanonicalFrame frame = canonical_frame(welded.mesh, options, name);
  Vertices vertices_in_frame = to_canonical(frame, welded.mesh.vertices);
  JointPositions joints = to_canonical(frame, Vertices(rig->joints));
  triangles_ = welded.mesh.triangles;
  vertex_joints_ = rig->vertex_joints;
  vertex_weights_ = rig->vertex_weights;
  if (vertices > 0 && welded.mesh.vertex_count() > vertices) {
    Mesh canonical = welded.mesh;
    canonical.vertices = vertices_in_frame;
    const SimplifiedMesh simplified = simplify_to_vertex_count(canonical, vertices);
    const auto kept = static_cast<Eigen::Index>(simplified.kept_vertices.size());
    Vertices kept_vertices(kept, 3);
    JointIndices kept_joints(kept, vertex_joints_.cols());
    JointWeights kept_weights(kept, vertex_weights_.cols());
    for (Eigen::Index i = 0; i < kept; ++i) {
      const auto v = simplified.kept_vertices[static_cast<std::size_t>(i)];
      kept_vertices.row(i) = vertices_in_frame.row(v), kept_joints.row(i) = vertex_joints_.row(v), kept_weights.row(i) = vertex_weights_.row(v);
    }
    vertices_in_frame = std::move(kept_vertices);
    vertex_joints_ = std::move(kept_joints);
    vertex_weights_ = std::move(kept_weights);
    triangles_ = simplified.mesh.triangles;
  }
  // The limbs turned to the base body's rest pose (bone directions only: the artist's
  // lengths stay).
  Random random(1);
  const ShapedBody base_rest = base_->shaped(base_->sample_shape(random));
  const Transforms to_base = bone_aligning_transforms(joints, base_rest.joints, human_skeleton().joint_parents());
  rest_ = skin_vertices(vertices_in_frame, vertex_joints_, vertex_weights_, to_base);
  joints_ = posed_joints(joints, to_base);
  height_ = bounding_box(rest_).extent().y();
  if (!(height_ > 0)) throw InvalidInputError(fmt::format("{}: the body has no height", name));
}

std::string ArtistBody::description() const { return fmt::format("artist:{} ({} vertices)", file_.string(), rest_.rows()); }

const Skeleton& ArtistBody::skeleton() const { return human_skeleton(); }

std::vector<float> ArtistBody::sample_shape(Random& random) const { return {static_cast<float>(random.uniform(kShortest, kTallest))}; }

nlohmann::json ArtistBody::shape_to_json(const std::vector<float>& shape) const { return {{"height", shape.at(0)}}; }

std::vector<float> ArtistBody::shape_from_json(const nlohmann::json& json) const {
  if (!json.is_object() || !json.contains("height") || !json["height"].is_number()) {
    throw InvalidInputError(fmt::format("{}: an artist body's shape is {{\"height\": meters}}", file_.string()));
  }
  return {json["height"].get<float>()};
}

ShapedBody ArtistBody::shaped(const std::vector<float>& shape) const {
  if (shape.size() != 1 || !(shape[0] > 0)) throw InvalidInputError(fmt::format("{}: an artist body's shape is one height", file_.string()));
  const float scale = shape[0] / height_;
  return {rest_ * scale, joints_ * scale, {}};
}

PosedBody ArtistBody::posed(const ShapedBody& body, const Pose& pose) const {
  const Transforms transforms = skinning_transforms(body.joints, human_skeleton().joint_parents(), pose.rotations);
  return {skin_vertices(body.vertices, vertex_joints_, vertex_weights_, transforms), posed_joints(body.joints, transforms)};
}

std::vector<std::filesystem::path> artist_meshes(const std::filesystem::path& folder, const std::vector<std::string>& held_out) {
  if (!std::filesystem::is_directory(folder)) throw InvalidInputError(fmt::format("{}: no such folder of artist meshes", folder.string()));
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
    const std::string extension = entry.path().extension().string();
    if (!entry.is_regular_file() || (extension != ".pmd" && extension != ".glb" && extension != ".gltf" && extension != ".fbx" && extension != ".dae")) continue;
    if (std::find(held_out.begin(), held_out.end(), entry.path().stem().string()) != held_out.end()) continue;
    out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace skinpose
