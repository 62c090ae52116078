#pragma once
/// \file pose_transfer.h
/// The main job: the source mesh in the reference's pose, keeping the source's vertices,
/// faces and scale. Both meshes are rigged; the transfer network poses the source at network
/// resolution; the result reaches every source vertex as LBS with per-joint rigid transforms
/// fitted to the network's output (weighted Kabsch, skinning_fit.h) plus the network's
/// residual over that LBS, carried by SubsetInterpolator. Where every vertex was kept (a mesh
/// at the network resolution) and the residual is not smoothed, the result is the network's
/// output exactly. Small separate parts (components under 2 % of the area: eyes, buttons,
/// armour plates) then move rigidly, by the rigid motion that fits their posed vertices
/// best, so none bends or tears. Each mesh is put in the networks' frame first (user_frame.h: axes, units
/// from its area, centre; seams welded) and the result goes back to the source's; its
/// bounding-box centre is the source's, as the networks work on centred meshes.
///
/// For many references (a sequence) the source is prepared and rigged once
/// (`PreparedSource`) and the references go through the networks in batches (`pose_frames`).

#include <limits>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "skinpose/rig/lbs.h"
#include "skinpose/infer/pose_fitting.h"
#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/forward/pose_networks.h"

namespace skinpose {

/// Sweeps of Laplacian smoothing (λ = ½ over the network mesh's 1-rings) applied to the
/// network's residual over LBS before it is carried to every vertex: the residual holds
/// smooth corrections (pose-dependent bulges), and what varies from vertex to vertex in it
/// is the network's noise. 0 keeps the network's output exactly at the kept vertices.
inline constexpr int kDefaultResidualSmoothing = 10;
/// λ of the implicit diffusion (mesh/weight_diffusion.h) applied to the source's predicted
/// weights before they skin it (the networks themselves see the raw prediction). Chosen on
/// tuning pairs of both protocols (docs/inference.md).
inline constexpr float kDefaultWeightDiffusion = 10.0f;
/// Gauss-Newton steps of test-time pose fitting (pose_fitting.h) by default; 0: off. Its
/// result is used where it explains the reference (PoseFitOptions::accept_distance).
inline constexpr int kDefaultFitIterations = 10;

struct PoseTransferOptions {
  FrameOptions source_frame, reference_frame;
  std::string source_name = "source", reference_name = "reference";  ///< prefix errors (file names)
  int residual_smoothing = kDefaultResidualSmoothing;
  float weight_diffusion = kDefaultWeightDiffusion;
  /// Test-time pose fitting after the networks (iterations 0: off). When on, the result is
  /// the source's articulated LBS under the fitted transforms, without the network's residual.
  PoseFitOptions fit = PoseFitOptions{}.with_iterations(kDefaultFitIterations);
  /// Mend where skinning tore the result (mesh/tear_repair.h).
  bool repair_tears = true;
  /// Rig a mesh whose file's skeleton names a person's limbs by that skeleton, not the
  /// rigging network (skeleton_rig.h); such a mesh is read only as it is.
  bool file_skeletons = true;
};

struct PoseTransferResult {
  Mesh posed;              ///< the source's topology in the reference's pose
  Rig source_rig;          ///< predicted, at every source vertex, in the source's file frame
  Rig reference_rig;       ///< predicted, at every reference vertex, in the reference's
  Transforms transforms;   ///< [J] source → posed, in the source's file frame (the rig's pose)
  CanonicalFrame source_frame, reference_frame;  ///< how each file was read (for pictures)
  bool source_turned = false, reference_turned = false;  ///< turned round to face the networks (facing.h)
  bool source_by_skeleton = false, reference_by_skeleton = false;  ///< rigged by the file's own skeleton (skeleton_rig.h)
  /// meters: the mean part-wise distance to the reference of the fit that posed the result;
  /// infinite where the networks' result stands (the fit off, or none explained the
  /// reference within PoseFitOptions::accept_distance: a result to look at before using).
  double fit_distance = std::numeric_limits<double>::infinity();
  /// The turns each mesh was read in, about the networks' axes (identity: as read; readings.h,
  /// lying.h): which reading explained the reference best.
  Eigen::Matrix3f source_reading = Eigen::Matrix3f::Identity(), reference_reading = Eigen::Matrix3f::Identity();
  /// meters: where the chosen reading's fit ended, accepted or not (infinite with the fit off).
  double reading_distance = std::numeric_limits<double>::infinity();
};

/// The one line a transfer says of how it read the meshes, for the CLI, the server and
/// Python alike: which reading won and how near its fit came ("reading: source as read,
/// reference turned -97°; …"), or that no fit explained the reference ("note: …"); empty
/// with the fit off.
std::string describe_reading(const PoseTransferResult& result, const PoseFitOptions& fit);

/// The same as JSON (`transfer --report`): {"reading": that line, "explained": whether a fit
/// explained the reference, "fit_distance_m" and "reading_distance_m" (null where infinite),
/// "source" and "reference": {"read": "as read" | "turned …°" …, "by_skeleton": bool}}.
nlohmann::json reading_json(const PoseTransferResult& result, const PoseFitOptions& fit);

/// With the fit on (and PoseFitOptions::also_rolled), a source that may lie is also rigged
/// turned to stand each way, and (PoseFitOptions::also_turned) a person turned to face the
/// networks' front and turned round (readings.h); the copy whose fit explains the reference
/// clearly best is kept, as for the reference.
PoseTransferResult transfer_pose(PoseNetworks& networks, const Mesh& source, const Mesh& reference, const PoseTransferOptions& options = {});

/// The source's rig as a skin bound in the result's pose (joint frames A_j · translate(s_j)):
/// what a GLB of the posed source carries.
Skin posed_skin(const PoseTransferResult& result);

/// The source made ready once: frame, welded mesh, network mesh, rigs, interpolator.
class PreparedSource {
 public:
  /// `weight_diffusion`: λ for the weights that skin the source (kDefaultWeightDiffusion).
  /// `roll`: turns the source for the networks before it is rigged (lying.h).
  /// `file_skeleton`: rig it by its file's skeleton where that names a person (skeleton_rig.h).
  PreparedSource(PoseNetworks& networks, const Mesh& source_file, const FrameOptions& frame, const std::string& name, float weight_diffusion,
                 const Eigen::Matrix3f& roll = Eigen::Matrix3f::Identity(), bool file_skeleton = false);
  ~PreparedSource();
  PreparedSource(PreparedSource&&) noexcept;

  /// The source also read turned by each of `turns` (readings.h), rigged in one batch: its
  /// preparation (weld, network mesh, interpolator) is shared, not made again. They pose at
  /// the network's resolution; the one kept is completed (complete_rig) before it assembles.
  std::vector<PreparedSource> readings(PoseNetworks& networks, const std::vector<Eigen::Matrix3f>& turns, float weight_diffusion) const;
  /// Its rig at every vertex, where a reading has none yet (file_rig and assemble need it).
  void complete_rig();

  /// The predicted rig at every vertex of the file, in the file's frame.
  Rig file_rig() const;
  const CanonicalFrame& frame() const;
  /// Whether the source was turned round to face the networks (facing.h).
  bool turned() const;
  /// Whether it is rigged by its file's skeleton (skeleton_rig.h), which no reading changes.
  bool by_skeleton() const;
  /// The predicted joints in the canonical frame (meters), where FramePose transforms act.
  JointPositions canonical_joints() const;
  /// Canonical-frame transforms → the file's frame.
  Transforms file_transforms(const Transforms& canonical) const;
  /// The posed file mesh from canonical transforms and the residual at the kept vertices;
  /// with `repair_tears`, mended where skinning tore it (mesh/tear_repair.h), and then where
  /// `unmended` is given, the same vertices before the mend go there.
  Mesh assemble(const Transforms& canonical_transforms, const Vertices& kept_residual, bool repair_tears, Vertices* unmended = nullptr) const;

  struct State;
  const State& state() const { return *state_; }

 private:
  PreparedSource();
  /// Its kept and full-resolution skinning rigs from its network rig.
  static void skin_from_network_rig(State& state, float weight_diffusion);

  std::unique_ptr<State> state_;
};

/// One reference's pose of the source, before it is assembled (all in the source's
/// canonical frame): what sequences smooth over time.
struct FramePose {
  Transforms transforms;  ///< [J] fitted to the network's output
  Vertices kept_residual; ///< [V',3] network output − LBS at the kept vertices
  Rig reference_rig;      ///< in the reference's file frame; a single transfer's only (pose_frames leaves it empty)
  CanonicalFrame reference_frame;
  bool reference_turned = false;  ///< turned round to face the networks (facing.h)
  bool reference_by_skeleton = false;  ///< rigged by its file's skeleton (skeleton_rig.h)
  /// meters: the mean part-wise distance of the fit that posed it; infinite where the
  /// networks' result stands (no fit, or none explained the reference).
  double fit_distance = std::numeric_limits<double>::infinity();
  /// meters: where the fit ended, accepted or not (infinite with the fit off): what the
  /// readings of a person are chosen by (readings.h).
  double reading_distance = std::numeric_limits<double>::infinity();
  /// The roll or turn the reference's chosen copy was read in (identity: as read).
  Eigen::Matrix3f reference_reading = Eigen::Matrix3f::Identity();
};

/// The references through the networks; those with equal network vertex counts are run
/// `batch` at a time. Of `options`, the reference's frame, the residual's smoothing, the fit
/// and file_skeletons apply (the source's are its own).
std::vector<FramePose> pose_frames(PoseNetworks& networks, const PreparedSource& source, const std::vector<const Mesh*>& references,
                                   const std::vector<std::string>& names, int batch, const PoseTransferOptions& options);

}  // namespace skinpose
