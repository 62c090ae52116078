#pragma once
/// \file makehuman_rig_seeds.h
/// A two-bone MakeHuman skeleton and its weights, spelled out here (not MakeHuman's files):
/// the seeds of the mhskel and mhw targets, and the skeleton the mhw target reads against.

namespace skinpose::fuzz {

/// Joints use vertices below this.
inline constexpr int kRigSeedVertexCount = 8;

inline constexpr const char* kRigSeedSkeleton = R"({"name":"seed","bones":{
 "root":{"parent":null,"head":"ground","tail":"spine","rotation_plane":"plane_root"},
 "spine":{"parent":"root","head":"spine","tail":"head","rotation_plane":"plane_root"}},
 "joints":{"ground":[0,1],"spine":[2,3,4],"head":[5,6,7]},
 "planes":{"plane_root":["ground","spine","head"]}})";

inline constexpr const char* kRigSeedWeights = R"({"name":"seed","weights":{"root":[[0,1.0],[1,0.5],[2,0.25]],"spine":[[1,0.5],[5,1]]}})";

}  // namespace skinpose::fuzz
