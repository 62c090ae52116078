#include "skinpose/body/makehuman_body.h"

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/rig/lbs.h"
#include "skinpose/body/makehuman_poses.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/util/error.h"
#include "skinpose/util/parallel_for.h"

namespace skinpose {

namespace {

constexpr float kMetersPerUnit = 0.1f;  // MakeHuman units are decimetres
constexpr int kInfluences = 4;          // matches Sparse-Softmax's K

std::vector<std::string> sided(const std::vector<std::string>& bones, const char* side) {
  std::vector<std::string> out;
  for (const std::string& bone : bones) out.push_back(bone + side);
  return out;
}

}  // namespace

const MakeHumanJointMapping& makehuman_joint_mapping() {
  static const MakeHumanJointMapping mapping = [] {
    MakeHumanJointMapping m;
    m.kept_bones.resize(human_skeleton().joint_count());
    m.position_bones.resize(human_skeleton().joint_count());
    auto set = [&](const char* joint, std::vector<std::string> kept, std::vector<std::string> position) {
      const int j = human_skeleton().index(joint);
      m.kept_bones[j] = std::move(kept);
      m.position_bones[j] = std::move(position);
    };
    const std::vector<std::string> toes = {"toe1-1", "toe2-1", "toe3-1", "toe4-1", "toe5-1"};
    const std::vector<std::string> fingers = {"finger1-1", "finger2-1", "finger3-1", "finger4-1", "finger5-1"};
    const std::vector<std::string> knuckles = {"finger2-1", "finger3-1", "finger4-1", "finger5-1"};
    set("pelvis", {"root"}, {"pelvis.L"});  // pelvis.L starts at the top of the sacrum, on the midline
    set("spine1", {"spine04"}, {"spine04"});
    set("spine2", {"spine02"}, {"spine02"});
    set("spine3", {"spine01"}, {"spine01"});
    set("neck", {"neck01"}, {"neck01"});
    set("head", {"head"}, {"head"});
    for (const auto& [side, name] : std::array<std::pair<const char*, const char*>, 2>{{{".L", "left"}, {".R", "right"}}}) {
      const std::string prefix = std::string(name) + "_";
      set((prefix + "hip").c_str(), sided({"upperleg01"}, side), sided({"upperleg01"}, side));
      set((prefix + "knee").c_str(), sided({"lowerleg01"}, side), sided({"lowerleg01"}, side));
      set((prefix + "ankle").c_str(), sided({"foot"}, side), sided({"foot"}, side));
      set((prefix + "foot").c_str(), sided(toes, side), sided(toes, side));
      set((prefix + "collar").c_str(), sided({"clavicle"}, side), sided({"clavicle"}, side));
      set((prefix + "shoulder").c_str(), sided({"upperarm01"}, side), sided({"upperarm01"}, side));
      set((prefix + "elbow").c_str(), sided({"lowerarm01"}, side), sided({"lowerarm01"}, side));
      set((prefix + "wrist").c_str(), sided({"wrist"}, side), sided({"wrist"}, side));  // palm (metacarpals) too
      set((prefix + "hand").c_str(), sided(fingers, side), sided(knuckles, side));
    }
    return m;
  }();
  return mapping;
}

const std::vector<std::string>& makehuman_held_out_pose_names() {
  static const std::vector<std::string> names = {"benchmark", "fight04", "gym01", "standing05"};
  return names;
}

namespace {

std::vector<std::int32_t> all_body_vertices() {
  std::vector<std::int32_t> all(kMakeHumanBodyVertexCount);
  std::iota(all.begin(), all.end(), 0);
  return all;
}

}  // namespace

MakeHumanBody::MakeHumanBody(std::shared_ptr<const MakeHumanData> data, std::vector<std::int32_t> body_vertices, Triangles triangles)
    : data_(std::move(data)),
      space_(data_->target_names()),
      body_vertices_(body_vertices.empty() ? all_body_vertices() : std::move(body_vertices)),
      triangles_(triangles.size() == 0 && body_vertices_.size() == kMakeHumanBodyVertexCount ? data_->body_triangles() : std::move(triangles)),
      native_(*data_, body_vertices_) {
  for (std::size_t i = 0; i < body_vertices_.size(); ++i) {
    if (body_vertices_[i] < 0 || body_vertices_[i] >= kMakeHumanBodyVertexCount || (i > 0 && body_vertices_[i] <= body_vertices_[i - 1])) {
      throw InvalidInputError("MakeHumanBody: body vertex subset must be ascending indices in [0, 13380)");
    }
  }
  const auto model_vertices = static_cast<int>(body_vertices_.size());
  if (triangles_.size() > 0 && (triangles_.minCoeff() < 0 || triangles_.maxCoeff() >= model_vertices)) {
    throw InvalidInputError("MakeHumanBody: triangles index outside the vertex subset");
  }

  // Skinning weights: every bone's weights go to the joint of its nearest kept ancestor.
  const MakeHumanJointMapping& mapping = makehuman_joint_mapping();
  std::map<std::string, int> joint_of_kept;
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    for (const std::string& bone : mapping.kept_bones[j]) joint_of_kept[data_->bone(bone).name] = j;
  }
  std::vector<std::vector<double>> accumulated(kMakeHumanBodyVertexCount, std::vector<double>(static_cast<std::size_t>(human_skeleton().joint_count()), 0.0));
  for (const auto& [bone_name, pairs] : data_->bone_weights()) {
    std::string bone = bone_name;
    while (!joint_of_kept.contains(bone)) {
      bone = data_->bone(bone).parent;
      if (bone.empty()) throw InvalidInputError(fmt::format("{}: bone '{}' has no mapped ancestor", data_->directory().string(), bone_name));
    }
    const int joint = joint_of_kept.at(bone);
    for (const auto& [vertex, weight] : pairs) {
      if (vertex < kMakeHumanBodyVertexCount) accumulated[vertex][joint] += weight;
    }
  }
  std::vector<std::array<std::pair<float, int>, kInfluences>> top(kMakeHumanBodyVertexCount);
  double dropped_sum = 0.0;
  for (int v = 0; v < kMakeHumanBodyVertexCount; ++v) {
    const double total = std::accumulate(accumulated[v].begin(), accumulated[v].end(), 0.0);
    if (total <= 0.0) throw InvalidInputError(fmt::format("{}: body vertex {} has no skin weight", data_->directory().string(), v));
    std::vector<int> order(static_cast<std::size_t>(human_skeleton().joint_count()));
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + kInfluences, order.end(),
                      [&](int a, int b) { return accumulated[v][a] > accumulated[v][b] || (accumulated[v][a] == accumulated[v][b] && a < b); });
    double kept = 0.0;
    int nonzero = 0;
    for (int j = 0; j < human_skeleton().joint_count(); ++j) nonzero += accumulated[v][j] > 0.0;
    for (int k = 0; k < kInfluences; ++k) kept += accumulated[v][order[k]];
    const double dropped = 1.0 - kept / total;
    dropped_sum += dropped;
    truncation_.max_dropped = std::max(truncation_.max_dropped, dropped);
    truncation_.vertices_with_more_than_four += nonzero > kInfluences;
    for (int k = 0; k < kInfluences; ++k) top[v][k] = {static_cast<float>(accumulated[v][order[k]] / kept), order[k]};
  }
  truncation_.mean_dropped = dropped_sum / kMakeHumanBodyVertexCount;
  vertex_joints_ = JointIndices::Zero(model_vertices, kInfluences);
  vertex_weights_ = JointWeights::Zero(model_vertices, kInfluences);
  for (int i = 0; i < model_vertices; ++i) {
    for (int k = 0; k < kInfluences; ++k) {
      const auto [weight, joint] = top[body_vertices_[i]][k];
      vertex_weights_(i, k) = weight;
      vertex_joints_(i, k) = weight > 0.0f ? joint : 0;
    }
  }

  // The morphed set: model vertices, then each joint-defining vertex once.
  morphed_vertices_ = body_vertices_;
  std::map<std::int32_t, std::int32_t> morphed_index;
  for (std::size_t i = 0; i < body_vertices_.size(); ++i) morphed_index[body_vertices_[i]] = static_cast<std::int32_t>(i);
  joint_sources_.resize(human_skeleton().joint_count());
  std::vector<std::vector<float>> joint_source_weights(human_skeleton().joint_count());
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    const auto& bones = mapping.position_bones[j];
    for (const std::string& bone : bones) {
      const auto& vertices = data_->joint_vertices(data_->bone(bone).head);
      for (const std::int32_t v : vertices) {
        auto [entry, inserted] = morphed_index.try_emplace(v, static_cast<std::int32_t>(morphed_vertices_.size()));
        if (inserted) morphed_vertices_.push_back(v);
        joint_sources_[j].push_back(entry->second);
        joint_source_weights[j].push_back(1.0f / static_cast<float>(bones.size() * vertices.size()));
      }
    }
  }
  joint_source_weights_ = std::move(joint_source_weights);
  for (const std::string& joint : native_.head_joints()) {
    bone_head_sources_.emplace_back();
    for (const std::int32_t v : data_->joint_vertices(joint)) {
      auto [entry, inserted] = morphed_index.try_emplace(v, static_cast<std::int32_t>(morphed_vertices_.size()));
      if (inserted) morphed_vertices_.push_back(v);
      bone_head_sources_.back().push_back(entry->second);
    }
  }
  morphed_base_.resize(static_cast<Eigen::Index>(morphed_vertices_.size()), 3);
  for (std::size_t i = 0; i < morphed_vertices_.size(); ++i) {
    morphed_base_.row(static_cast<Eigen::Index>(i)) = data_->base_vertices().row(morphed_vertices_[i]);
  }

  const std::vector<std::string>& held_out = makehuman_held_out_pose_names();
  const std::vector<Pose> library = makehuman_pose_library(*data_);
  for (std::size_t p = 0; p < library.size(); ++p) {
    const std::string stem = data_->pose_files()[p].stem().string();
    (std::find(held_out.begin(), held_out.end(), stem) != held_out.end() ? held_out_poses_ : pose_library_).push_back(library[p]);
  }

  // Every target, restricted to the morphed set, read on all cores (≈800 files).
  std::vector<std::int32_t> local_of(static_cast<std::size_t>(data_->base_vertices().rows()), -1);
  for (std::size_t i = 0; i < morphed_vertices_.size(); ++i) local_of[morphed_vertices_[i]] = static_cast<std::int32_t>(i);
  targets_.resize(space_.rules().size());
  parallel_for(static_cast<long long>(targets_.size()), static_cast<int>(std::max(1u, std::thread::hardware_concurrency())), [&](long long r) {
    const MorphTarget target = data_->read_target(space_.rules()[r].target);
    LocalTarget& local = targets_[r];
    for (std::size_t e = 0; e < target.indices.size(); ++e) {
      const std::int32_t index = local_of[target.indices[e]];
      if (index < 0) continue;
      local.indices.push_back(index);
      local.deltas.push_back(target.deltas[e]);
    }
  });
}

std::string MakeHumanBody::description() const {
  return fmt::format("makehuman:{} ({} of {} body vertices)", data_->directory().string(), body_vertices_.size(), kMakeHumanBodyVertexCount);
}

nlohmann::json MakeHumanBody::shape_to_json(const std::vector<float>& shape) const { return space_.to_json(shape); }

ShapedBody MakeHumanBody::shaped(const std::vector<float>& shape) const {
  Vertices morphed = morphed_base_;
  for (const auto& [rule, weight] : space_.target_weights(shape)) {
    const LocalTarget& target = targets_[rule];
    for (std::size_t e = 0; e < target.indices.size(); ++e) morphed.row(target.indices[e]) += weight * target.deltas[e].transpose();
  }
  morphed *= kMetersPerUnit;
  ShapedBody body;
  body.vertices = morphed.topRows(static_cast<Eigen::Index>(body_vertices_.size()));
  body.joints = JointPositions::Zero(human_skeleton().joint_count(), 3);
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    for (std::size_t s = 0; s < joint_sources_[j].size(); ++s) body.joints.row(j) += joint_source_weights_[j][s] * morphed.row(joint_sources_[j][s]);
  }
  body.bone_heads = Vertices::Zero(static_cast<Eigen::Index>(bone_head_sources_.size()), 3);
  for (std::size_t b = 0; b < bone_head_sources_.size(); ++b) {
    for (const std::int32_t s : bone_head_sources_[b]) body.bone_heads.row(static_cast<Eigen::Index>(b)) += morphed.row(s);
    body.bone_heads.row(static_cast<Eigen::Index>(b)) /= static_cast<float>(bone_head_sources_[b].size());
  }
  return body;
}

PosedBody MakeHumanBody::posed(const ShapedBody& body, const Pose& pose) const {
  const Transforms transforms = skinning_transforms(body.joints, human_skeleton().joint_parents(), pose.rotations);
  return {skin_vertices(body.vertices, vertex_joints_, vertex_weights_, transforms), posed_joints(body.joints, transforms)};
}

PosedBody MakeHumanBody::posed_natively(const ShapedBody& body, const Pose& pose, float perturbation_degrees, Random& random) const {
  return native_.posed(body, native_.bone_rotations(pose, perturbation_degrees, random));
}

}  // namespace skinpose
