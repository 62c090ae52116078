#pragma once
/// \file skinpose.h
/// skinpose's public C++ API, in one header: read and write meshes, load a model, rig a mesh,
/// pose one mesh like another, and like every frame of an animation. It needs no LibTorch:
/// link `skinpose::skinpose` (`find_package(skinpose CONFIG)`) or `pkg-config skinpose`.
/// The headers it includes document each call in full; this one lists what a user needs and
/// the shapes of what goes in and comes out.
///
/// Shapes (Eigen, row-major rows; V vertices, F triangles, J joints of the model skeleton,
/// 24 for people, body/skeleton.h):
///   Mesh::vertices        [V,3] float, the file's units and axes
///   Mesh::triangles       [F,3] int, counter-clockwise, indices into vertices
///   Rig::joints           [J,3] float, joint positions in the mesh's frame
///   Rig's weights         sparse, at most k per vertex, each row summing to 1
///   PoseTransferResult::posed            the source's V and F, in the reference's pose
///   PoseTransferResult::transforms       [J] 4×4, source → posed, in the source's frame
///   SequenceResult::frames               [T] meshes, the source's V and F each
/// Meshes need no vertex correspondence and may have any vertex count; each is read in its
/// own frame (axes and units detected, or given in FrameOptions) and results come back in the
/// source's. Every call throws skinpose::Error (util/error.h) with one line naming the file
/// and the problem on bad input; nothing is half-written.
///
/// The shipped model is PREFIX/share/skinpose/models/skinpose.pt: CMake's package sets
/// `skinpose_MODEL` to it, pkg-config's `pkg-config --variable=model skinpose` gives it.
///
/// A transfer in four lines (examples/cpp/ has the whole program):
///   const skinpose::Mesh source = skinpose::read_mesh("me.obj"), reference = skinpose::read_mesh("pose.glb");
///   const auto model = skinpose::open_forward_networks(model_path);  // CMake: ${skinpose_MODEL}
///   const skinpose::PoseTransferResult result = skinpose::transfer_pose(*model, source, reference);
///   skinpose::write_mesh("me_posed.obj", result.posed);

#include "skinpose/forward/forward_networks.h"  // open_forward_networks(path): a model file, without LibTorch
#include "skinpose/infer/pose_transfer.h"       // transfer_pose, PoseTransferOptions, PoseTransferResult
#include "skinpose/infer/rig_prediction.h"      // predict_rig: 24 joints and sparse weights for any humanoid mesh
#include "skinpose/infer/sequence_transfer.h"   // transfer_sequence: a motion, rigged once, smoothed over time
#include "skinpose/io/animation.h"              // sample_animation: an animated file's frames as meshes
#include "skinpose/io/mesh_io.h"                // read_mesh, write_mesh: .obj .ply .off .gltf .glb, and assimp's formats
#include "skinpose/mesh/rig.h"                  // Rig, rig_skin (a rig as a glTF skin, for write_mesh)
#include "skinpose/util/error.h"                // Error and its kinds
#include "skinpose/util/install_layout.h"       // shipped_model_path: the installed model
#include "skinpose/version.h"                   // kVersion
