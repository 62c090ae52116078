#pragma once
/// \file metrics.h
/// The evaluation metrics of docs/design.md §6, exactly: meshes in meters, each bounding-box centred
/// before comparison, no rescaling. Prediction and ground truth share vertex order.

#include <vector>

#include <Eigen/Core>

#include "skinpose/mesh/mesh.h"
#include "skinpose/mesh/rig.h"

namespace skinpose {

/// The vertices moved so that their bounding box is centred on the origin.
Vertices bbox_centred(const Vertices& vertices);

/// PMD: (1/3V) Σ_v ‖p_v − g_v‖² on bbox-centred meshes.
double point_mean_squared_distance(const Vertices& predicted, const Vertices& truth);

/// EL: mean over the unique edges of `triangles` of (|e_pred| − |e_gt|)².
double edge_length_error(const Vertices& predicted, const Vertices& truth, const Triangles& triangles);

/// Torn edges: the fraction of the unique edges of `triangles` whose predicted length is more
/// than `ratio` times longer or shorter than the truth's (docs/design.md §12; a zero-length truth
/// edge counts when the prediction's is not zero).
double torn_edge_fraction(const Vertices& predicted, const Vertices& truth, const Triangles& triangles, double ratio = 2.0);

/// CD: mean squared nearest-neighbour distance predicted → truth plus truth → predicted, on
/// bbox-centred meshes (exact, not sampled).
double chamfer_distance(const Vertices& predicted, const Vertices& truth);

/// MaxDist: the largest ‖p_v − g_v‖ on bbox-centred meshes.
double max_vertex_distance(const Vertices& predicted, const Vertices& truth);

/// The middle value of a per-pair score (the mean of the two middle ones for an even count;
/// 0 for none): where the typical pair stands, which a few failures cannot move.
double median(std::vector<double> values);

/// Mean Euclidean distance between joints [J,3] (same units as given).
double mean_joint_error(const JointPositions& predicted, const JointPositions& truth);

/// Mean over vertices of Σ_j |W_vj − Ŵ_vj| over all joints (0: equal, 2: disjoint).
double skinning_weight_l1(const Rig& predicted, const Rig& truth);

}  // namespace skinpose
