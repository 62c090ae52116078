#pragma once
/// \file lying.h
/// Bodies lying on their side. The networks learnt four-legged bodies standing, within a few
/// degrees of upright (one training pose in 25 lies on its side), and they rig a lying one
/// worst: its parts come out wrong, and the test-time fit cannot mend a wrong
/// correspondence. Rolled a quarter turn about its length, such a body stands. So transfer
/// also rigs the reference, and the source, rolled each way, poses the source like each
/// copy, and keeps the copies whose fit explains the reference best (pose_transfer.h;
/// docs/inference.md, "Lying bodies"). A standing body keeps its own rig: a rolled copy is
/// kept only where it fits clearly better (kRollMargin).
///
/// People are not rolled: the human model learnt lying bodies (one anatomical class in six),
/// and on native tuning pairs the copies pitched upright changed 2 of 60 pairs, both for the
/// worse, at twice the time.

#include <vector>

#include <Eigen/Core>

#include "skinpose/infer/body_plan.h"

namespace skinpose {

/// The quarter turns, each way, about the networks' front axis (+Z), a four-legged body's
/// length within the ±45° the networks face: none for a person.
std::vector<Eigen::Matrix3f> upright_rolls(BodyPlan plan);

/// A rolled copy is kept where its fit's mean distance is below this share of the copy kept
/// before it (the one as read, or the other roll).
inline constexpr double kRollMargin = 0.8;

}  // namespace skinpose
