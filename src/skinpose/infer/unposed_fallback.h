#pragma once
/// \file unposed_fallback.h
/// A transfer must not do worse than doing nothing. When the posed source is further from
/// the reference's surface than the source as it came (each centred on its bounding box,
/// symmetric mean nearest-point distance), the networks failed on this pair (a body unlike
/// any they saw: blocky boxes, a quadruped), and the transfer returns the source unposed and
/// says so. Both candidates carry the source's own shape, so the shape difference from the
/// reference weighs on them alike and the pose decides.

#include "skinpose/mesh/mesh.h"

namespace skinpose {

/// Symmetric mean nearest-point distance between point sets [A,3] and [B,3], each centred on
/// its bounding box; at most `max_points` of each, evenly strided, take part.
double centred_surface_distance(const Vertices& a, const Vertices& b, int max_points = 1500);

/// Whether `posed` (the source at the network's vertices, posed) explains `reference` worse
/// than `unposed` (the same vertices at rest) does.
bool worse_than_unposed(const Vertices& posed, const Vertices& unposed, const Vertices& reference);

}  // namespace skinpose
