#include "skinpose/infer/lying.h"

#include <Eigen/Geometry>

namespace skinpose {

std::vector<Eigen::Matrix3f> upright_rolls(BodyPlan plan) {
  if (plan != BodyPlan::quadruped) return {};
  const Eigen::Vector3f axis = Eigen::Vector3f::UnitZ();
  const float quarter = static_cast<float>(EIGEN_PI / 2);
  return {Eigen::AngleAxisf(quarter, axis).toRotationMatrix(), Eigen::AngleAxisf(-quarter, axis).toRotationMatrix()};
}

}  // namespace skinpose
