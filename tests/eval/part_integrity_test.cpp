#include "skinpose/eval/part_integrity.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"

namespace skinpose {
namespace {

/// Two unit squares (two triangles each) side by side along x, touching along x = 1 with
/// their own copies of the shared corners, so each is a part of its own; a third square far
/// off touches nothing.
Mesh three_squares() {
  Mesh mesh;
  mesh.vertices.resize(12, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,  //
      1, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0,               //
      5, 0, 0, 6, 0, 0, 6, 1, 0, 5, 1, 0;
  mesh.triangles.resize(6, 3);
  mesh.triangles << 0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7, 8, 9, 10, 8, 10, 11;
  return mesh;
}

TEST(PartIntegrity, ThePartsAreTheWeldedSourcesPiecesAndATrueResultBreaksNone) {
  const Mesh mesh = three_squares();
  const PartIntegrity same = part_integrity(mesh, mesh.vertices, mesh.vertices, 10);
  // The first two squares share corners at x = 1: welded, they are one piece.
  EXPECT_EQ(same.parts, 2);
  EXPECT_EQ(same.broken, 0);
}

TEST(PartIntegrity, AStretchedEdgeTearsItsPartAndAPartMovedOffComesApart) {
  Mesh mesh = three_squares();
  // Unshare the corners: the second square starts at x = 1.05, a contact within 1 % of 10.
  for (Eigen::Index v = 4; v < 8; ++v) mesh.vertices(v, 0) += 0.05f;
  ASSERT_EQ(part_integrity(mesh, mesh.vertices, mesh.vertices, 10).parts, 3);

  Vertices torn = mesh.vertices;
  torn(9, 0) += 2.0f;  // the far square's edge 8–9 is 3× its length
  const PartIntegrity stretched = part_integrity(mesh, torn, mesh.vertices, 10);
  EXPECT_EQ(stretched.torn, 1);
  EXPECT_EQ(stretched.torn_edges, 2);  // 8–9 (3×) and 9–10 (2.2×)
  EXPECT_EQ(stretched.edges, 15);     // five per square
  EXPECT_EQ(stretched.apart, 0);  // it touches nothing
  EXPECT_EQ(stretched.broken, 1);

  Vertices moved = mesh.vertices;
  moved.middleRows(4, 4).col(1).array() += 0.5f;  // the second square slides off its contact
  const PartIntegrity off = part_integrity(mesh, moved, mesh.vertices, 10);
  EXPECT_EQ(off.torn, 0);
  EXPECT_EQ(off.apart, 2);  // both sides of the contact
  EXPECT_EQ(off.broken, 2);

  Vertices together = mesh.vertices;
  together.topRows(8).col(2).array() += 3.0f;  // the two touching squares move as one
  EXPECT_EQ(part_integrity(mesh, together, mesh.vertices, 10).broken, 0);
}

TEST(PartIntegrity, WhatTheCharactersOwnAnimationStretchesOrOpensIsNotBroken) {
  Mesh mesh = three_squares();
  for (Eigen::Index v = 4; v < 8; ++v) mesh.vertices(v, 0) += 0.05f;
  Vertices truth = mesh.vertices;
  truth(9, 0) += 2.0f;                        // the animation stretches the far square 3×
  truth.middleRows(4, 4).col(1).array() += 0.5f;  // and slides the second square off the first
  EXPECT_EQ(part_integrity(mesh, mesh.vertices, truth, 10).broken, 0);  // the source unchanged
  EXPECT_EQ(part_integrity(mesh, truth, truth, 10).broken, 0);          // the truth itself
  Vertices beyond = truth;
  beyond(9, 0) += 4.0f;  // 7× the source's, 2.3× the truth's
  EXPECT_EQ(part_integrity(mesh, beyond, truth, 10).torn, 1);

  // A contact the truth makes that the source does not have (the slid square touching the
  // first again) is not the result's to keep.
  Vertices rejoined = mesh.vertices;
  rejoined.middleRows(4, 4).col(0).array() += 3.0f;  // the source: the second square far off
  Mesh apart_source = mesh;
  apart_source.vertices = rejoined;
  EXPECT_EQ(part_integrity(apart_source, rejoined, mesh.vertices, 10).apart, 0);
}

TEST(PartIntegrity, VertexCountsThatDisagreeAreAnError) {
  const Mesh mesh = three_squares();
  EXPECT_THROW(part_integrity(mesh, mesh.vertices.topRows(4), mesh.vertices, 10), InvalidInputError);
}

}  // namespace
}  // namespace skinpose
