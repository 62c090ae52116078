#pragma once
/// \file mesh_matchers.h
/// Bit-exact comparisons of meshes for round-trip tests.

#include <random>

#include <gtest/gtest.h>

#include "skinpose/mesh/mesh.h"

namespace skinpose::test {

/// Every coordinate and index equal (not merely close), in the same order.
inline ::testing::AssertionResult same_geometry(const Mesh& expected, const Mesh& actual) {
  if (expected.vertices.rows() != actual.vertices.rows()) {
    return ::testing::AssertionFailure() << "vertex count " << actual.vertices.rows() << ", expected " << expected.vertices.rows();
  }
  if (expected.triangles.rows() != actual.triangles.rows()) {
    return ::testing::AssertionFailure() << "triangle count " << actual.triangles.rows() << ", expected " << expected.triangles.rows();
  }
  for (Eigen::Index i = 0; i < expected.vertices.size(); ++i) {
    if (expected.vertices.data()[i] != actual.vertices.data()[i]) {
      return ::testing::AssertionFailure() << "coordinate " << i << " is " << actual.vertices.data()[i] << ", expected "
                                           << expected.vertices.data()[i];
    }
  }
  if (expected.triangles != actual.triangles) return ::testing::AssertionFailure() << "triangle indices differ";
  return ::testing::AssertionSuccess();
}

/// The icosphere with every coordinate jittered to an arbitrary float (no short decimals),
/// so that text formats must print full precision to round-trip.
inline Mesh with_arbitrary_floats(Mesh mesh, unsigned seed = 7) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<float> jitter(-1e-3f, 1e-3f);
  for (Eigen::Index i = 0; i < mesh.vertices.size(); ++i) mesh.vertices.data()[i] = mesh.vertices.data()[i] * 1234.567f + jitter(generator);
  return mesh;
}

}  // namespace skinpose::test
