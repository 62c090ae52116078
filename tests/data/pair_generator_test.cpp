#include "skinpose/data/pair_generator.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "skinpose/body/box_figure.h"
#include "skinpose/body/proportions.h"
#include "skinpose/body/quadruped_body.h"
#include "skinpose/body/smpl_body.h"
#include "support/synthetic_smpl.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

class PairGeneratorTest : public ::testing::Test {
 protected:
  test::ScratchDir dir;
  std::shared_ptr<const BodyModel> body = std::make_shared<SmplBody>(test::write_synthetic_smpl(dir.path("smpl.npz")));

  static Vertices grounded(const BodyModel& model, const ShapedBody& shaped, const Pose& pose) {
    Vertices posed = model.posed(shaped, pose).vertices;
    posed.col(1).array() += shaped.vertices.col(1).minCoeff() - posed.col(1).minCoeff();
    return posed;
  }
};

TEST_F(PairGeneratorTest, TargetVertexIsTheSourceVertexInTheReferencePose) {
  const PairGenerator generator(body);
  const TrainingPair pair = generator.generate(/*seed=*/3, /*index=*/5);
  const ShapedBody shape_a = body->shaped(pair.source_parameters.shape);
  const ShapedBody shape_b = body->shaped(pair.reference_parameters.shape);
  const Vertices source = grounded(*body, shape_a, pair.source_parameters.pose);
  const Vertices reference = grounded(*body, shape_b, pair.reference_parameters.pose);
  const Vertices target = grounded(*body, shape_a, pair.reference_parameters.pose);
  ASSERT_EQ(pair.source.vertex_count(), body->vertex_count());
  for (int i = 0; i < body->vertex_count(); ++i) {
    EXPECT_EQ(pair.source.vertices.row(i), source.row(pair.source_order[i]));
    EXPECT_EQ(pair.target.vertices.row(i), target.row(pair.source_order[i]));
    EXPECT_EQ(pair.reference.vertices.row(i), reference.row(pair.reference_order[i]));
    EXPECT_EQ(pair.source_rig.vertex_weights.row(i), body->vertex_weights().row(pair.source_order[i]));
  }
  // The orders are real, independent permutations; triangles follow them.
  EXPECT_NE(pair.source_order, pair.reference_order);
  std::vector<std::int32_t> sorted = pair.source_order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < body->vertex_count(); ++i) EXPECT_EQ(sorted[i], i);
  for (int f = 0; f < body->triangles().rows(); ++f) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(pair.source_order[pair.source.triangles(f, c)], body->triangles()(f, c));
  }
  EXPECT_EQ(pair.target.triangles, pair.source.triangles);
}

TEST_F(PairGeneratorTest, RestyledBodiesArePosedAsTheirOwnShapeAndRecorded) {
  PairGeneratorOptions options;
  options.stylised_probability = 1.0;
  options.stylised_max_thickness = 2.0f;
  const PairGenerator generator(body, options);
  const TrainingPair pair = generator.generate(/*seed=*/3, /*index=*/5);
  ASSERT_EQ(pair.source_parameters.proportions.size(), static_cast<std::size_t>(human_skeleton().joint_count()));
  ASSERT_EQ(pair.reference_parameters.proportions.size(), static_cast<std::size_t>(human_skeleton().joint_count()));
  EXPECT_NE(pair.source_parameters.proportions, pair.reference_parameters.proportions);
  ASSERT_EQ(pair.source_parameters.thickness.size(), static_cast<std::size_t>(human_skeleton().joint_count()));
  EXPECT_NE(pair.source_parameters.thickness[human_skeleton().index("left_knee")], 1.0f);
  const Proportions proportions{pair.source_parameters.proportions, pair.source_parameters.thickness};
  const ShapedBody shape_a = restyled(body->shaped(pair.source_parameters.shape), proportions, body->skeleton().joint_parents(), body->vertex_joints(), body->vertex_weights());
  const Vertices source = grounded(*body, shape_a, pair.source_parameters.pose);
  const Vertices target = grounded(*body, shape_a, pair.reference_parameters.pose);
  for (int i = 0; i < body->vertex_count(); ++i) {
    EXPECT_EQ(pair.source.vertices.row(i), source.row(pair.source_order[i]));
    EXPECT_EQ(pair.target.vertices.row(i), target.row(pair.source_order[i]));
  }
  // Without the option nothing is drawn: the pair is the one older sets hold.
  const TrainingPair plain = PairGenerator(body).generate(3, 5);
  EXPECT_TRUE(plain.source_parameters.proportions.empty());
  EXPECT_TRUE(plain.source_parameters.thickness.empty());
  EXPECT_EQ(plain.source_parameters.pose.rotations[0], pair.source_parameters.pose.rotations[0]);
}

TEST_F(PairGeneratorTest, ASubdividedPairSplitsSourceAndTargetAlikeAndKeepsTheirVerticesFirst) {
  PairGeneratorOptions options;
  options.midpoint_subdivisions = 1;
  const TrainingPair plain = PairGenerator(body).generate(3, 2);
  const TrainingPair fine = PairGenerator(body, options).generate(3, 2);
  const int v = plain.source.vertex_count();
  ASSERT_GT(fine.source.vertex_count(), v);
  EXPECT_EQ(fine.source.vertices.topRows(v), plain.source.vertices);
  EXPECT_EQ(fine.target.vertices.topRows(v), plain.target.vertices);
  EXPECT_EQ(fine.target.triangles, fine.source.triangles);
  EXPECT_EQ(fine.source.triangle_count(), 4 * plain.source.triangle_count());
  EXPECT_EQ(fine.source_rig.vertex_count(), fine.source.vertex_count());
  EXPECT_EQ(fine.reference_rig.vertex_count(), fine.reference.vertex_count());
  EXPECT_EQ(fine.source_order[static_cast<std::size_t>(v)], -1);  // a midpoint is no body vertex
  // A midpoint's target lies midway between its edge's two targets, as a flat face poses.
  const Eigen::Index m = v;  // the first new vertex, on some edge (a, b) of the source
  bool found = false;
  for (int f = 0; f < plain.source.triangle_count() && !found; ++f) {
    for (int c = 0; c < 3 && !found; ++c) {
      const int a = plain.source.triangles(f, c), b = plain.source.triangles(f, (c + 1) % 3);
      if (fine.source.vertices.row(m).isApprox(0.5f * (plain.source.vertices.row(a) + plain.source.vertices.row(b)), 1e-6f)) {
        EXPECT_TRUE(fine.target.vertices.row(m).isApprox(0.5f * (plain.target.vertices.row(a) + plain.target.vertices.row(b)), 1e-5f));
        found = true;
      }
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(PairGeneratorTest, BoxFiguresAreNeverRestyled) {
  PairGeneratorOptions options;
  options.stylised_probability = 1.0;
  const auto figure = std::make_shared<const BoxFigureBody>(body, BoxLayout::coarse);
  ASSERT_FALSE(figure->restylable());
  const TrainingPair pair = PairGenerator(figure, options).generate(/*seed=*/3, /*index=*/5);
  EXPECT_TRUE(pair.source_parameters.proportions.empty());
  EXPECT_TRUE(pair.reference_parameters.proportions.empty());
  // The same pair as one generated without restyling: no draw was spent on it.
  const TrainingPair plain = PairGenerator(figure).generate(3, 5);
  EXPECT_EQ(pair.source.vertices, plain.source.vertices);
  EXPECT_EQ(pair.reference.vertices, plain.reference.vertices);
}

TEST_F(PairGeneratorTest, RestyledQuadrupedsArePosedAsTheirOwnShape) {
  const auto animal = std::make_shared<const QuadrupedBody>(1000);
  PairGeneratorOptions options;
  options.stylised_probability = 1.0;
  options.stylised_max_scale = 1.4f;
  const TrainingPair pair = PairGenerator(animal, options).generate(/*seed=*/5, /*index=*/2);
  const Proportions proportions{pair.source_parameters.proportions, pair.source_parameters.thickness};
  ASSERT_EQ(proportions.scales.size(), static_cast<std::size_t>(quadruped_skeleton().joint_count()));
  EXPECT_GT(*std::max_element(proportions.scales.begin(), proportions.scales.end()) / *std::min_element(proportions.scales.begin(), proportions.scales.end()), 1.1f);
  const ShapedBody shape = restyled(animal->shaped(pair.source_parameters.shape), proportions, quadruped_skeleton().joint_parents(), animal->vertex_joints(),
                                    animal->vertex_weights());
  const Vertices source = grounded(*animal, shape, pair.source_parameters.pose);
  for (int i = 0; i < animal->vertex_count(); ++i) EXPECT_EQ(pair.source.vertices.row(i), source.row(pair.source_order[i]));
}

TEST_F(PairGeneratorTest, GroundTruthJointsArePosed) {
  const PairGenerator generator(body);
  const TrainingPair pair = generator.generate(3, 1);
  const ShapedBody shape_b = body->shaped(pair.reference_parameters.shape);
  const PosedBody posed = body->posed(shape_b, pair.reference_parameters.pose);
  const float lift = shape_b.vertices.col(1).minCoeff() - posed.vertices.col(1).minCoeff();
  EXPECT_TRUE(pair.reference_rig.joints.isApprox(posed.joints.rowwise() + Eigen::RowVector3f(0, lift, 0), 1e-6f));
}

TEST_F(PairGeneratorTest, SelfPairsReturnTheSourceAsTarget) {
  PairGeneratorOptions options;
  options.identical_pair_probability = 1.0;
  const PairGenerator identical(body, options);
  for (std::uint64_t index = 0; index < 4; ++index) {
    const TrainingPair pair = identical.generate(8, index);
    EXPECT_EQ(pair.target.vertices, pair.source.vertices);
    EXPECT_EQ(pair.reference_parameters.shape, pair.source_parameters.shape);
    // The reference is the same body in the same pose, in an order of its own.
    for (int i = 0; i < body->vertex_count(); ++i) {
      EXPECT_EQ(pair.reference.vertices.row(i), pair.source.vertices.row(std::find(pair.source_order.begin(), pair.source_order.end(),
                                                                                   pair.reference_order[i]) - pair.source_order.begin()));
    }
  }
  options.identical_pair_probability = 0.0;
  options.same_body_probability = 1.0;
  const TrainingPair same_body = PairGenerator(body, options).generate(8, 0);
  EXPECT_EQ(same_body.reference_parameters.shape, same_body.source_parameters.shape);
  EXPECT_NE(same_body.target.vertices, same_body.source.vertices);
}

TEST_F(PairGeneratorTest, YawAndTiltTurnEveryPoseAboutThePelvis) {
  PairGeneratorOptions options;
  options.poses.max_yaw_degrees = 90.0f;
  options.max_tilt_degrees = 10.0f;
  const PairGenerator generator(body, options);
  double largest_yaw = 0;
  for (std::uint64_t index = 0; index < 16; ++index) {
    const Eigen::Matrix3f pelvis = generator.generate(2, index).source_parameters.pose.rotations[0];
    // Tilted by at most 10°: the body's up axis stays within 10° of the vertical.
    EXPECT_GT((pelvis * Eigen::Vector3f::UnitY()).y(), std::cos(10.5f * static_cast<float>(EIGEN_PI) / 180.0f));
    const Eigen::Vector3f front = pelvis * Eigen::Vector3f::UnitZ();
    largest_yaw = std::max(largest_yaw, std::abs(std::atan2(static_cast<double>(front.x()), static_cast<double>(front.z()))));
  }
  EXPECT_GT(largest_yaw, 45.0 * EIGEN_PI / 180.0);
  EXPECT_LT(largest_yaw, 101.0 * EIGEN_PI / 180.0);
}

TEST_F(PairGeneratorTest, TurnAroundFacesSomeBodiesAwayAndLeavesTheOthersAlone) {
  PairGeneratorOptions options;
  options.poses.max_yaw_degrees = 30.0f;
  options.turn_around_probability = 0.5;
  const PairGenerator generator(body, options);
  int away = 0, front = 0;
  for (std::uint64_t index = 0; index < 32; ++index) {
    const TrainingPair pair = generator.generate(4, index);
    for (const Pose* pose : {&pair.source_parameters.pose, &pair.reference_parameters.pose}) {
      const Eigen::Vector3f facing = pose->rotations[0] * Eigen::Vector3f::UnitZ();
      const double yaw = std::abs(std::atan2(static_cast<double>(facing.x()), static_cast<double>(facing.z()))) * 180.0 / EIGEN_PI;
      // Within the yaw of the front, or within it of the back: nothing in between.
      EXPECT_TRUE(yaw < 30.5 || yaw > 149.5) << yaw;
      (yaw > 90.0 ? away : front) += 1;
    }
  }
  EXPECT_GT(away, 16);
  EXPECT_GT(front, 16);
}

TEST_F(PairGeneratorTest, EveryPoseNamesWhereItCameFrom) {
  EXPECT_EQ(PairGenerator(body).generate(1, 0).source_parameters.pose_source, "sampler");
  PairGeneratorOptions options;
  options.anatomical_probability = 1.0;
  const PairGenerator extreme(body, options);
  const std::vector<std::string> classes = {"sitting", "kneeling", "crouching", "lying", "arms_overhead", "twisted_spine"};
  for (std::uint64_t index = 0; index < 6; ++index) {
    const TrainingPair pair = extreme.generate(1, index);
    EXPECT_NE(std::find(classes.begin(), classes.end(), pair.reference_parameters.pose_source), classes.end()) << pair.reference_parameters.pose_source;
  }
}

TEST_F(PairGeneratorTest, SameSeedSameBytesOnAnyThreadCount) {
  const PairGenerator generator(body);
  const std::vector<TrainingPair> one = generator.generate_batch(7, 10, 6, 1);
  const std::vector<TrainingPair> two = generator.generate_batch(7, 10, 6, 2);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(one[i].index, 10u + i);
    EXPECT_EQ(one[i].source.vertices, two[i].source.vertices);
    EXPECT_EQ(one[i].reference.vertices, two[i].reference.vertices);
    EXPECT_EQ(one[i].target.vertices, two[i].target.vertices);
    EXPECT_EQ(one[i].source_order, two[i].source_order);
  }
  EXPECT_NE(one[0].source.vertices, generator.generate(8, 10).source.vertices);  // another seed, another pair
}

TEST_F(PairGeneratorTest, NoiseGoesOnInputsOnly) {
  PairGeneratorOptions options;
  options.input_noise = 0.01f;
  const TrainingPair noisy = PairGenerator(body, options).generate(2, 0);
  const TrainingPair clean = PairGenerator(body).generate(2, 0);
  EXPECT_EQ(noisy.target.vertices, clean.target.vertices);
  const Vertices difference = noisy.source.vertices - clean.source.vertices;
  const float deviation = std::sqrt(difference.squaredNorm() / static_cast<float>(difference.size()));
  EXPECT_NEAR(deviation, 0.01f, 0.0015f);
}

TEST_F(PairGeneratorTest, PermutationCanBeTurnedOff) {
  PairGeneratorOptions options;
  options.permute_vertices = false;
  const TrainingPair pair = PairGenerator(body, options).generate(2, 0);
  for (int i = 0; i < body->vertex_count(); ++i) EXPECT_EQ(pair.source_order[i], i);
  EXPECT_EQ(pair.source.triangles, body->triangles());
}

TEST_F(PairGeneratorTest, AMotionMovesSmoothlyAndItsTargetsFollowTheSource) {
  const PairGenerator generator(body);
  const Motion motion = generator.generate_motion(3, 30);
  ASSERT_EQ(motion.frames.size(), 30u);
  ASSERT_EQ(motion.targets.size(), 30u);
  double largest_step = 0, total = 0;
  for (std::size_t t = 1; t < motion.frames.size(); ++t) {
    EXPECT_EQ(motion.frames[t].triangles, motion.frames[0].triangles);  // one vertex order throughout
    EXPECT_EQ(motion.targets[t].triangles, motion.source.triangles);
    const double step = (motion.frames[t].vertices - motion.frames[t - 1].vertices).rowwise().norm().maxCoeff();
    largest_step = std::max(largest_step, step);
    total += step;
  }
  // Smooth: no frame-to-frame jump is more than a few times the average step.
  EXPECT_GT(total, 0.0);
  EXPECT_LT(largest_step, 4.0 * total / 29.0);
  EXPECT_EQ(generator.generate_motion(3, 30).frames[7].vertices, motion.frames[7].vertices);  // deterministic
}

}  // namespace
}  // namespace skinpose
