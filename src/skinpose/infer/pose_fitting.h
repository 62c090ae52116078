#pragma once
/// \file pose_fitting.h
/// Test-time pose fitting (issue 11 §4): after the networks, the source's joint transforms
/// are refined so that the source, skinned by its own weights, lies on the reference part by
/// part. Gauss-Newton over one rotation per joint (a world-frame increment that turns the
/// joint's subtree about the joint) and the root's translation, with analytic Jacobians of
/// LBS (Eigen, no autograd), minimising
///   - a symmetric, robust (Geman-McClure) point-to-point distance between each source part
///     and the reference's same part (parts: each vertex's dominant joint), with the
///     reference scaled to the source's skeleton size;
///   - bone directions against the reference's predicted joints;
///   - a prior that keeps every joint's turn near the start.

#include <vector>

#include "skinpose/rig/lbs.h"
#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/rig.h"

namespace skinpose {

struct PoseFitOptions {
  int iterations = 0;           ///< Gauss-Newton steps; 0: off
  float robust_scale = 0.05f;   ///< meters: the Geman-McClure scale of the surface term
  /// The first half of the steps use a scale this many times wider, so that parts far from
  /// their counterpart (a leg folded forward against a straight one) still pull before the
  /// fine scale settles the fit. 3 (15 cm) against 1, `eval`, shipped model: native test
  /// 2002 v 56.78 → 54.42, generated test 11.13 → 10.00, the quadruped's native test
  /// 49.56 → 39.61, real characters 0.227 → 0.203 (docs/inference.md, "A wide start").
  float wide_scale = 3.0f;
  float bone_weight = 0.2f;     ///< per bone, against the surface term's mean per point
  float prior_weight = 0.005f;   ///< per joint, on the turn (radians) away from the start
  float damping = 1e-3f;        ///< Levenberg-Marquardt, relative to the system's diagonal
  /// meters: transfer uses the fit only where it explains the reference this well (mean
  /// part-wise distance, both ways): the source's own body in the reference's pose, or one
  /// close to it. Elsewhere (a rig too unsure for the parts to match) the networks' result
  /// stands. 10 cm, as far as a fit may be after two steps and go on: with two starts, on
  /// 60 + 60 tuning pairs it ties 5 cm in mean PMD natively and beats it on generated pairs
  /// and in torn edges, and folded bodies (a squat, a bend), whose unsure parts keep even a
  /// good fit 5–10 cm away, keep the fit (docs/inference.md, "The gate, again").
  float accept_distance = 0.10f;
  /// meters: after two steps a fit still this far from the reference stops (it would not be
  /// accepted), so trying costs little where it cannot help.
  float abandon_distance = 0.10f;
  /// Also fit from the source as it stands (no joint turned), and keep whichever start ends
  /// nearer the reference: the networks' start can lead the fit to a wrong local minimum
  /// where the reference is close to the source's own pose (frames of one animation, a
  /// character posed like itself). docs/inference.md, "Two starts for the fit".
  bool also_from_rest = true;
  /// For a four-legged model, also rig the source and the reference rolled a quarter turn each
  /// way about their length, pose the source like each copy, and keep the copies whose fit
  /// ends clearly nearest (lying.h): a body lying on its side is rigged best shown standing.
  bool also_rolled = true;
  /// For a person, also rig the source and the reference turned about the vertical until
  /// their rigs' left–right axes lie along X, facing the front and turned round, and keep the
  /// readings whose fit ends clearly nearest (readings.h): a body facing sideways or away is
  /// rigged best shown facing the networks' front.
  bool also_turned = true;
  /// Another reading is kept where its fit ends below this share of the kept one's distance
  /// (accepted or not: a reading whose fit explains nothing still ranks by how near it came).
  float reading_margin = 0.9f;
  /// meters: and only where its fit ends nearer than this. Where nothing explains the
  /// reference, a reading whose fit just passes the gate can be a wrong pose that tears the
  /// skin, where the networks' result of the mesh as read stood (the resolution sweep's
  /// 53k-vertex pair 2: PMD 187 → 397); at 8 cm it stays.
  float reading_accept = 0.08f;
  /// meters: a fit of the meshes as read that ends nearer than this explains the reference
  /// well, and no other reading is tried (they cost a rig and a fit each).
  float settled_distance = 0.04f;

  PoseFitOptions& with_iterations(int steps) {
    iterations = steps;
    return *this;
  }
};

/// The source (at the network's resolution, rest pose) and the reference, both rigged.
struct PoseFitProblem {
  Vertices source;                 ///< [V,3] rest
  JointIndices source_joints;      ///< [V,K] influences
  JointWeights source_weights;     ///< [V,K]
  JointPositions source_rest;      ///< [J,3] rest joints
  std::vector<int> parents;        ///< [J], parents first
  Vertices reference;              ///< [W,3]
  std::vector<int> reference_parts;  ///< [W] each vertex's dominant joint
  JointPositions reference_joints;   ///< [J,3] predicted, in the reference's frame
};

/// `transforms` [J] made articulated: each joint keeps its rotation, and sits where its
/// parent's transform carries it (the root stays), so bones keep their rest lengths. The
/// fit's parametrisation moves only articulated bodies.
Transforms articulated(const Transforms& transforms, const JointPositions& rest, const std::vector<int>& parents);

struct PoseFit {
  Transforms transforms;     ///< [J] source rest → posed
  double mean_distance = 0;  ///< meters: part-wise nearest distance at the end, mean of both ways
};

/// The refined transforms from `start` [J] made articulated (with zero iterations: `start`
/// as it is, and its distance).
PoseFit fit_pose(const PoseFitProblem& problem, const Transforms& start, const PoseFitOptions& options);

/// fit_pose from `start` and, where options.also_from_rest, from the source as it stands
/// (every transform the identity): the fit that ends nearer the reference.
PoseFit fit_pose_best_start(const PoseFitProblem& problem, const Transforms& start, const PoseFitOptions& options);

/// The fit's energy at `transforms` (for tests and progress): surface + bones + prior, with
/// the prior measured from `start`.
double pose_fit_energy(const PoseFitProblem& problem, const Transforms& start, const Transforms& transforms, const PoseFitOptions& options);

/// The Jacobian of the skinned source [3V, 3J+3] with respect to the increments (one
/// world-frame rotation vector per joint, then the root translation) at `transforms`.
Eigen::MatrixXd skinned_jacobian(const PoseFitProblem& problem, const Transforms& transforms);

/// `transforms` after applying the increments `step` [3J+3] (the parametrisation the
/// Jacobian is of).
Transforms apply_increments(const PoseFitProblem& problem, const Transforms& transforms, const Eigen::VectorXd& step);

}  // namespace skinpose
