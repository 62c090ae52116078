#pragma once
/// \file hidden_parts.h
/// The separate parts of a mesh that a viewer does not see as the body, left out of what the
/// networks see (they have only seen single surfaces; issue 12 §2):
/// - **cards:** flat parts (sprites, hair cards, minetest's wielded item: a stack of 124
///   quads 0.8 m across beside the hand, drawn transparent when nothing is held);
/// - **a body under shells:** parts inside another closed part, when there are at least
///   kMinEnclosedParts of them (minetest's armoured player: its head, hat, trunk, arms and
///   legs inside its armour). One shell over one part (minetest's player's hat over its
///   head) is a detail, and hiding the head under it was worse (docs/real_characters.md).
/// Shown all of it, the networks read minetest's armoured player as boxes scattered about.
/// The hidden parts' vertices still get a rig and move: they take their values from the
/// nearest vertex the networks saw (SubsetInterpolator). Nothing is hidden when what would
/// be left spans under half the mesh (a paper doll of cards with 3D eyes stays whole).

#include <cstdint>
#include <string>
#include <vector>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// A part is a card when it lies in a plane within this share of its size (the spread of
/// its vertices across the plane over their spread along it).
inline constexpr float kCardFlatness = 1e-3f;

/// Parts inside others are hidden when there are at least this many: a body under shells.
inline constexpr int kMinEnclosedParts = 2;

/// What is left seen must span at least this share of the mesh's bounding-box diagonal.
inline constexpr float kMinSeenSpan = 0.5f;

struct HiddenParts {
  int parts = 0;     ///< separate parts with triangles
  int cards = 0;
  int enclosed = 0;
};

/// Per vertex, 1 where its part is hidden (a card, or inside a larger closed part: the
/// winding number of that part over ½ at up to 256 of its vertices, each moved a hundredth
/// of the way to its part's centroid so that a part flush with its shell counts as inside).
std::vector<std::uint8_t> hidden_vertices(const Mesh& mesh, HiddenParts* hidden = nullptr);

/// One line on what the networks are not shown of a user's mesh, welded as a transfer welds
/// it, or empty when they see all of it: "NAME: the networks see 9 of its 140 parts; 124
/// cards and 7 parts inside others follow the nearest part they see".
std::string describe_hidden_parts(const Mesh& mesh, const std::string& name);

/// The mesh's triangles split by whether their part holds a vertex `hidden` marks, each in
/// the mesh's order. `hidden` may cover only the first vertices: those of the mesh it was
/// found on, before midpoint subdivision added others to the same parts (mesh/subdivide.h).
struct SeenTriangles {
  Triangles seen;
  Triangles hidden;
};
SeenTriangles split_seen(const Mesh& mesh, const std::vector<std::uint8_t>& hidden);

}  // namespace skinpose
