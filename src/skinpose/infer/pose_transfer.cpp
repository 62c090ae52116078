#include "skinpose/infer/pose_transfer.h"

#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/rig/bone_alignment.h"
#include "skinpose/rig/skinning_fit.h"
#include "skinpose/infer/facing.h"
#include "skinpose/infer/lying.h"
#include "skinpose/infer/network_mesh.h"
#include "skinpose/infer/readings.h"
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
  bool by_skeleton = false;  ///< rigged by the file's skeleton (skeleton_rig.h)
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  ///< applied for the networks (PreparedMesh::rotation)
  Eigen::Matrix3f reading = Eigen::Matrix3f::Identity();   ///< the roll or turn it was read in (readings.h)
  NetworkRig network_rig;
  NetworkRig skinning;   ///< the network rig as it skins (kept and diffused weights)
  Rig kept_rig;          ///< at the kept vertices
  Rig rig;               ///< at every welded vertex, canonical frame (a reading: once it is chosen, complete_rig)
  std::shared_ptr<const SubsetInterpolator> interpolator;  ///< shared by the readings: it does not turn
  VertexRings kept_rings;  ///< of the network mesh, for smoothing residuals
  std::vector<std::vector<Eigen::Index>> rigid_parts;  ///< welded vertices of each small separate part
  std::shared_ptr<const TearRepairTopology> tear_topology;  ///< of the welded mesh: built once, however many frames are mended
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
                               float weight_diffusion, const Eigen::Matrix3f& roll, bool file_skeleton)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.config = networks.config();
  s.file_mesh = source_file;
  s.file_mesh.skin.reset();
  PreparedMesh prepared = prepare_mesh(source_file, frame, s.config, name, file_skeleton);
  if (!roll.isIdentity()) rotate(prepared, roll);
  s.reading = roll;
  s.network_rig = std::move(rig_facing_forward(networks, {&prepared}, frame.detect_facing).front());
  s.frame = prepared.frame;
  s.welded = std::move(prepared.welded);
  s.network = std::move(prepared.network);
  s.turned = prepared.turned;
  s.rotation = prepared.rotation;
  s.interpolator = std::make_shared<const SubsetInterpolator>(s.welded.mesh, s.network.simplified.kept_vertices);
  s.kept_rings = vertex_rings(s.network.vertex_count(), s.network.simplified.mesh.triangles);
  s.rigid_parts = small_parts(s.welded.mesh);
  s.tear_topology = std::make_shared<const TearRepairTopology>(tear_repair_topology(s.welded.mesh));
  if (prepared.skeleton_rig) {
    // The artist's weights skin as they are: nothing to keep to a support or diffuse.
    s.by_skeleton = true;
    s.skinning = s.network_rig;
    s.kept_rig = network_resolution_rig(s.config, s.network, s.skinning);
    s.rig = std::move(*prepared.skeleton_rig);
    return;
  }
  skin_from_network_rig(s, weight_diffusion);
  complete_rig();
}

void PreparedSource::skin_from_network_rig(State& s, float weight_diffusion) {
  // The transfer network reads the raw prediction; skinning uses the kept and diffused weights.
  s.skinning = skinning_rig(s.network_rig, s.network, weight_diffusion);
  s.kept_rig = network_resolution_rig(s.config, s.network, s.skinning);
}

void PreparedSource::complete_rig() {
  State& s = *state_;
  if (s.rig.joint_count() == 0) s.rig = full_resolution_rig(s.config, s.welded.mesh, s.network, s.skinning, *s.interpolator);
}

std::vector<PreparedSource> PreparedSource::readings(PoseNetworks& networks, const std::vector<Eigen::Matrix3f>& turns, float weight_diffusion) const {
  const State& s = *state_;
  std::vector<PreparedMesh> meshes;
  for (const Eigen::Matrix3f& turn : turns) {
    meshes.push_back({s.frame, s.welded, s.network, s.turned, s.rotation});
    rotate(meshes.back(), turn);
  }
  std::vector<const NetworkInput*> inputs;
  for (const PreparedMesh& mesh : meshes) inputs.push_back(&mesh.network.input);
  std::vector<NetworkRig> rigs = networks.rig(inputs);  // one batch
  std::vector<PreparedSource> out;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    PreparedSource copy;
    State& c = *copy.state_;
    c.config = s.config;
    c.file_mesh = s.file_mesh;
    c.frame = meshes[i].frame;
    c.welded = std::move(meshes[i].welded);
    c.network = std::move(meshes[i].network);
    c.turned = meshes[i].turned;
    c.rotation = meshes[i].rotation;
    c.reading = turns[i] * s.reading;
    c.network_rig = std::move(rigs[i]);
    c.interpolator = s.interpolator;
    c.kept_rings = s.kept_rings;
    c.rigid_parts = s.rigid_parts;
    c.tear_topology = s.tear_topology;
    skin_from_network_rig(c, weight_diffusion);
    out.push_back(std::move(copy));
  }
  return out;
}

PreparedSource::PreparedSource() : state_(std::make_unique<State>()) {}

PreparedSource::~PreparedSource() = default;
PreparedSource::PreparedSource(PreparedSource&&) noexcept = default;

Rig PreparedSource::file_rig() const { return from_canonical(state_->frame, unweld(state_->rig, state_->welded.original_to_welded)); }

const CanonicalFrame& PreparedSource::frame() const { return state_->frame; }

bool PreparedSource::turned() const { return state_->turned; }

bool PreparedSource::by_skeleton() const { return state_->by_skeleton; }

JointPositions PreparedSource::canonical_joints() const { return state_->rig.joints; }

Transforms PreparedSource::file_transforms(const Transforms& canonical) const { return from_canonical(state_->frame, canonical); }

Mesh PreparedSource::assemble(const Transforms& canonical_transforms, const Vertices& kept_residual, bool repair_tears, Vertices* unmended) const {
  const State& s = *state_;
  const Vertices skinned = skin_vertices(s.welded.mesh.vertices, s.rig.vertex_joints, s.rig.vertex_weights, canonical_transforms);
  Vertices posed = skinned + s.interpolator->interpolate(kept_residual);
  make_parts_rigid(s.welded.mesh.vertices, posed, s.rigid_parts);
  if (unmended != nullptr) *unmended = from_canonical(s.frame, unweld(posed, s.welded.original_to_welded));
  if (repair_tears) skinpose::repair_tears(s.welded.mesh, *s.tear_topology, posed);
  Mesh out = s.file_mesh;
  out.vertices = from_canonical(s.frame, unweld(posed, s.welded.original_to_welded));
  return out;
}

namespace {

/// The source posed like one reference copy (a candidate), in the source's canonical frame,
/// as the reference's networks frame has it: the network's output, or the fit where it
/// explains the reference (FramePose::fit_distance).
FramePose fitted_from(const PreparedSource::State& s, const PreparedMesh& r, const NetworkRig& reference_rig, FramePose frame, const PoseFitOptions& fit);

FramePose posed_like(const PreparedSource::State& s, const PreparedMesh& r, const NetworkRig& reference_rig, const Vertices& predicted,
                     int residual_smoothing, const PoseFitOptions& fit) {
  FramePose frame;
  // In the source's canonical frame; the network frame differs by the kept vertices' centre.
  const Vertices kept_posed = (predicted.rowwise() + s.network.centre.transpose()).eval();
  frame.transforms = fit_joint_transforms(s.network.simplified.mesh.vertices, kept_posed, s.kept_rig.vertex_joints, s.kept_rig.vertex_weights,
                                          s.config.skeleton.joint_parents());
  const Vertices skinned = skin_vertices(s.network.simplified.mesh.vertices, s.kept_rig.vertex_joints, s.kept_rig.vertex_weights, frame.transforms);
  frame.kept_residual = smoothed(kept_posed - skinned, s.kept_rings, residual_smoothing);
  return fitted_from(s, r, reference_rig, std::move(frame), fit);
}

/// The source posed like a reading without the transfer network: its skeleton's bones turned
/// onto the reference's (bone_alignment.h), its root on the reference's, then fitted. Where
/// the fit explains nothing, the result waits for the network (needs_network).
FramePose aligned_like(const PreparedSource::State& s, const PreparedMesh& r, const NetworkRig& reference_rig, const PoseFitOptions& fit) {
  FramePose frame;
  const JointPositions target = reference_rig.joints.rowwise() + s.network.centre.transpose();  // the network frame, as predictions are
  frame.transforms = bone_aligning_transforms(s.kept_rig.joints, target, s.config.skeleton.joint_parents());
  const Eigen::Vector3f to_root = (target.row(0) - s.kept_rig.joints.row(0)).transpose();
  for (Eigen::Matrix4f& a : frame.transforms) a.topRightCorner<3, 1>() += to_root;
  frame.kept_residual = Vertices::Zero(s.network.vertex_count(), 3);
  return fitted_from(s, r, reference_rig, std::move(frame), fit);
}

/// `frame` refined by the pose fit where it explains the reference (FramePose::fit_distance).
FramePose fitted_from(const PreparedSource::State& s, const PreparedMesh& r, const NetworkRig& reference_rig, FramePose frame, const PoseFitOptions& fit) {
  if (fit.iterations == 0) return frame;
  const PoseFit fitted = fit_pose_best_start(fit_problem(s, r.network, reference_rig), frame.transforms, fit);
  frame.reading_distance = fitted.mean_distance;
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

/// Whether another copy's fit is clearly nearer the reference than `kept`'s: a rolled
/// animal's accepted fit by kRollMargin (lying.h), a person's reading by where its fit ended
/// (PoseFitOptions::reading_margin, readings.h).
bool clearly_nearer(const FramePose& other, const FramePose& kept, BodyPlan plan, const PoseFitOptions& fit) {
  if (plan == BodyPlan::biped) return other.reading_distance < fit.reading_margin * kept.reading_distance && other.reading_distance < fit.reading_accept;
  return other.fit_distance < kRollMargin * kept.fit_distance;
}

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

/// Whether a person is also read turned to face the networks (readings.h).
bool reads_turns(const PoseFitOptions& fit, const NetworkConfig& config) {
  return fit.iterations > 0 && fit.also_turned && body_plan(config.skeleton) == BodyPlan::biped;
}

/// One way of reading a reference: the mesh as the networks saw it, its rig, and the turn it
/// was read in since it was read as it is (readings.h; identity for the copy as read and for
/// rolled ones, whose rolls `mesh.rotation` holds).
struct ReferenceCopy {
  PreparedMesh mesh;
  NetworkRig rig;
  Eigen::Matrix3f reading = Eigen::Matrix3f::Identity();
};

/// A batch of references, each as its copies (reference_copies, then its readings): what
/// posing a source needs of them, made once for every source copy.
struct RiggedReferences {
  std::vector<std::vector<ReferenceCopy>> copies;
};

/// The copies of each group rigged in one batch (facing detection as `detect_facing`).
RiggedReferences rigged_copies(PoseNetworks& networks, std::vector<std::vector<PreparedMesh>> groups, bool detect_facing) {
  std::vector<PreparedMesh*> members;
  for (std::vector<PreparedMesh>& copies : groups) {
    for (PreparedMesh& copy : copies) members.push_back(&copy);
  }
  std::vector<NetworkRig> rigs = rig_facing_forward(networks, members, detect_facing);
  RiggedReferences out;
  out.copies.resize(groups.size());
  std::size_t member = 0;
  for (std::size_t r = 0; r < groups.size(); ++r) {
    for (PreparedMesh& copy : groups[r]) out.copies[r].push_back({std::move(copy), std::move(rigs[member++])});
  }
  return out;
}

/// references[first…] prepared, copied and rigged in one batch, as many as `batch` of equal
/// network vertex counts.
RiggedReferences rig_references(PoseNetworks& networks, const NetworkConfig& config, const std::vector<const Mesh*>& references, std::size_t first,
                                const FrameOptions& frame, const std::vector<std::string>& names, int batch, const PoseFitOptions& fit,
                                bool file_skeletons) {
  std::vector<std::vector<PreparedMesh>> meshes;
  for (std::size_t i = first; i < references.size() && meshes.size() < static_cast<std::size_t>(std::max(batch, 1)); ++i) {
    PreparedMesh r = prepare_mesh(*references[i], frame, config, names[i], file_skeletons);
    if (!meshes.empty() && r.network.vertex_count() != meshes.front().front().network.vertex_count()) break;  // a batch needs one size
    meshes.push_back(reference_copies(std::move(r), fit, body_plan(config.skeleton)));
  }
  return rigged_copies(networks, std::move(meshes), frame.detect_facing);
}

/// The readings of references[which…] (readings.h): each one's copy as read, turned to face
/// the networks and turned round, rigged in one batch.
RiggedReferences reference_readings(PoseNetworks& networks, const NetworkConfig& config, const RiggedReferences& references,
                                    const std::vector<std::size_t>& which) {
  std::vector<std::vector<PreparedMesh>> turned;
  std::vector<std::vector<Eigen::Matrix3f>> turns;
  for (const std::size_t r : which) {
    const ReferenceCopy& as_read = references.copies[r].front();
    // A skeleton's rig turns with its mesh: no other reading of it says anything new.
    turns.push_back(as_read.mesh.skeleton_rig ? std::vector<Eigen::Matrix3f>{} : reading_turns(as_read.rig, config.skeleton));
    turned.emplace_back();
    for (const Eigen::Matrix3f& turn : turns.back()) {
      turned.back().push_back(as_read.mesh);
      rotate(turned.back().back(), turn);
    }
  }
  RiggedReferences out = rigged_copies(networks, std::move(turned), /*detect_facing=*/false);
  for (std::size_t r = 0; r < out.copies.size(); ++r) {
    for (std::size_t c = 0; c < out.copies[r].size(); ++c) out.copies[r][c].reading = turns[r][c];
  }
  return out;
}

/// Whether a fit explains the reference so well that no other reading is tried.
bool settled(const FramePose& frame, const PoseFitOptions& fit) { return frame.reading_distance < fit.settled_distance; }

/// A person's other readings start from bone alignment rather than the transfer network
/// (aligned_like): the fit decides between them, and the network runs again only for a
/// chosen reading whose fit explains nothing. An animal's rolled copies all go through it.
/// `first_by_network`: whether each reference's first copy goes through it (the source as
/// read does).
/// `with_reference_rig`: also the reference's rig at every vertex (FramePose::reference_rig),
/// which a single transfer reports and a sequence's frames do not need.
std::vector<FramePose> pose_rigged(PoseNetworks& networks, const PreparedSource::State& s, const RiggedReferences& references,
                                   int residual_smoothing, const PoseFitOptions& fit, bool first_by_network = true, bool with_reference_rig = true) {
  const BodyPlan plan = body_plan(s.config.skeleton);
  const auto by_network = [&](std::size_t copy) { return plan != BodyPlan::biped || (first_by_network && copy == 0); };
  const auto predict = [&](const std::vector<const ReferenceCopy*>& copies) {
    std::vector<const NetworkInput*> inputs;
    std::vector<NetworkRig> rigs;
    for (const ReferenceCopy* copy : copies) inputs.push_back(&copy->mesh.network.input), rigs.push_back(copy->rig);
    return copies.empty() ? std::vector<Vertices>{} : networks.transfer(s.network.input, s.network_rig, inputs, rigs);  // network frame
  };
  std::vector<const ReferenceCopy*> through_network;
  for (const std::vector<ReferenceCopy>& copies : references.copies) {
    for (std::size_t c = 0; c < copies.size(); ++c) {
      if (by_network(c)) through_network.push_back(&copies[c]);
    }
  }
  const std::vector<Vertices> predicted = predict(through_network);
  std::vector<FramePose> frames;
  std::size_t member = 0;
  for (const std::vector<ReferenceCopy>& copies : references.copies) {
    if (copies.empty()) {  // no reading to try (readings.h): one no fit prefers
      frames.emplace_back();
      continue;
    }
    std::size_t chosen = 0;
    FramePose frame;
    for (std::size_t c = 0; c < copies.size(); ++c) {
      FramePose candidate = by_network(c) ? posed_like(s, copies[c].mesh, copies[c].rig, predicted[member++], residual_smoothing, fit)
                                          : aligned_like(s, copies[c].mesh, copies[c].rig, fit);
      if (c == 0 || clearly_nearer(candidate, frame, plan, fit)) chosen = c, frame = std::move(candidate);
    }
    if (!by_network(chosen) && !std::isfinite(frame.fit_distance)) {
      // A reading chosen whose fit explains nothing: the network's result for it stands.
      frame = posed_like(s, copies[chosen].mesh, copies[chosen].rig, predict({&copies[chosen]}).front(), residual_smoothing, fit);
    }
    const PreparedMesh& r = copies[chosen].mesh;
    const NetworkRig& rig = copies[chosen].rig;
    // Each was rotated for the networks (turned round, rolled); the result is posed the way
    // the reference is, in the source's frame.
    const Eigen::Matrix3f relative = s.rotation * r.rotation.transpose();
    if (!relative.isIdentity()) rotate(frame, relative, s.network.centre);
    if (with_reference_rig) {
      Rig full;
      if (r.skeleton_rig) {
        full = *r.skeleton_rig;
      } else {
        const SubsetInterpolator interpolator(r.welded.mesh, r.network.simplified.kept_vertices);
        full = full_resolution_rig(s.config, r.welded.mesh, r.network, rig, interpolator);
      }
      frame.reference_rig = from_canonical(r.frame, unweld(full, r.welded.original_to_welded));
    }
    frame.reference_frame = r.frame;
    frame.reference_turned = r.turned;
    frame.reference_by_skeleton = r.skeleton_rig.has_value();
    frame.reference_reading = copies[chosen].reading;
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace

std::vector<FramePose> pose_frames(PoseNetworks& networks, const PreparedSource& source, const std::vector<const Mesh*>& references,
                                   const std::vector<std::string>& names, int batch, const PoseTransferOptions& options) {
  const PreparedSource::State& s = source.state();
  const PoseFitOptions& fit = options.fit;
  const int residual_smoothing = options.residual_smoothing;
  std::vector<FramePose> frames;
  while (frames.size() < references.size()) {
    const RiggedReferences rigged =
        rig_references(networks, s.config, references, frames.size(), options.reference_frame, names, batch, fit, options.file_skeletons);
    std::vector<FramePose> posed = pose_rigged(networks, s, rigged, residual_smoothing, fit, true, false);
    // Frames no fit explains well are read turned too, in one batch (readings.h).
    std::vector<std::size_t> unsettled;
    for (std::size_t r = 0; r < posed.size() && reads_turns(fit, s.config); ++r) {
      if (!settled(posed[r], fit)) unsettled.push_back(r);
    }
    if (!unsettled.empty()) {
      const std::vector<FramePose> turned =
          pose_rigged(networks, s, reference_readings(networks, s.config, rigged, unsettled), residual_smoothing, fit, false, false);
      for (std::size_t u = 0; u < unsettled.size(); ++u) {
        if (clearly_nearer(turned[u], posed[unsettled[u]], BodyPlan::biped, fit)) posed[unsettled[u]] = turned[u];
      }
    }
    for (FramePose& frame : posed) frames.push_back(std::move(frame));
  }
  return frames;
}

PoseTransferResult transfer_pose(PoseNetworks& networks, const Mesh& source, const Mesh& reference, const PoseTransferOptions& options) {
  std::vector<Eigen::Matrix3f> rolls{Eigen::Matrix3f::Identity()};
  if (options.fit.iterations > 0 && options.fit.also_rolled) {
    for (const Eigen::Matrix3f& roll : upright_rolls(body_plan(networks.config().skeleton))) rolls.push_back(roll);
  }
  RiggedReferences rigged =
      rig_references(networks, networks.config(), {&reference}, 0, options.reference_frame, {options.reference_name}, 1, options.fit, options.file_skeletons);
  // The source as read, then rolled each way (lying.h) or, a person, turned to face the
  // networks (readings.h): the copy whose pose fits clearly best.
  std::optional<PreparedSource> prepared;
  FramePose frame;
  const BodyPlan plan = body_plan(networks.config().skeleton);
  const auto keep_nearer = [&](FramePose posed) {
    if (!clearly_nearer(posed, frame, plan, options.fit)) return false;
    frame = std::move(posed);
    return true;
  };
  const auto try_copy = [&](PreparedSource copy, bool as_read) {
    FramePose posed = std::move(pose_rigged(networks, copy.state(), rigged, options.residual_smoothing, options.fit, as_read).front());
    if (!prepared) frame = std::move(posed), prepared.emplace(std::move(copy));
    else if (keep_nearer(std::move(posed))) prepared.emplace(std::move(copy));
  };
  for (const Eigen::Matrix3f& roll : rolls) {
    try_copy(PreparedSource(networks, source, options.source_frame, options.source_name, options.weight_diffusion, roll, options.file_skeletons), true);
  }
  if (reads_turns(options.fit, networks.config()) && !settled(frame, options.fit)) {
    // No fit explains the reference well: the reference's readings for the source as read,
    // then, unless the source faces the front, its readings against every reading of the
    // reference.
    RiggedReferences turned = reference_readings(networks, networks.config(), rigged, {0});
    keep_nearer(std::move(pose_rigged(networks, prepared->state(), turned, options.residual_smoothing, options.fit, false).front()));
    // A source its rig reads facing the front stays as read (faces_the_front), as does one
    // its file's skeleton rigs.
    if (!prepared->by_skeleton() && !faces_the_front(prepared->state().network_rig, networks.config().skeleton)) {
      for (ReferenceCopy& copy : turned.copies.front()) rigged.copies.front().push_back(std::move(copy));
      std::vector<PreparedSource> readings =
          prepared->readings(networks, reading_turns(prepared->state().network_rig, networks.config().skeleton), options.weight_diffusion);
      for (PreparedSource& copy : readings) try_copy(std::move(copy), false);
    }
    prepared->complete_rig();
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
  result.source_by_skeleton = prepared->by_skeleton();
  result.reference_by_skeleton = frame.reference_by_skeleton;
  result.fit_distance = frame.fit_distance;
  result.source_reading = prepared->state().reading;
  result.reference_reading = frame.reference_reading;
  result.reading_distance = frame.reading_distance;
  return result;
}

std::string describe_reading(const PoseTransferResult& result, const PoseFitOptions& fit) {
  if (fit.iterations == 0) return {};
  const auto read = [](const Eigen::Matrix3f& turn, bool by_skeleton) { return by_skeleton ? std::string("rigged by its own skeleton") : describe_turn(turn); };
  const std::string readings =
      fmt::format("source {}, reference {}", read(result.source_reading, result.source_by_skeleton), read(result.reference_reading, result.reference_by_skeleton));
  if (std::isfinite(result.fit_distance)) {
    return fmt::format("reading: {}; the posed source lies {:.1f} cm from the reference, part by part", readings, 100.0 * result.fit_distance);
  }
  const std::string nearest = std::isfinite(result.reading_distance) ? fmt::format(" (the nearest, {:.1f} cm: {})", 100.0 * result.reading_distance, readings) : "";
  return fmt::format("note: no reading's pose fit came within {:g} cm of the reference{}, so the result is the networks' alone: look at it before using it",
                     100.0 * fit.accept_distance, nearest);
}

nlohmann::json reading_json(const PoseTransferResult& result, const PoseFitOptions& fit) {
  const auto metres = [](double distance) { return std::isfinite(distance) ? nlohmann::json(distance) : nlohmann::json(nullptr); };
  const auto mesh = [](const Eigen::Matrix3f& turn, bool by_skeleton) { return nlohmann::json{{"read", describe_turn(turn)}, {"by_skeleton", by_skeleton}}; };
  return {{"reading", describe_reading(result, fit)},
          {"explained", std::isfinite(result.fit_distance)},
          {"fit_distance_m", metres(result.fit_distance)},
          {"reading_distance_m", metres(result.reading_distance)},
          {"source", mesh(result.source_reading, result.source_by_skeleton)},
          {"reference", mesh(result.reference_reading, result.reference_by_skeleton)}};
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
