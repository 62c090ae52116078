#include "skinpose/infer/pose_fitting.h"

#include <array>
#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "skinpose/body/pose.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/util/error.h"
#include "skinpose/util/random.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// Points on thin tubes around every bone of the standing skeleton, each skinned to the
/// bone's parent joint and, towards the child, partly to the child (two influences).
PoseFitProblem tube_problem() {
  PoseFitProblem problem;
  problem.source_rest = test::standing_skeleton();
  problem.parents = human_skeleton().joint_parents();
  std::vector<Eigen::RowVector3f> points;
  std::vector<std::array<int, 2>> joints;
  std::vector<std::array<float, 2>> weights;
  for (int c = 1; c < human_skeleton().joint_count(); ++c) {
    const int p = problem.parents[static_cast<std::size_t>(c)];
    const Eigen::Vector3f a = problem.source_rest.row(p), b = problem.source_rest.row(c);
    const Eigen::Vector3f axis = (b - a).normalized();
    const Eigen::Vector3f side = axis.unitOrthogonal(), other = axis.cross(side);
    for (const float t : {0.15f, 0.4f, 0.65f, 0.9f}) {
      for (int k = 0; k < 4; ++k) {
        const float angle = static_cast<float>(k) * 1.5708f;
        points.push_back((a + t * (b - a) + 0.03f * (std::cos(angle) * side + std::sin(angle) * other)).transpose());
        const float to_child = t > 0.8f ? 0.3f : 0.0f;
        joints.push_back({p, c});
        weights.push_back({1.0f - to_child, to_child});
      }
    }
  }
  const auto n = static_cast<Eigen::Index>(points.size());
  problem.source.resize(n, 3);
  problem.source_joints.resize(n, 2);
  problem.source_weights.resize(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    problem.source.row(i) = points[static_cast<std::size_t>(i)];
    problem.source_joints.row(i) << joints[static_cast<std::size_t>(i)][0], joints[static_cast<std::size_t>(i)][1];
    problem.source_weights.row(i) << weights[static_cast<std::size_t>(i)][0], weights[static_cast<std::size_t>(i)][1];
  }
  return problem;
}

Transforms random_pose(const PoseFitProblem& problem, double degrees, std::uint64_t seed) {
  Random random(seed);
  std::vector<Eigen::Matrix3f> rotations(human_skeleton().joint_count(), Eigen::Matrix3f::Identity());
  for (int j = 1; j < human_skeleton().joint_count(); ++j) {
    rotations[static_cast<std::size_t>(j)] =
        rotation_from_euler_degrees({static_cast<float>(random.uniform(-degrees, degrees)), static_cast<float>(random.uniform(-degrees, degrees)),
                                     static_cast<float>(random.uniform(-degrees, degrees))});
  }
  return skinning_transforms(problem.source_rest, problem.parents, rotations);
}

Vertices skinned(const PoseFitProblem& problem, const Transforms& transforms) {
  return skin_vertices(problem.source, problem.source_joints, problem.source_weights, transforms);
}

TEST(PoseFitting, JacobianMatchesFiniteDifferences) {
  const PoseFitProblem problem = tube_problem();
  const Transforms at = random_pose(problem, 30.0, 1);
  const Eigen::MatrixXd jacobian = skinned_jacobian(problem, at);
  ASSERT_EQ(jacobian.rows(), 3 * problem.source.rows());
  ASSERT_EQ(jacobian.cols(), 3 * human_skeleton().joint_count() + 3);
  const double h = 1e-3;
  const Vertices base = skinned(problem, at);
  double worst = 0.0;
  for (Eigen::Index unknown = 0; unknown < jacobian.cols(); ++unknown) {
    Eigen::VectorXd step = Eigen::VectorXd::Zero(jacobian.cols());
    step[unknown] = h;
    const Vertices moved = skinned(problem, apply_increments(problem, at, step));
    for (Eigen::Index v = 0; v < base.rows(); ++v) {
      for (int a = 0; a < 3; ++a) {
        const double numeric = (static_cast<double>(moved(v, a)) - base(v, a)) / h;
        worst = std::max(worst, std::abs(numeric - jacobian(3 * v + a, unknown)));
      }
    }
  }
  EXPECT_LT(worst, 2e-3);  // second-order error of a 1e-3 step on levers of ~1 m, plus float rounding
}

TEST(PoseFitting, RecoversAPerturbedPoseFromTheReferenceSurface) {
  PoseFitProblem problem = tube_problem();
  const Transforms truth = random_pose(problem, 25.0, 2);
  problem.reference = skinned(problem, truth);
  problem.reference_parts.resize(static_cast<std::size_t>(problem.source.rows()));
  for (Eigen::Index v = 0; v < problem.source.rows(); ++v) problem.reference_parts[static_cast<std::size_t>(v)] = problem.source_joints(v, 0);
  problem.reference_joints = posed_joints(problem.source_rest, truth);
  // The networks' guess: every joint off by up to ~8°, the body shifted by 2 cm.
  Random random(3);
  Eigen::VectorXd offset(3 * human_skeleton().joint_count() + 3);
  for (Eigen::Index i = 0; i < offset.size(); ++i) offset[i] = random.uniform(-0.08, 0.08);
  offset.tail<3>() << 0.02, 0.0, -0.02;
  const Transforms start = apply_increments(problem, truth, offset);
  PoseFitOptions options;
  options.iterations = 30;
  options.prior_weight = 0.0f;        // the truth is far from the start here; the prior is tested below
  options.abandon_distance = 1.0f;    // the fit itself is under test, not transfer's early stop
  const PoseFit fit = fit_pose(problem, start, options);
  const Transforms& fitted = fit.transforms;
  // The fit anchors the reference at the posed root, so compare shapes, not places.
  const auto centred = [](const Vertices& v) { return Vertices(v.rowwise() - v.colwise().mean()); };
  const double before = (centred(skinned(problem, start)) - centred(problem.reference)).rowwise().norm().mean();
  const double after = (centred(skinned(problem, fitted)) - centred(problem.reference)).rowwise().norm().mean();
  EXPECT_GT(before, 0.02);
  EXPECT_LT(after, 0.2 * before);
  EXPECT_LT(pose_fit_energy(problem, start, fitted, options), pose_fit_energy(problem, start, start, options));
  EXPECT_LT(fit.mean_distance, 0.3 * before);  // what transfer's acceptance reads
}

TEST(PoseFitting, ZeroIterationsOrAStrongPriorKeepTheStart) {
  PoseFitProblem problem = tube_problem();
  const Transforms truth = random_pose(problem, 25.0, 4);
  problem.reference = skinned(problem, truth);
  problem.reference_parts.assign(static_cast<std::size_t>(problem.source.rows()), 0);
  for (Eigen::Index v = 0; v < problem.source.rows(); ++v) problem.reference_parts[static_cast<std::size_t>(v)] = problem.source_joints(v, 0);
  problem.reference_joints = posed_joints(problem.source_rest, truth);
  const Transforms start = random_pose(problem, 25.0, 5);
  PoseFitOptions options;
  const Transforms untouched = fit_pose(problem, start, options).transforms;
  for (std::size_t j = 0; j < start.size(); ++j) EXPECT_EQ(untouched[j], start[j]);
  options.iterations = 10;
  options.abandon_distance = 1.0f;
  const Transforms free_fit = fit_pose(problem, start, options).transforms;
  options.prior_weight = 1e6f;
  const Transforms held = fit_pose(problem, start, options).transforms;
  // The prior holds the joints' turns (the root's translation stays free).
  const auto turned = [&](const Transforms& t) {
    double most = 0;
    for (std::size_t j = 0; j < t.size(); ++j) {
      const Eigen::Matrix3f relative = t[j].topLeftCorner<3, 3>() * start[j].topLeftCorner<3, 3>().transpose();
      most = std::max(most, static_cast<double>(Eigen::AngleAxisf(relative).angle()));
    }
    return most;
  };
  EXPECT_GT(turned(free_fit), 0.05);
  EXPECT_LT(turned(held), 0.1 * turned(free_fit));
}

TEST(PoseFitting, ABodyPosedLikeItselfIsFoundFromRestWhereTheStartIsLost) {
  PoseFitProblem problem = tube_problem();  // the reference is the source as it stands
  problem.reference = problem.source;
  problem.reference_parts.resize(static_cast<std::size_t>(problem.source.rows()));
  for (Eigen::Index v = 0; v < problem.source.rows(); ++v) problem.reference_parts[static_cast<std::size_t>(v)] = problem.source_joints(v, 0);
  problem.reference_joints = problem.source_rest;
  const Transforms lost = random_pose(problem, 90.0, 6);  // a start the fit cannot come back from
  PoseFitOptions options;
  options.iterations = 10;
  options.abandon_distance = 1.0f;  // the fit runs every step and still ends lost
  options.also_from_rest = false;
  const PoseFit from_start = fit_pose_best_start(problem, lost, options);
  EXPECT_GT(from_start.mean_distance, 0.02);
  options.also_from_rest = true;
  const PoseFit best = fit_pose_best_start(problem, lost, options);
  EXPECT_LT(best.mean_distance, 1e-4);
  for (const Eigen::Matrix4f& t : best.transforms) EXPECT_TRUE(t.isApprox(Eigen::Matrix4f::Identity(), 1e-4f));
}

// A leg swung 80° forward (a sitting reference) from a standing start: 30–70 cm from its
// counterpart, where the fine scale's weights have all but vanished and the prior holds it.
// The wide first half pulls it round (the surface and the prior under test: no bone term).
TEST(PoseFitting, AWideFirstHalfBringsAFarLimbRoundThatTheFineScaleLeaves) {
  PoseFitProblem problem = tube_problem();
  std::vector<Eigen::Matrix3f> rotations(human_skeleton().joint_count(), Eigen::Matrix3f::Identity());
  rotations[static_cast<std::size_t>(human_skeleton().index("left_hip"))] = rotation_from_euler_degrees({-80.0f, 0.0f, 0.0f});
  const Transforms truth = skinning_transforms(problem.source_rest, problem.parents, rotations);
  problem.reference = skinned(problem, truth);
  problem.reference_parts.resize(static_cast<std::size_t>(problem.source.rows()));
  for (Eigen::Index v = 0; v < problem.source.rows(); ++v) problem.reference_parts[static_cast<std::size_t>(v)] = problem.source_joints(v, 0);
  problem.reference_joints = posed_joints(problem.source_rest, truth);
  PoseFitOptions options;
  options.iterations = 10;
  options.bone_weight = 0.0f;
  options.abandon_distance = 1.0f;
  options.also_from_rest = false;
  const Transforms rest(truth.size(), Eigen::Matrix4f::Identity());
  options.wide_scale = 1.0f;
  const double fine_only = fit_pose(problem, rest, options).mean_distance;
  options.wide_scale = 3.0f;
  const double wide_first = fit_pose(problem, rest, options).mean_distance;
  EXPECT_GT(fine_only, 0.02) << "the fine scale alone should leave the leg behind";
  EXPECT_LT(wide_first, 0.2 * fine_only);
}

TEST(PoseFitting, MismatchedInputIsAnError) {
  PoseFitProblem problem = tube_problem();
  problem.reference = problem.source;
  problem.reference_parts.assign(3, 0);  // not one per reference vertex
  problem.reference_joints = problem.source_rest;
  PoseFitOptions options;
  options.iterations = 1;
  EXPECT_THROW(fit_pose(problem, Transforms(human_skeleton().joint_count(), Eigen::Matrix4f::Identity()), options), InvalidInputError);
  problem.reference_parts.assign(static_cast<std::size_t>(problem.reference.rows()), 0);
  EXPECT_THROW(fit_pose(problem, Transforms(3, Eigen::Matrix4f::Identity()), options), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
