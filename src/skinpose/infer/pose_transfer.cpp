#include "skinpose/infer/pose_transfer.h"

#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include "skinpose/body/skinning_fit.h"
#include "skinpose/infer/facing.h"
#include "skinpose/infer/lying.h"
#include "skinpose/infer/network_mesh.h"
#include "skinpose/infer/rig_prediction.h"
#include "skinpose/infer/user_frame.h"
#include "skinpose/mesh/geometry.h"
#include "skinpose/mesh/mesh_parts.h"
#include "skinpose/mesh/tear_repair.h"
#include "skinpose/mesh/topology.h"
#include "skinpose/mesh/weld.h"

namespace skinpose {

struct PreparedSource::State {
  NetworkConfig config;
  CanonicalFrame frame;
  Mesh file_mesh;        ///< as given (topology and attributes of the output)
  WeldedMesh welded;     ///< canonical frame
  NetworkMesh network;
  bool turned = false;   ///< turned around to face the networks' front (facing.h)
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  ///< applied for the networks (PreparedMesh::rotation)
  NetworkRig network_rig;
  Rig kept_rig;          ///< at the kept vertices
  Rig rig;               ///< at every welded vertex, canonical frame
  std::unique_ptr<SubsetInterpolator> interpolator;
  VertexRings kept_rings;  ///< of the network mesh, for smoothing residuals
  std::vector<std::vector<Eigen::Index>> rigid_parts;  ///< welded vertices of each small separate part
};

namespace {

/// Separate parts of the surface so small that they are rigid pieces (eyes, buttons, armour
/// plates): components with under `kRigidPartArea` of the surface area.
constexpr double kRigidPartArea = 0.02;

std::vector<std::vector<Eigen::Index>> small_parts(const Mesh& mesh) {
  MeshParts all = mesh_parts(mesh);
  if (all.vertices.size() < 2) return {};
  std::vector<std::vector<Eigen::Index>> parts;
  for (std::size_t c = 0; c < all.vertices.size(); ++c) {
    if (all.vertices[c].size() >= 3 && all.areas[c] < kRigidPartArea * all.total_area) parts.push_back(std::move(all.vertices[c]));
  }
  return parts;
}

/// Each part of `posed` replaced by its rest shape under the rigid motion that fits it best
/// (Kabsch), so that no small part bends or tears.
void make_parts_rigid(const Vertices& rest, Vertices& posed, const std::vector<std::vector<Eigen::Index>>& parts) {
  for (const std::vector<Eigen::Index>& part : parts) {
    const auto count = static_cast<Eigen::Index>(part.size());
    Vertices part_rest(count, 3), part_posed(count, 3);
    for (Eigen::Index k = 0; k < count; ++k) part_rest.row(k) = rest.row(part[k]), part_posed.row(k) = posed.row(part[k]);
    const Eigen::Matrix4f motion =
        fit_joint_transforms(part_rest, part_posed, JointIndices::Zero(count, 1), JointWeights::Ones(count, 1), {-1}, 0.0f).front();
    for (Eigen::Index k = 0; k < count; ++k) {
      posed.row(part[k]) = (motion.topLeftCorner<3, 3>() * part_rest.row(k).transpose() + motion.topRightCorner<3, 1>()).transpose();
    }
  }
}

/// The pose turned by `rotation` about `centre` (the source's network centre, where its
/// result sits): transforms and residual alike.
void rotate(FramePose& frame, const Eigen::Matrix3f& rotation, const Eigen::Vector3f& centre) {
  for (Eigen::Matrix4f& a : frame.transforms) {
    a.topLeftCorner<3, 3>() = (rotation * a.topLeftCorner<3, 3>()).eval();
    a.topRightCorner<3, 1>() = (rotation * (a.topRightCorner<3, 1>() - centre) + centre).eval();
  }
  frame.kept_residual = (frame.kept_residual * rotation.transpose()).eval();
}

/// `sweeps` Jacobi steps of r ← ½ r + ½ mean(1-ring of r).
Vertices smoothed(const Vertices& values, const VertexRings& rings, int sweeps) {
  Vertices current = values, next(values.rows(), 3);
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (Eigen::Index v = 0; v < current.rows(); ++v) {
      const auto begin = rings.offsets[static_cast<std::size_t>(v)], end = rings.offsets[static_cast<std::size_t>(v) + 1];
      if (begin == end) {
        next.row(v) = current.row(v);
        continue;
      }
      Eigen::RowVector3f sum = Eigen::RowVector3f::Zero();
      for (auto i = begin; i < end; ++i) sum += current.row(rings.neighbors[static_cast<std::size_t>(i)]);
      next.row(v) = 0.5f * current.row(v) + 0.5f * sum / static_cast<float>(end - begin);
    }
    std::swap(current, next);
  }
  return current;
}

/// The fit's problem for one reference: the source at its kept vertices (canonical frame,
/// rest) with its skinning rig, and the reference's network mesh with its predicted rig.
PoseFitProblem fit_problem(const PreparedSource::State& s, const NetworkMesh& reference, const NetworkRig& reference_rig) {
  PoseFitProblem problem;
  problem.source = s.network.simplified.mesh.vertices;
  problem.source_joints = s.kept_rig.vertex_joints;
  problem.source_weights = s.kept_rig.vertex_weights;
  problem.source_rest = s.kept_rig.joints;
  problem.parents = s.config.skeleton.joint_parents();
  problem.reference = reference.input.vertices;
  const VertexValues& weights = reference_rig.weights;
  problem.reference_parts.resize(static_cast<std::size_t>(weights.rows()));
  for (Eigen::Index v = 0; v < weights.rows(); ++v) weights.row(v).maxCoeff(&problem.reference_parts[static_cast<std::size_t>(v)]);
  problem.reference_joints = reference_rig.joints;
  return problem;
}

}  // namespace

PreparedSource::PreparedSource(PoseNetworks& networks, const Mesh& source_file, const FrameOptions& frame, const std::string& name,
                               float weight_diffusion, const Eigen::Matrix3f& roll)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.config = networks.config();
  s.file_mesh = source_file;
  s.file_mesh.skin.reset();
  PreparedMesh prepared = prepare_mesh(source_file, frame, s.config, name);
  if (!roll.isIdentity()) rotate(prepared, roll);
  s.network_rig = std::move(rig_facing_forward(networks, {&prepared}, frame.detect_facing).front());
  s.frame = prepared.frame;
  s.welded = std::move(prepared.welded);
  s.network = std::move(prepared.network);
  s.turned = prepared.turned;
  s.rotation = prepared.rotation;
  // The transfer network reads the raw prediction; skinning uses the kept and diffused weights.
  const NetworkRig skinning = skinning_rig(s.network_rig, s.network, weight_diffusion);
  s.kept_rig = network_resolution_rig(s.config, s.network, skinning);
  s.interpolator = std::make_unique<SubsetInterpolator>(s.welded.mesh, s.network.simplified.kept_vertices);
  s.rig = full_resolution_rig(s.config, s.welded.mesh, s.network, skinning, *s.interpolator);
  s.kept_rings = vertex_rings(s.network.vertex_count(), s.network.simplified.mesh.triangles);
  s.rigid_parts = small_parts(s.welded.mesh);
}

PreparedSource::~PreparedSource() = default;
PreparedSource::PreparedSource(PreparedSource&&) noexcept = default;

Rig PreparedSource::file_rig() const { return from_canonical(state_->frame, unweld(state_->rig, state_->welded.original_to_welded)); }

const CanonicalFrame& PreparedSource::frame() const { return state_->frame; }

bool PreparedSource::turned() const { return state_->turned; }

JointPositions PreparedSource::canonical_joints() const { return state_->rig.joints; }

Transforms PreparedSource::file_transforms(const Transforms& canonical) const { return from_canonical(state_->frame, canonical); }

Mesh PreparedSource::assemble(const Transforms& canonical_transforms, const Vertices& kept_residual, bool repair_tears) const {
  const State& s = *state_;
  const Vertices skinned = skin_vertices(s.welded.mesh.vertices, s.rig.vertex_joints, s.rig.vertex_weights, canonical_transforms);
  Vertices posed = skinned + s.interpolator->interpolate(kept_residual);
  make_parts_rigid(s.welded.mesh.vertices, posed, s.rigid_parts);
  if (repair_tears) skinpose::repair_tears(s.welded.mesh, posed);
  Mesh out = s.file_mesh;
  out.vertices = from_canonical(s.frame, unweld(posed, s.welded.original_to_welded));
  return out;
}

namespace {

/// The source posed like one reference copy (a candidate), in the source's canonical frame,
/// as the reference's networks frame has it: the network's output, or the fit where it
/// explains the reference (FramePose::fit_distance).
FramePose posed_like(const PreparedSource::State& s, const PreparedMesh& r, const NetworkRig& reference_rig, const Vertices& predicted,
                     int residual_smoothing, const PoseFitOptions& fit) {
  FramePose frame;
  // In the source's canonical frame; the network frame differs by the kept vertices' centre.
  const Vertices kept_posed = (predicted.rowwise() + s.network.centre.transpose()).eval();
  frame.transforms = fit_joint_transforms(s.network.simplified.mesh.vertices, kept_posed, s.kept_rig.vertex_joints, s.kept_rig.vertex_weights,
                                          s.config.skeleton.joint_parents());
  const Vertices skinned = skin_vertices(s.network.simplified.mesh.vertices, s.kept_rig.vertex_joints, s.kept_rig.vertex_weights, frame.transforms);
  frame.kept_residual = smoothed(kept_posed - skinned, s.kept_rings, residual_smoothing);
  if (fit.iterations == 0) return frame;
  const PoseFit fitted = fit_pose_best_start(fit_problem(s, r.network, reference_rig), frame.transforms, fit);
  if (fitted.mean_distance > fit.accept_distance) return frame;
  frame.fit_distance = fitted.mean_distance;
  // The network's correction belongs to its own pose, not the fitted one: the result is the
  // articulated LBS alone, a deformation that cannot tear.
  frame.kept_residual.setZero();
  frame.transforms = fitted.transforms;
  // The fit anchors the reference at the network's posed root; the result goes where the
  // source was (bounding-box centres), as the networks are trained to put it.
  const Vertices fitted_kept = skin_vertices(s.network.simplified.mesh.vertices, s.kept_rig.vertex_joints, s.kept_rig.vertex_weights, frame.transforms);
  const Eigen::Vector3f shift = s.network.centre - bounding_box(fitted_kept).center();
  for (Eigen::Matrix4f& a : frame.transforms) a.topRightCorner<3, 1>() += shift;
  return frame;
}

/// Whether a rolled copy's fit is clearly nearer the reference than `kept`'s (kRollMargin).
bool clearly_nearer(const FramePose& rolled, const FramePose& kept) { return rolled.fit_distance < kRollMargin * kept.fit_distance; }

/// The reference as read and, where the fit may choose (PoseFitOptions::also_rolled), rolled
/// each way to stand up if it lies (lying.h): the first copy is the reference as read.
std::vector<PreparedMesh> reference_copies(PreparedMesh reference, const PoseFitOptions& fit, BodyPlan plan) {
  std::vector<PreparedMesh> copies;
  if (fit.iterations > 0 && fit.also_rolled) {
    for (const Eigen::Matrix3f& roll : upright_rolls(plan)) {
      copies.push_back(reference);
      rotate(copies.back(), roll);
    }
  }
  copies.insert(copies.begin(), std::move(reference));
  return copies;
}

/// A batch of references, each as its copies (reference_copies), and their rigs in the same
/// order: what posing a source needs of them, made once for every source copy.
struct RiggedReferences {
  std::vector<std::vector<PreparedMesh>> copies;
  std::vector<NetworkRig> rigs;
};

/// references[first…] prepared, copied and rigged in one batch, as many as `batch` of equal
/// network vertex counts.
RiggedReferences rig_references(PoseNetworks& networks, const NetworkConfig& config, const std::vector<const Mesh*>& references, std::size_t first,
                                const FrameOptions& frame, const std::vector<std::string>& names, int batch, const PoseFitOptions& fit) {
  RiggedReferences out;
  for (std::size_t i = first; i < references.size() && out.copies.size() < static_cast<std::size_t>(std::max(batch, 1)); ++i) {
    PreparedMesh r = prepare_mesh(*references[i], frame, config, names[i]);
    if (!out.copies.empty() && r.network.vertex_count() != out.copies.front().front().network.vertex_count()) break;  // a batch needs one size
    out.copies.push_back(reference_copies(std::move(r), fit, body_plan(config.skeleton)));
  }
  std::vector<PreparedMesh*> members;
  for (std::vector<PreparedMesh>& copies : out.copies) {
    for (PreparedMesh& copy : copies) members.push_back(&copy);
  }
  out.rigs = rig_facing_forward(networks, members, frame.detect_facing);
  return out;
}

/// The source posed like each reference of the batch: of each one's copies, the one whose
/// fit is nearest, a rolled one only by a clear margin (lying.h).
std::vector<FramePose> pose_rigged(PoseNetworks& networks, const PreparedSource::State& s, const RiggedReferences& references,
                                   int residual_smoothing, const PoseFitOptions& fit) {
  std::vector<const NetworkInput*> inputs;
  for (const std::vector<PreparedMesh>& copies : references.copies) {
    for (const PreparedMesh& copy : copies) inputs.push_back(&copy.network.input);
  }
  const std::vector<Vertices> predicted = networks.transfer(s.network.input, s.network_rig, inputs, references.rigs);  // network frame
  std::vector<FramePose> frames;
  std::size_t member = 0;
  for (const std::vector<PreparedMesh>& copies : references.copies) {
    std::size_t chosen = 0;
    FramePose frame;
    for (std::size_t c = 0; c < copies.size(); ++c, ++member) {
      FramePose candidate = posed_like(s, copies[c], references.rigs[member], predicted[member], residual_smoothing, fit);
      if (c == 0 || clearly_nearer(candidate, frame)) chosen = c, frame = std::move(candidate);
    }
    const PreparedMesh& r = copies[chosen];
    const NetworkRig& rig = references.rigs[member - copies.size() + chosen];
    // Each was rotated for the networks (turned round, rolled); the result is posed the way
    // the reference is, in the source's frame.
    const Eigen::Matrix3f relative = s.rotation * r.rotation.transpose();
    if (!relative.isIdentity()) rotate(frame, relative, s.network.centre);
    const SubsetInterpolator interpolator(r.welded.mesh, r.network.simplified.kept_vertices);
    const Rig full = full_resolution_rig(s.config, r.welded.mesh, r.network, rig, interpolator);
    frame.reference_rig = from_canonical(r.frame, unweld(full, r.welded.original_to_welded));
    frame.reference_frame = r.frame;
    frame.reference_turned = r.turned;
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace

std::vector<FramePose> pose_frames(PoseNetworks& networks, const PreparedSource& source, const std::vector<const Mesh*>& references,
                                   const FrameOptions& reference_frame, const std::vector<std::string>& names, int batch,
                                   int residual_smoothing, const PoseFitOptions& fit) {
  const PreparedSource::State& s = source.state();
  std::vector<FramePose> frames;
  while (frames.size() < references.size()) {
    const RiggedReferences rigged = rig_references(networks, s.config, references, frames.size(), reference_frame, names, batch, fit);
    for (FramePose& frame : pose_rigged(networks, s, rigged, residual_smoothing, fit)) frames.push_back(std::move(frame));
  }
  return frames;
}

PoseTransferResult transfer_pose(PoseNetworks& networks, const Mesh& source, const Mesh& reference, const PoseTransferOptions& options) {
  std::vector<Eigen::Matrix3f> rolls{Eigen::Matrix3f::Identity()};
  if (options.fit.iterations > 0 && options.fit.also_rolled) {
    for (const Eigen::Matrix3f& roll : upright_rolls(body_plan(networks.config().skeleton))) rolls.push_back(roll);
  }
  const RiggedReferences rigged =
      rig_references(networks, networks.config(), {&reference}, 0, options.reference_frame, {options.reference_name}, 1, options.fit);
  // The source as read, then rolled each way (lying.h): the copy whose pose fits clearly best.
  std::optional<PreparedSource> prepared;
  FramePose frame;
  for (const Eigen::Matrix3f& roll : rolls) {
    PreparedSource copy(networks, source, options.source_frame, options.source_name, options.weight_diffusion, roll);
    FramePose posed = std::move(pose_rigged(networks, copy.state(), rigged, options.residual_smoothing, options.fit).front());
    if (!prepared || clearly_nearer(posed, frame)) prepared.emplace(std::move(copy)), frame = std::move(posed);
  }
  PoseTransferResult result;
  result.posed = prepared->assemble(frame.transforms, frame.kept_residual, options.repair_tears);
  result.source_rig = prepared->file_rig();
  result.reference_rig = std::move(frame.reference_rig);
  result.transforms = prepared->file_transforms(frame.transforms);
  result.source_frame = prepared->frame();
  result.reference_frame = frame.reference_frame;
  result.source_turned = prepared->turned();
  result.reference_turned = frame.reference_turned;
  result.fit_distance = frame.fit_distance;
  return result;
}

Skin posed_skin(const PoseTransferResult& result) {
  const Rig& rig = result.source_rig;
  std::vector<Eigen::Matrix4f> frames;
  for (int j = 0; j < rig.joint_count(); ++j) {
    Eigen::Matrix4f at_joint = Eigen::Matrix4f::Identity();
    at_joint.topRightCorner<3, 1>() = rig.joints.row(j).transpose();
    frames.push_back(result.transforms[static_cast<std::size_t>(j)] * at_joint);
  }
  return rig_skin(rig, frames);
}

}  // namespace skinpose
