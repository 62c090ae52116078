#include "skinpose/infer/readings.h"

#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace skinpose {

std::optional<Eigen::Matrix3f> facing_turn(const NetworkRig& rig, const Skeleton& skeleton) {
  Eigen::Vector3f axis = Eigen::Vector3f::Zero();
  int pairs = 0;
  for (const char* part : {"hip", "shoulder"}) {
    const std::optional<int> left = skeleton.find(fmt::format("left_{}", part)), right = skeleton.find(fmt::format("right_{}", part));
    if (!left || !right) continue;
    axis += (rig.joints.row(*left) - rig.joints.row(*right)).transpose().normalized();
    ++pairs;
  }
  if (pairs == 0) return std::nullopt;
  const float level = std::hypot(axis.x(), axis.z());
  // Level within 45° of the axis's length: past that, which way it points says little.
  if (!(level > 0.7f * axis.norm())) return std::nullopt;
  // A turn by θ about +Y takes (x, z) to (x cos θ + z sin θ, z cos θ − x sin θ): on +X for
  // θ = atan2(z, x).
  const float angle = std::atan2(axis.z(), axis.x());
  return Eigen::AngleAxisf(angle, Eigen::Vector3f::UnitY()).toRotationMatrix();
}

std::vector<Eigen::Matrix3f> reading_turns(const NetworkRig& as_read, const Skeleton& skeleton) {
  const std::optional<Eigen::Matrix3f> turn = facing_turn(as_read, skeleton);
  if (!turn) return {};
  // Facing the front and turned round; whichever is the mesh as read already is not read again.
  std::vector<Eigen::Matrix3f> turns;
  for (const Eigen::Matrix3f& candidate : {*turn, Eigen::Matrix3f(Eigen::AngleAxisf(static_cast<float>(EIGEN_PI), Eigen::Vector3f::UnitY()) * *turn)}) {
    if (std::abs(turn_degrees(candidate)) > kReadingMinTurnDegrees) turns.push_back(candidate);
  }
  return turns;
}

bool faces_the_front(const NetworkRig& rig, const Skeleton& skeleton) {
  const std::optional<Eigen::Matrix3f> turn = facing_turn(rig, skeleton);
  return turn && std::abs(turn_degrees(*turn)) <= 45.0;
}

double turn_degrees(const Eigen::Matrix3f& rotation) {
  const Eigen::Vector3f front = rotation * Eigen::Vector3f::UnitZ();
  return std::atan2(front.x(), front.z()) * 180.0 / EIGEN_PI;
}

std::string describe_turn(const Eigen::Matrix3f& rotation) {
  const Eigen::AngleAxisf turn(rotation);
  const double degrees = turn.angle() * 180.0 / EIGEN_PI;
  if (degrees < 0.5) return "as read";
  if (std::abs(turn.axis().y()) > 0.99f) return fmt::format("turned {:.0f}°", turn_degrees(rotation));
  return fmt::format("rolled {:.0f}°", degrees);
}

}  // namespace skinpose
