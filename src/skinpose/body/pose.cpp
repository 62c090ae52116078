#include "skinpose/body/pose.h"

#include <numbers>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/util/error.h"

namespace skinpose {

Pose Pose::rest(int joint_count) {
  Pose pose;
  pose.rotations.assign(static_cast<std::size_t>(joint_count), Eigen::Matrix3f::Identity());
  return pose;
}

Eigen::Matrix3f rotation_from_euler_degrees(const Eigen::Vector3f& degrees) {
  const Eigen::Vector3f radians = degrees * static_cast<float>(std::numbers::pi / 180.0);
  return (Eigen::AngleAxisf(radians.z(), Eigen::Vector3f::UnitZ()) * Eigen::AngleAxisf(radians.y(), Eigen::Vector3f::UnitY()) *
          Eigen::AngleAxisf(radians.x(), Eigen::Vector3f::UnitX()))
      .toRotationMatrix();
}

Pose mirrored(const Pose& pose, const Skeleton& skeleton) {
  const Eigen::Matrix3f flip = Eigen::Vector3f(-1, 1, 1).asDiagonal();
  Pose result = Pose::rest(pose.joint_count());
  for (int j = 0; j < pose.joint_count(); ++j) result.rotations[skeleton.mirrored(j)] = flip * pose.rotations[j] * flip;
  return result;
}

nlohmann::json pose_to_json(const Pose& pose) {
  nlohmann::json json = nlohmann::json::array();
  for (const Eigen::Matrix3f& rotation : pose.rotations) {
    const Eigen::AngleAxisf axis_angle(rotation);
    const Eigen::Vector3f vector = axis_angle.axis() * axis_angle.angle();
    json.push_back({vector.x(), vector.y(), vector.z()});
  }
  return json;
}

Pose pose_from_json(const nlohmann::json& json, int joint_count) {
  if (!json.is_array() || json.size() != static_cast<std::size_t>(joint_count)) {
    throw InvalidInputError(fmt::format("pose: expected {} axis-angle vectors", joint_count));
  }
  Pose pose = Pose::rest(joint_count);
  for (int j = 0; j < joint_count; ++j) {
    const auto& entry = json.at(static_cast<std::size_t>(j));
    if (!entry.is_array() || entry.size() != 3) throw InvalidInputError(fmt::format("pose: joint {} is not a 3-vector", j));
    const Eigen::Vector3f vector(entry[0].get<float>(), entry[1].get<float>(), entry[2].get<float>());
    if (!vector.allFinite()) throw InvalidInputError(fmt::format("pose: joint {} is not finite", j));
    const float angle = vector.norm();
    pose.rotations[j] = angle > 0.0f ? Eigen::AngleAxisf(angle, vector / angle).toRotationMatrix() : Eigen::Matrix3f::Identity();
  }
  return pose;
}

}  // namespace skinpose
