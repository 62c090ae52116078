#include "skinpose/mesh/hidden_parts.h"

#include <cstdint>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "skinpose/mesh/subdivide.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// A unit quad in the plane x = 0 (a card: 4 vertices, 2 triangles).
Mesh card() {
  Mesh quad;
  quad.vertices.resize(4, 3);
  quad.vertices << 0, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1;
  quad.triangles.resize(2, 3);
  quad.triangles << 0, 1, 2, 0, 2, 3;
  return quad;
}

/// Two cards a millimetre apart.
Mesh stacked_cards() { return test::joined({{card(), 1.0f, {0, 0, 0}}, {card(), 1.0f, {0.001f, 0, 0}}}); }

/// An armoured box figure: a trunk (vertices 0-7) and its shell 2 cm over it (8-15), a leg
/// box (16-23) with its shell (24-31), a foot box beside them that no shell covers (32-39),
/// and the two cards of stacked_cards (40-47).
Mesh armoured_figure() {
  const Mesh box = test::cube();
  return test::joined({{box, 1.0f, {0, 0, 0}}, {box, 1.04f, {-0.02f, -0.02f, -0.02f}}, {box, 0.4f, {0.3f, -0.6f, 0.3f}},
                       {box, 0.44f, {0.28f, -0.62f, 0.28f}}, {box, 0.3f, {0.35f, -1.0f, 0.35f}}, {stacked_cards(), 1.0f, {1.5f, 0, 0}}});
}

std::vector<std::uint8_t> marks(std::initializer_list<std::pair<int, int>> hidden_ranges, int count) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(count), 0);
  for (const auto& [first, end] : hidden_ranges) {
    for (int v = first; v < end; ++v) out[static_cast<std::size_t>(v)] = 1;
  }
  return out;
}

TEST(HiddenParts, HidesCardsAndABodyUnderShellsButNotTheShellsOrAPartBesideThem) {
  HiddenParts counts;
  EXPECT_EQ(hidden_vertices(armoured_figure(), &counts), marks({{0, 8}, {16, 24}, {40, 48}}, 48));
  EXPECT_EQ(counts.parts, 7);
  EXPECT_EQ(counts.cards, 2);
  EXPECT_EQ(counts.enclosed, 2);
}

TEST(HiddenParts, OneShellOverOnePartIsADetailAndHidesNothing) {
  // A head under its hat (minetest's player): the head stays seen.
  const Mesh box = test::cube();
  const Mesh figure = test::joined({{box, 1.0f, {0, 0, 0}}, {box, 1.04f, {-0.02f, -0.02f, -0.02f}}, {box, 1.0f, {0, -1.2f, 0}}});
  HiddenParts counts;
  EXPECT_EQ(hidden_vertices(figure, &counts), marks({}, 24));
  EXPECT_EQ(counts.enclosed, 0);
}

TEST(HiddenParts, APartFlushWithItsShellIsInsideIt) {
  // Boxes standing on their shells' floors (a foot on its boot's sole).
  const Mesh box = test::cube();
  const Mesh figure = test::joined({{box, 1.0f, {0, 0, 0}}, {box, 1.1f, {-0.05f, 0, -0.05f}}, {box, 1.0f, {2, 0, 0}}, {box, 1.1f, {1.95f, 0, -0.05f}}});
  EXPECT_EQ(hidden_vertices(figure), marks({{0, 8}, {16, 24}}, 32));
}

TEST(HiddenParts, NothingIsHiddenWhenWhatIsLeftSpansLittleOfTheMesh) {
  // A paper doll of cards with two small solid eyes.
  const Mesh box = test::cube();
  const Mesh doll = test::joined({{stacked_cards(), 2.0f, {0, 0, 0}}, {box, 0.05f, {0.01f, 1.5f, 0.5f}}, {box, 0.05f, {0.01f, 1.5f, 1.2f}}});
  HiddenParts counts;
  EXPECT_EQ(hidden_vertices(doll, &counts), marks({}, 24));
  EXPECT_EQ(counts.cards, 0);
}

TEST(HiddenParts, APartReachingOutOfAShellIsNotInsideIt) {
  const Mesh box = test::cube();
  // The second box pokes out of the first's top face.
  const Mesh figure = test::joined({{box, 1.0f, {0, 0, 0}}, {box, 0.5f, {0.25f, 0.75f, 0.25f}}});
  EXPECT_EQ(hidden_vertices(figure), marks({}, 16));
}

TEST(HiddenParts, AMeshOfCardsAloneShowsThemAll) {
  HiddenParts counts;
  EXPECT_EQ(hidden_vertices(stacked_cards(), &counts), marks({}, 8));
  EXPECT_EQ(counts.cards, 0);
}

TEST(HiddenParts, SplitsTrianglesByPartEvenAfterSubdivisionAddedVertices) {
  const Mesh figure = armoured_figure();
  const std::vector<std::uint8_t> hidden = hidden_vertices(figure);
  const SeenTriangles split = split_seen(figure, hidden);
  EXPECT_EQ(split.seen.rows(), 36);    // the two shells and the foot
  EXPECT_EQ(split.hidden.rows(), 28);  // the trunk, the leg and the cards
  // The marks cover the first 48 vertices; the midpoints joined the same parts.
  const Mesh finer = subdivide_midpoints(figure).mesh;
  const SeenTriangles finer_split = split_seen(finer, hidden);
  EXPECT_EQ(finer_split.seen.rows(), 4 * 36);
  EXPECT_EQ(finer_split.hidden.rows(), 4 * 28);
  for (Eigen::Index f = 0; f < finer_split.seen.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const std::int32_t v = finer_split.seen(f, c);
      if (v < 48) EXPECT_FALSE(hidden[static_cast<std::size_t>(v)]) << v;
    }
  }
}

TEST(HiddenParts, NestedPartsCostABoundedAmountOfWork) {
  // 60 nested spheres of 5120 triangles: each enclosure test costs 257 probes of 5120
  // triangles, so testing them all would cost 7.8e7 solid angles; the budget (1e7) stops
  // the tests after a few, leaving the rest seen, and the call returns.
  const Mesh sphere = test::icosphere(4);
  std::vector<std::tuple<Mesh, float, Eigen::RowVector3f>> shells;
  for (int k = 0; k < 60; ++k) shells.emplace_back(sphere, 1.0f + 0.01f * static_cast<float>(k), Eigen::RowVector3f::Zero());
  HiddenParts counts;
  hidden_vertices(test::joined(shells), &counts);
  EXPECT_GE(counts.enclosed, 3);
  EXPECT_LE(counts.enclosed, 8);
}

TEST(HiddenParts, OneLineSaysWhatTheNetworksAreNotShown) {
  EXPECT_EQ(describe_hidden_parts(armoured_figure(), "figure"),
            "figure: the networks see 3 of its 7 parts; 2 cards and 2 parts inside others follow the nearest part they see");
  const Mesh box = test::cube();
  EXPECT_EQ(describe_hidden_parts(test::joined({{box, 1.0f, {0, 0, 0}}, {card(), 1.0f, {1.2f, 0, 0}}}), "g"),
            "g: the networks see 1 of its 2 parts; 1 card follows the nearest part they see");
  EXPECT_EQ(describe_hidden_parts(test::joined({{box, 1.0f, {0, 0, 0}}, {box, 1.0f, {0, 1.5f, 0}}, {stacked_cards(), 1.0f, {1.5f, 0, 0}}}), "f"),
            "f: the networks see 2 of its 4 parts; 2 cards follow the nearest part they see");
  EXPECT_EQ(describe_hidden_parts(box, "box"), "");
}

}  // namespace
}  // namespace skinpose
