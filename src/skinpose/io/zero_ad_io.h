#pragma once
/// \file zero_ad_io.h
/// 0 A.D.'s binary art formats (Wildfire Games' Pyrogenesis engine; Debian's 0ad-data ships
/// its animals and people only as these): PMD meshes with their skin, and PSA animations.
///   PMD: "PSMD", u32 version (3 or 4), u32 size; u32 V; [version 4: u32 UV sets, else 1];
///        V × {vec3 position, vec3 normal, vec2 uv per set, u8 bones[4] (255: none),
///        f32 weights[4]}; u32 F, F × u16[3]; u32 B, B × {vec3 translation, quat (x, y, z, w)},
///        the bones' rest states in model space; then prop points, which are not read.
///   PSA: "PSSA", u32 version 1, u32 size; u32 name length, name; f32 frame length (ms);
///        u32 B, u32 T; T × B bone states as above, in model space.
/// Positions are the bind pose; a posed vertex is Σ_i w_i S_i(t) R_i⁻¹ v (R the rest state,
/// S the frame's). The files hold no bone names or tree: the joints are "bone0", … and all
/// roots, unless NAME.skeleton.xml beside NAME.pmd (a copy of the game's skeleton XML,
/// zero_ad_skeleton.h) has a standard skeleton of the mesh's bone count: it names them and
/// gives their tree. The bones' states stay in model space either way.

#include <filesystem>
#include <vector>

#include "skinpose/io/animation.h"
#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// Whether the file starts with 0 A.D.'s "PSMD" tag (MikuMikuDance's .pmd does not).
bool is_zero_ad_pmd(const std::filesystem::path& path);

/// The mesh in its bind pose with its skin. Throws IoError/ParseError naming the file.
Mesh read_pmd(const std::filesystem::path& path);

/// A PMD's animations: the .psa files beside it whose names are its stem, an underscore and
/// more (horse.pmd: horse_trot.psa, horse_walk.psa), in name order.
std::vector<std::filesystem::path> pmd_animations(const std::filesystem::path& pmd);

/// Plays animation `animation` of pmd_animations at `frames_per_second` (at most
/// `max_frames`). Throws InvalidInputError when there is no such animation or its bone count
/// is not the mesh's.
AnimationFrames sample_pmd_animation(const std::filesystem::path& path, double frames_per_second, int animation = 0, int max_frames = 100000);

}  // namespace skinpose
