#pragma once
/// \file validate.h
/// Checks that a mesh is usable, so that later stages can trust it.

#include <string>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// Readers refuse files that declare more vertices than this before allocating them.
inline constexpr long long kMaxVertexCount = 5'000'000;

/// Throws InvalidInputError, with a message that starts with `source` (a file name), when
/// the mesh has no vertices, more than kMaxVertexCount vertices, a non-finite coordinate,
/// a triangle index outside [0,V), a skin whose shapes do not match the mesh, or objects
/// (Mesh::objects) that do not tile its vertices and triangles or use another's vertices.
/// Degenerate triangles are legal (see count_degenerate_triangles).
void validate_mesh(const Mesh& mesh, const std::string& source);

/// What is wrong with a mesh's objects (Mesh::objects) for a mesh of `vertex_count` vertices
/// and `triangles`, or empty when they tile its vertices and triangles in order and each
/// object's triangles use only its own vertices.
std::string objects_problem(const std::vector<MeshObject>& objects, int vertex_count, const Triangles& triangles);

/// Throws InvalidInputError when `count` exceeds kMaxVertexCount.
void check_vertex_count(long long count, const std::string& source);

}  // namespace skinpose
