#include "skinpose/infer/sequence_transfer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/infer/pose_fitting.h"
#include "skinpose/util/error.h"
#include "skinpose/util/progress_bar.h"

namespace skinpose {

namespace {

/// The source's joints posed by each frame's transforms [T][J,3].
std::vector<JointPositions> posed_joints_per_frame(const std::vector<FramePose>& frames, const JointPositions& rest) {
  std::vector<JointPositions> out;
  for (const FramePose& f : frames) out.push_back(posed_joints(rest, f.transforms));
  return out;
}

std::vector<double> gaussian_window(double sigma) {
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> w(static_cast<std::size_t>(2 * radius + 1));
  for (int d = -radius; d <= radius; ++d) w[static_cast<std::size_t>(d + radius)] = std::exp(-0.5 * d * d / (sigma * sigma));
  return w;
}

/// Smooths transforms (rotations and posed joint positions) and residuals over frames. With
/// `parents`, a frame whose joints were joined (a fitted pose: bones keep their lengths) stays
/// joined: its joints then sit where their smoothed parents carry them, as a rig plays it.
std::vector<FramePose> smoothed(const std::vector<FramePose>& frames, const JointPositions& rest, const std::vector<int>* parents, double sigma) {
  if (sigma <= 0 || frames.size() < 2) return frames;
  const std::vector<double> window = gaussian_window(sigma);
  const int radius = static_cast<int>(window.size() / 2);
  const auto count = static_cast<int>(frames.size());
  const std::vector<JointPositions> positions = posed_joints_per_frame(frames, rest);
  std::vector<FramePose> out = frames;
  for (int t = 0; t < count; ++t) {
    double total = 0;
    Vertices residual = Vertices::Zero(frames[static_cast<std::size_t>(t)].kept_residual.rows(), 3);
    std::vector<Eigen::Vector4d> rotation(static_cast<std::size_t>(rest.rows()), Eigen::Vector4d::Zero());
    std::vector<Eigen::Vector3d> position(static_cast<std::size_t>(rest.rows()), Eigen::Vector3d::Zero());
    for (int d = -radius; d <= radius; ++d) {
      const int u = t + d;
      if (u < 0 || u >= count) continue;
      const double w = window[static_cast<std::size_t>(d + radius)];
      total += w;
      residual += static_cast<float>(w) * frames[static_cast<std::size_t>(u)].kept_residual;
      for (Eigen::Index j = 0; j < rest.rows(); ++j) {
        const Eigen::Matrix3f r = frames[static_cast<std::size_t>(u)].transforms[static_cast<std::size_t>(j)].topLeftCorner<3, 3>();
        Eigen::Vector4d q = Eigen::Quaterniond(r.cast<double>()).coeffs();
        const Eigen::Matrix3f centre = frames[static_cast<std::size_t>(t)].transforms[static_cast<std::size_t>(j)].topLeftCorner<3, 3>();
        if (q.dot(Eigen::Quaterniond(centre.cast<double>()).coeffs()) < 0) q = -q;  // q and −q are one rotation
        rotation[static_cast<std::size_t>(j)] += w * q;
        position[static_cast<std::size_t>(j)] += w * positions[static_cast<std::size_t>(u)].row(j).transpose().cast<double>();
      }
    }
    FramePose& f = out[static_cast<std::size_t>(t)];
    f.kept_residual = residual / static_cast<float>(total);
    for (Eigen::Index j = 0; j < rest.rows(); ++j) {
      Eigen::Quaterniond q;
      q.coeffs() = rotation[static_cast<std::size_t>(j)].normalized();
      const Eigen::Matrix3f r = q.toRotationMatrix().cast<float>();
      const Eigen::Vector3f p = (position[static_cast<std::size_t>(j)] / total).cast<float>();
      Eigen::Matrix4f& a = f.transforms[static_cast<std::size_t>(j)];
      a.topLeftCorner<3, 3>() = r;
      a.topRightCorner<3, 1>() = p - r * rest.row(j).transpose();
    }
    constexpr float kJoined = 1e-4f;  // meters: float error of an articulated pose
    if (parents != nullptr && joint_gap(frames[static_cast<std::size_t>(t)].transforms, rest, *parents) < kJoined) {
      f.transforms = articulated(f.transforms, rest, *parents);
    }
  }
  return out;
}

/// Each frame mended where skinning tore it (mesh/tear_repair.h), the mend itself smoothed over
/// frames like the pose: a patch that a frame's stretch crosses into would otherwise jump in
/// and out from one frame to the next.
std::vector<Mesh> assembled(const PreparedSource& prepared, const std::vector<FramePose>& frames, bool repair_tears, double sigma) {
  std::vector<Mesh> out;
  const bool smooth_mend = repair_tears && sigma > 0;
  std::vector<Vertices> mend;  // [frames] with smooth_mend: the mend, mended − unmended
  for (const FramePose& f : frames) {
    Vertices unmended;
    out.push_back(prepared.assemble(f.transforms, f.kept_residual, repair_tears, smooth_mend ? &unmended : nullptr));
    if (!smooth_mend) continue;
    mend.push_back(out.back().vertices - unmended);
    out.back().vertices = std::move(unmended);
  }
  if (!smooth_mend) return out;
  const std::vector<double> window = gaussian_window(sigma);
  const int radius = static_cast<int>(window.size() / 2);
  const auto count = static_cast<int>(frames.size());
  for (int t = 0; t < count; ++t) {
    double total = 0;
    Vertices sum = Vertices::Zero(mend.front().rows(), 3);
    for (int u = std::max(0, t - radius); u <= std::min(count - 1, t + radius); ++u) {
      const double w = window[static_cast<std::size_t>(u - t + radius)];
      total += w;
      sum += static_cast<float>(w) * mend[static_cast<std::size_t>(u)];
    }
    out[static_cast<std::size_t>(t)].vertices += sum / static_cast<float>(total);
  }
  return out;
}

}  // namespace

double joint_jitter_mm(const std::vector<JointPositions>& joints) {
  if (joints.size() < 3) return 0.0;
  double sum = 0;
  long long terms = 0;
  for (std::size_t t = 1; t + 1 < joints.size(); ++t) {
    const JointPositions acceleration = joints[t + 1] - 2 * joints[t] + joints[t - 1];
    sum += acceleration.rowwise().norm().cast<double>().sum();
    terms += acceleration.rows();
  }
  return 1000.0 * sum / static_cast<double>(terms);
}

SequenceResult transfer_sequence(PoseNetworks& networks, const Mesh& source, const std::vector<Mesh>& references,
                                 const std::vector<std::string>& names, const SequenceOptions& options) {
  if (references.empty()) throw InvalidInputError("transfer: the reference sequence has no frames");
  if (names.size() != references.size()) throw InvalidInputError("transfer: one name per reference frame");
  const auto start = std::chrono::steady_clock::now();
  const PoseTransferOptions& transfer = options.transfer;
  const PreparedSource prepared(networks, source, transfer.source_frame, transfer.source_name, transfer.weight_diffusion, Eigen::Matrix3f::Identity(),
                                transfer.file_skeletons);
  const JointPositions rest = prepared.canonical_joints();  // meters

  std::vector<FramePose> frames;
  ProgressBar progress("frames", static_cast<long long>(references.size()), options.show_progress ? stderr : nullptr);
  const std::size_t chunk = static_cast<std::size_t>(std::max(options.batch, 1));
  for (std::size_t first = 0; first < references.size(); first += chunk) {
    std::vector<const Mesh*> group;
    std::vector<std::string> group_names;
    for (std::size_t i = first; i < std::min(references.size(), first + chunk); ++i) group.push_back(&references[i]), group_names.push_back(names[i]);
    for (FramePose& f : pose_frames(networks, prepared, group, group_names, options.batch, transfer)) {
      frames.push_back(std::move(f));
    }
    progress.update(static_cast<long long>(frames.size()));
  }
  SequenceResult result;
  result.source_rig = prepared.file_rig();
  const std::vector<FramePose> smooth =
      smoothed(frames, rest, options.keep_joints_joined ? &result.source_rig.joint_parents : nullptr, options.smoothing_frames);

  result.raw_jitter_mm = joint_jitter_mm(posed_joints_per_frame(frames, rest));
  result.jitter_mm = joint_jitter_mm(posed_joints_per_frame(smooth, rest));
  result.frames = assembled(prepared, smooth, transfer.repair_tears, options.smoothing_frames);
  for (const FramePose& f : smooth) result.transforms.push_back(prepared.file_transforms(f.transforms));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.finish(fmt::format("jitter {:.2f} mm/frame² ({:.2f} before smoothing)", result.jitter_mm, result.raw_jitter_mm));
  return result;
}

}  // namespace skinpose
