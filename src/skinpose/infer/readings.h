#pragma once
/// \file readings.h
/// Which way round the networks read a person. They learnt bodies facing +Z within ±45°
/// (and turned round at times); shown one that faces sideways or away, they misread it: left
/// for right, front for back, a leg for the other (docs/inference.md, "Readings"). So a
/// transfer also rigs each mesh turned about the vertical until its rig's left–right axis
/// lies along X, once facing +Z and once turned round, poses the source like each reading of
/// the reference, and keeps the pair whose pose fit explains the reference best
/// (pose_transfer.h): the data decides between the readings, not anatomical rules.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "skinpose/forward/pose_networks.h"

namespace skinpose {

/// The turn about +Y that brings the rig's left–right axis (its hips' and shoulders' left
/// minus right, level) onto +X, so that the body it reads faces +Z; nullopt where the
/// skeleton has no such joints or the axis stands near vertical (a body lying on its side).
std::optional<Eigen::Matrix3f> facing_turn(const NetworkRig& rig, const Skeleton& skeleton);

/// The turns a mesh is also read in, from its rig as read: the facing turn and the facing
/// turn half round again, each where it turns more than kReadingMinTurnDegrees (the other
/// is the mesh as read). None where facing_turn has none.
std::vector<Eigen::Matrix3f> reading_turns(const NetworkRig& as_read, const Skeleton& skeleton);

/// Whether the rig reads its body facing within ±45° of +Z, the networks' front: a source
/// that does is only read as it is. Read turned round, such a source can fit the reference a
/// little nearer and be wrong, its back where its front should be: on 200 generated pairs
/// facing the front, 4 pairs went that way (PMD 34 → 190 at worst, mean 9.998 → 11.515); with
/// this rule they stay as read (9.984) and bodies facing every way keep their readings (46.6
/// against 46.3 on the 60 native pairs of docs/inference.md, "Readings", before the 8 cm cap
/// of PoseFitOptions::reading_accept).
bool faces_the_front(const NetworkRig& rig, const Skeleton& skeleton);

/// A facing turn this small reads the mesh as it is read already. Within the ±45° the
/// networks learnt a turn still pays: at 45° instead, 60 pairs facing every way gave mean PMD
/// 59.3 against 45.1, and the old native protocol 39.0 against 35.7.
inline constexpr double kReadingMinTurnDegrees = 20.0;

/// The angle of a turn about +Y, in degrees within (−180, 180]: where +Z goes.
double turn_degrees(const Eigen::Matrix3f& rotation);

/// "as read", "turned 90°" (about +Y), "rolled 90°" (any other axis): for the line that says
/// which reading won.
std::string describe_turn(const Eigen::Matrix3f& rotation);

}  // namespace skinpose
