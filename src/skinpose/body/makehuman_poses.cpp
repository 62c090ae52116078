#include "skinpose/body/makehuman_poses.h"

#include <cmath>
#include <functional>
#include <map>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/body/makehuman_body.h"
#include "skinpose/rig/skeleton.h"
#include "skinpose/mesh/nearest_rotation.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

class RestFrames {
 public:
  explicit RestFrames(const MakeHumanData& data) : data_(data) {}

  const Eigen::Matrix3d& rotation(const std::string& bone) {
    const auto found = frames_.find(bone);
    if (found != frames_.end()) return found->second;
    const MakeHumanBone& b = data_.bone(bone);
    const Eigen::Vector3d y = (position(b.tail) - position(b.head)).normalized();
    const Eigen::Vector3d p1 = position(b.plane[0]), p2 = position(b.plane[1]), p3 = position(b.plane[2]);
    const Eigen::Vector3d normal = (p3 - p2).normalized().cross((p2 - p1).normalized()).normalized();
    const Eigen::Vector3d z = normal.cross(y).normalized();
    Eigen::Matrix3d frame;
    frame.col(0) = y.cross(z);
    frame.col(1) = y;
    frame.col(2) = z;
    return frames_[bone] = frame;
  }

 private:
  Eigen::Vector3d position(const std::string& joint) const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const auto& vertices = data_.joint_vertices(joint);
    for (const std::int32_t v : vertices) sum += data_.base_vertices().row(v).transpose().cast<double>();
    return sum / static_cast<double>(vertices.size());
  }

  const MakeHumanData& data_;
  std::map<std::string, Eigen::Matrix3d> frames_;
};

}  // namespace

const std::vector<std::string>& makehuman_pose_bones() {
  static const std::vector<std::string> bones = [] {
    std::vector<std::string> out;
    for (const auto& kept : makehuman_joint_mapping().kept_bones) out.push_back(kept[kept.size() / 2]);  // toe3-1, finger3-1
    return out;
  }();
  return bones;
}

Pose makehuman_pose_from_bvh(const MakeHumanData& data, const BvhFrame& frame) {
  std::map<std::string, Eigen::Matrix3d> local;  // P_b per bone named in the BVH
  for (const BvhJoint& joint : frame.joints) local[joint.name] = joint.rotation.cast<double>();
  RestFrames rest(data);
  std::map<std::string, Eigen::Matrix3d> global;  // rotation part of G_b
  std::function<const Eigen::Matrix3d&(const std::string&)> global_of = [&](const std::string& bone) -> const Eigen::Matrix3d& {
    const auto found = global.find(bone);
    if (found != global.end()) return found->second;
    const MakeHumanBone& b = data.bone(bone);
    const auto pose = local.find(bone);
    const Eigen::Matrix3d p = pose == local.end() ? Eigen::Matrix3d::Identity() : pose->second;
    Eigen::Matrix3d g = b.parent.empty() ? Eigen::Matrix3d(rest.rotation(bone) * p)
                                         : Eigen::Matrix3d(global_of(b.parent) * rest.rotation(b.parent).transpose() * rest.rotation(bone) * p);
    return global[bone] = g;
  };
  std::vector<Eigen::Matrix3d> world(static_cast<std::size_t>(human_skeleton().joint_count()));
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    const std::string& bone = makehuman_pose_bones()[j];
    world[j] = global_of(bone) * rest.rotation(bone).transpose();
  }
  // Keep the body upright: the pelvis keeps only its heading (yaw about +Y); every other
  // joint keeps its rotation relative to its parent.
  const Eigen::Vector3d forward = world[0] * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d heading = std::hypot(forward.x(), forward.z()) > 1e-3 ? forward : Eigen::Vector3d(world[0] * Eigen::Vector3d::UnitY());
  const Eigen::Matrix3d upright = Eigen::AngleAxisd(std::atan2(heading.x(), heading.z()), Eigen::Vector3d::UnitY()).toRotationMatrix();
  Pose pose = Pose::rest(human_skeleton());
  for (int j = 0; j < human_skeleton().joint_count(); ++j) {
    const int parent = human_skeleton().parent(j);
    if (parent < 0) {
      pose.rotations[j] = upright.cast<float>();
      continue;
    }
    const Eigen::Matrix3d relative = parent < 0 ? world[j] : Eigen::Matrix3d(world[parent].transpose() * world[j]);
    // Re-orthonormalise: the product of many float rotations drifts a little.
    pose.rotations[j] = nearest_rotation(relative).cast<float>();
  }
  return pose;
}

std::vector<Pose> makehuman_pose_library(const MakeHumanData& data) {
  std::vector<Pose> poses;
  for (const auto& path : data.pose_files()) poses.push_back(makehuman_pose_from_bvh(data, read_bvh(path)));
  return poses;
}

}  // namespace skinpose
