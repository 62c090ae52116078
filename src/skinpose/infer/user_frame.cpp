#include "skinpose/infer/user_frame.h"

namespace skinpose {

Mesh to_canonical(const CanonicalFrame& frame, const Mesh& mesh) {
  Mesh out = mesh;
  out.skin.reset();
  out.vertices = to_canonical(frame, mesh.vertices);
  return out;
}

Rig from_canonical(const CanonicalFrame& frame, Rig rig) {
  rig.joints = from_canonical(frame, Vertices(rig.joints));
  return rig;
}

Transforms from_canonical(const CanonicalFrame& frame, const Transforms& transforms) {
  Eigen::Matrix4f forward = Eigen::Matrix4f::Identity(), back = Eigen::Matrix4f::Identity();
  forward.topLeftCorner<3, 3>() = frame.scale * frame.rotation;
  forward.topRightCorner<3, 1>() = -frame.scale * frame.rotation * frame.center;
  back.topLeftCorner<3, 3>() = frame.rotation.transpose() / frame.scale;
  back.topRightCorner<3, 1>() = frame.center;
  Transforms out;
  out.reserve(transforms.size());
  for (const Eigen::Matrix4f& a : transforms) out.push_back(back * a * forward);
  return out;
}

}  // namespace skinpose
