#pragma once
/// \file rig.h
/// A rig: a joint tree with joint positions, and sparse skinning weights per vertex. The
/// networks predict one, the body models produce the ground truth, `render --rig` colours by
/// it, and every tool can read it as JSON (`*.rig.json`).

#include <filesystem>
#include <string>
#include <vector>

#include "skinpose/mesh/mesh.h"

namespace skinpose {

struct Rig {
  std::vector<std::string> joint_names;  ///< [J]
  std::vector<int> joint_parents;        ///< [J], -1 for the root; parents precede children
  JointPositions joints;                 ///< [J,3] rest-pose joint positions
  JointIndices vertex_joints;            ///< [V,K] joint of each influence slot
  JointWeights vertex_weights;           ///< [V,K] weights, rows sum to 1, unused slots 0

  int joint_count() const { return static_cast<int>(joint_names.size()); }
  int vertex_count() const { return static_cast<int>(vertex_weights.rows()); }
};

/// Throws InvalidInputError (message starts with `source`) unless names, parents and joints
/// agree in count, parents precede children, every weight is finite and >= 0 with a valid
/// joint, and every row sums to 1 within 1e-4.
void validate_rig(const Rig& rig, const std::string& source);

/// The joint with the largest weight at each vertex [V].
std::vector<int> dominant_joints(const Rig& rig);

/// The rig as a glTF/FBX-style skin. Joint frames are world-aligned at the joints (the
/// frames LBS uses), unless `joint_frames` [J] gives each joint's world frame (for a rig
/// bound in a pose: A_j · translate(joint_j)); inverse bind matrices are their inverses.
Skin rig_skin(const Rig& rig, const std::vector<Eigen::Matrix4f>& joint_frames = {});

/// JSON: {"format": "skinpose-rig", "version": 1, "joint_names", "joint_parents", "joints",
/// "vertex_joints", "vertex_weights"}. Floats print round-trip exact. Atomic write.
void write_rig(const std::filesystem::path& path, const Rig& rig);
/// Reads and validates; ParseError/InvalidInputError name the file.
Rig read_rig(const std::filesystem::path& path);

}  // namespace skinpose
