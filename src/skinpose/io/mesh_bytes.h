#pragma once
/// \file mesh_bytes.h
/// A Mesh (skin, texture coordinates and all) or an animation's frames as bytes and back
/// (byte_stream.h): how a reader run in a child process (isolated_call.h) hands what it
/// read to the parent. The bytes
/// read back are checked for size, never trusted.

#include "skinpose/io/animation.h"
#include "skinpose/mesh/mesh.h"
#include "skinpose/util/byte_stream.h"

namespace skinpose {

void put_mesh(ByteWriter& out, const Mesh& mesh);
Mesh get_mesh(ByteReader& in);

void put_animation(ByteWriter& out, const AnimationFrames& animation);
AnimationFrames get_animation(ByteReader& in);

}  // namespace skinpose
