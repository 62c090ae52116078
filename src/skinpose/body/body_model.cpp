#include "skinpose/body/body_model.h"

#include <fmt/format.h>

#include "skinpose/body/makehuman_body.h"
#include "skinpose/body/skeleton.h"
#include "skinpose/body/smpl_body.h"
#include "skinpose/mesh/simplify.h"
#include "skinpose/util/error.h"

namespace skinpose {

const std::vector<Pose>& BodyModel::pose_library() const {
  static const std::vector<Pose> none;
  return none;
}

Rig BodyModel::rig(const JointPositions& joints) const {
  Rig rig;
  rig.joint_names = skeleton_joint_name_list();
  rig.joint_parents = skeleton_joint_parent_list();
  rig.joints = joints;
  rig.vertex_joints = vertex_joints();
  rig.vertex_weights = vertex_weights();
  return rig;
}

std::unique_ptr<BodyModel> open_body_model(const std::string& spec, int vertices) {
  const std::size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string argument = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "makehuman") {
    auto data = std::make_shared<const MakeHumanData>(argument.empty() ? MakeHumanData::default_directory() : std::filesystem::path(argument));
    if (vertices <= 0 || vertices >= kMakeHumanBodyVertexCount) return std::make_unique<MakeHumanBody>(data);
    // The network-resolution template: the default body simplified once; its vertices are
    // a subset of the full body's, so every shape and the ground-truth rig carry over.
    Mesh rest;
    rest.vertices = data->base_vertices().topRows(kMakeHumanBodyVertexCount);
    rest.triangles = data->body_triangles();
    SimplifiedMesh simplified = simplify_to_vertex_count(rest, vertices);
    return std::make_unique<MakeHumanBody>(data, std::move(simplified.kept_vertices), std::move(simplified.mesh.triangles));
  }
  if (kind == "smpl") {
    if (argument.empty()) throw InvalidInputError("--body smpl:FILE.npz: the SMPL model file is missing");
    return std::make_unique<SmplBody>(argument, vertices);
  }
  throw InvalidInputError(fmt::format("--body '{}': expected makehuman, makehuman:DIR or smpl:FILE.npz", spec));
}

}  // namespace skinpose
