#pragma once
/// \file hidden_parts.h
/// The separate parts of a mesh that a viewer does not see as the body, left out of what the
/// networks see (they have only seen single surfaces; issue 12 §2):
/// - **cards:** flat parts (sprites, hair cards, minetest's wielded item: a stack of 124
///   quads 0.8 m across beside the hand, drawn transparent when nothing is held);
/// - **enclosed parts:** parts inside another closed part (minetest's armoured player: each
///   box of its body inside the box of its armour).
/// Shown both, the networks read minetest's armoured player as boxes scattered about
/// (docs/real_characters.md). The hidden parts' vertices still get a rig and move: they take
/// their values from the nearest vertex the networks saw (SubsetInterpolator).

#include <cstdint>
#include <string>
#include <vector>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// A part is a card when it lies in a plane within this share of its size (the spread of
/// its vertices across the plane over their spread along it).
inline constexpr float kCardFlatness = 1e-3f;

struct HiddenParts {
  int parts = 0;     ///< separate parts with triangles
  int cards = 0;
  int enclosed = 0;
};

/// What to hide: cards alone, or also enclosed parts. A shell over one part of a single body
/// (minetest's player's hat over its head) is a detail the networks read either way, and
/// hiding the head under it was worse (docs/real_characters.md); the body inside a layered
/// mesh's shells (canonical_frame.h's is_layered) must go.
enum class Hide { cards, cards_and_enclosed };

/// Per vertex, 1 where its part is hidden: a card, or (Hide::cards_and_enclosed) inside a
/// larger closed part (every vertex of the part with a winding number over ½ about it). All
/// 0 when that would hide every part: a mesh all of cards is what it is.
std::vector<std::uint8_t> hidden_vertices(const Mesh& mesh, Hide hide, HiddenParts* hidden = nullptr);

/// What the networks are not shown of this mesh: cards, and in a layered mesh
/// (canonical_frame.h's is_layered) the parts inside others too.
Hide hide_for(const Mesh& mesh);

/// One line on what the networks are not shown of a user's mesh, welded as a transfer welds
/// it, or empty when they see all of it: "NAME: the networks see 10 of its 139 parts; 124
/// cards and 5 parts inside others follow the nearest part they see".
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
