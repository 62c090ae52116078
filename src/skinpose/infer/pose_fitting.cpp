#include "skinpose/infer/pose_fitting.h"

#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <fmt/format.h>

#include "skinpose/mesh/nearest_rotation.h"
#include "skinpose/util/error.h"

namespace skinpose {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

Eigen::Vector3d apply(const Eigen::Matrix4f& a, const Eigen::Vector3d& p) {
  return a.topLeftCorner<3, 3>().cast<double>() * p + a.topRightCorner<3, 1>().cast<double>();
}

/// in_subtree[j][k]: joint k is j or one of its descendants.
std::vector<std::vector<char>> subtree_table(const std::vector<int>& parents) {
  const std::size_t joints = parents.size();
  std::vector<std::vector<char>> table(joints, std::vector<char>(joints, 0));
  for (std::size_t k = 0; k < joints; ++k) {
    for (int j = static_cast<int>(k); j >= 0; j = parents[static_cast<std::size_t>(j)]) table[static_cast<std::size_t>(j)][k] = 1;
  }
  return table;
}

/// Influences a source vertex may have (rigs keep 4): the Jacobian's buffers are fixed.
constexpr Eigen::Index kMaxInfluences = 8;

void check_source(const PoseFitProblem& problem, const Transforms& transforms) {
  const auto joints = problem.parents.size();
  if (transforms.size() != joints || static_cast<std::size_t>(problem.source_rest.rows()) != joints) {
    throw InvalidInputError(fmt::format("pose fit: {} parents, {} transforms, {} joints", joints, transforms.size(), problem.source_rest.rows()));
  }
  if (problem.source_joints.rows() != problem.source.rows() || problem.source_weights.rows() != problem.source.rows()) {
    throw InvalidInputError("pose fit: source influences of another length than its vertices");
  }
  if (problem.source_joints.cols() > kMaxInfluences || problem.source_weights.cols() != problem.source_joints.cols()) {
    throw InvalidInputError(fmt::format("pose fit: {} influences a vertex; at most {}", problem.source_joints.cols(), kMaxInfluences));
  }
  for (std::size_t j = 0; j < joints; ++j) {
    if (problem.parents[j] >= static_cast<int>(j)) throw InvalidInputError("pose fit: parents must precede children");
  }
}

Eigen::MatrixXd skinned_points(const PoseFitProblem& problem, const Transforms& transforms) {
  const Eigen::Index vertices = problem.source.rows();
  Eigen::MatrixXd posed(vertices, 3);
  for (Eigen::Index v = 0; v < vertices; ++v) {
    const Eigen::Vector3d rest = problem.source.row(v).transpose().cast<double>();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (Eigen::Index k = 0; k < problem.source_joints.cols(); ++k) {
      const float w = problem.source_weights(v, k);
      if (w != 0.0f) p += w * apply(transforms[static_cast<std::size_t>(problem.source_joints(v, k))], rest);
    }
    posed.row(v) = p.transpose();
  }
  return posed;
}

Eigen::MatrixXd posed_joint_points(const PoseFitProblem& problem, const Transforms& transforms) {
  Eigen::MatrixXd posed(problem.source_rest.rows(), 3);
  for (Eigen::Index j = 0; j < posed.rows(); ++j) {
    posed.row(j) = apply(transforms[static_cast<std::size_t>(j)], problem.source_rest.row(j).transpose().cast<double>()).transpose();
  }
  return posed;
}

/// One nonzero 3×3 block of a vertex's Jacobian: the unknowns of joint `joint` (the root's
/// translation is joint J).
struct JacobianBlock {
  int joint;
  Eigen::Matrix3d block;
};

/// The nonzero blocks of d(posed vertex v)/d(increments), in joint order: a turn ω_j of joint
/// j's subtree about the posed joint moves v by ω_j × Σ_{k in subtree(j)} w_k (A_k v − c_j),
/// so only the joints above v's influences (and the translation) have one. `blocks` is
/// cleared first (a buffer, so that the fit's inner loop allocates nothing).
void vertex_jacobian_blocks(const PoseFitProblem& problem, const std::vector<std::vector<char>>& in_subtree, const Eigen::MatrixXd& posed_joints,
                            const Transforms& transforms, int v, std::vector<JacobianBlock>& blocks) {
  const auto joints = static_cast<int>(problem.parents.size());
  const Eigen::Vector3d rest = problem.source.row(v).transpose().cast<double>();
  std::array<std::pair<int, Eigen::Vector3d>, kMaxInfluences> influences;  // joint, weight × posed point
  std::array<double, kMaxInfluences> shares{};
  std::size_t count = 0;
  for (Eigen::Index k = 0; k < problem.source_joints.cols(); ++k) {
    const auto w = static_cast<double>(problem.source_weights(v, k));
    if (w == 0.0) continue;
    const int joint = problem.source_joints(v, k);
    influences[count] = {joint, w * apply(transforms[static_cast<std::size_t>(joint)], rest)};
    shares[count++] = w;
  }
  blocks.clear();
  for (int j = 0; j < joints; ++j) {
    Eigen::Vector3d lever = Eigen::Vector3d::Zero();
    bool touched = false;
    for (std::size_t i = 0; i < count; ++i) {
      if (!in_subtree[static_cast<std::size_t>(j)][static_cast<std::size_t>(influences[i].first)]) continue;
      lever += influences[i].second - shares[i] * posed_joints.row(j).transpose();
      touched = true;
    }
    if (touched) blocks.push_back({j, -skew(lever)});
  }
  blocks.push_back({joints, Eigen::Matrix3d::Identity()});
}

/// d(posed vertex v)/d(increments) [3, 3J+3], dense (vertex_jacobian_blocks).
Eigen::MatrixXd skinned_vertex_jacobian(const PoseFitProblem& problem, const std::vector<std::vector<char>>& in_subtree,
                                        const Eigen::MatrixXd& posed_joints, const Transforms& transforms, int v) {
  std::vector<JacobianBlock> blocks;
  vertex_jacobian_blocks(problem, in_subtree, posed_joints, transforms, v, blocks);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(3, 3 * static_cast<Eigen::Index>(problem.parents.size()) + 3);
  for (const JacobianBlock& b : blocks) jacobian.block<3, 3>(0, 3 * b.joint) = b.block;
  return jacobian;
}

void check(const PoseFitProblem& problem, const Transforms& transforms) {
  check_source(problem, transforms);
  if (static_cast<std::size_t>(problem.reference_joints.rows()) != problem.parents.size()) {
    throw InvalidInputError(fmt::format("pose fit: {} reference joints for {} parents", problem.reference_joints.rows(), problem.parents.size()));
  }
  if (problem.reference_parts.size() != static_cast<std::size_t>(problem.reference.rows())) {
    throw InvalidInputError("pose fit: reference parts of another length than its vertices");
  }
}

/// Everything the energy and its Jacobian need at one set of transforms.
class FitState {
 public:
  FitState(const PoseFitProblem& problem, const Transforms& start)
      : problem_(problem), joints_(static_cast<int>(problem.parents.size())), in_subtree_(subtree_table(problem.parents)) {
    // Source parts: each vertex's dominant joint.
    source_part_.resize(static_cast<std::size_t>(problem.source.rows()));
    source_members_.resize(static_cast<std::size_t>(joints_));
    for (Eigen::Index v = 0; v < problem.source.rows(); ++v) {
      Eigen::Index best = 0;
      problem.source_weights.row(v).maxCoeff(&best);
      source_part_[static_cast<std::size_t>(v)] = problem.source_joints(v, best);
      source_members_[static_cast<std::size_t>(source_part_[static_cast<std::size_t>(v)])].push_back(static_cast<int>(v));
    }
    // The reference, scaled to the source's skeleton and put at the start pose's root.
    double source_length = 0, reference_length = 0;
    for (int j = 1; j < joints_; ++j) {
      const int parent = problem.parents[static_cast<std::size_t>(j)];
      source_length += (problem.source_rest.row(j) - problem.source_rest.row(parent)).norm();
      reference_length += (problem.reference_joints.row(j) - problem.reference_joints.row(parent)).norm();
    }
    const double scale = reference_length > 1e-9 ? source_length / reference_length : 1.0;
    const Eigen::Vector3d reference_root = problem.reference_joints.row(0).transpose().cast<double>();
    const Eigen::Vector3d posed_root = apply(start[0], problem.source_rest.row(0).transpose().cast<double>());
    reference_.resize(problem.reference.rows(), 3);
    reference_members_.resize(static_cast<std::size_t>(joints_));
    for (Eigen::Index u = 0; u < problem.reference.rows(); ++u) {
      reference_.row(u) = (scale * (problem.reference.row(u).transpose().cast<double>() - reference_root) + posed_root).transpose();
      const int part = problem.reference_parts[static_cast<std::size_t>(u)];
      if (part < 0 || part >= joints_) throw InvalidInputError(fmt::format("pose fit: reference part {} is no joint", part));
      reference_members_[static_cast<std::size_t>(part)].push_back(static_cast<int>(u));
    }
    bone_directions_.resize(static_cast<std::size_t>(joints_), Eigen::Vector3d::Zero());
    for (int j = 1; j < joints_; ++j) {
      const Eigen::Vector3d bone =
          (problem.reference_joints.row(j) - problem.reference_joints.row(problem.parents[static_cast<std::size_t>(j)])).transpose().cast<double>();
      if (bone.norm() > 1e-9) bone_directions_[static_cast<std::size_t>(j)] = bone.normalized();
    }
  }

  int joints() const { return joints_; }
  int unknowns() const { return 3 * joints_ + 3; }
  const std::vector<std::vector<char>>& in_subtree() const { return in_subtree_; }

  /// The skinned source [V,3] and the posed joints [J,3] at `transforms`.
  void pose(const Transforms& transforms) {
    posed_ = skinned_points(problem_, transforms);
    posed_joints_ = posed_joint_points(problem_, transforms);
  }

  /// One residual of the surface term: posed source vertex `vertex` against a fixed point.
  struct Match {
    int vertex;
    Eigen::Vector3d target;
  };
  /// The candidate row of `points` nearest to `point` (brute force: a part has ~50 points).
  static int nearest(const Eigen::RowVector3d& point, const Eigen::MatrixXd& points, const std::vector<int>& candidates) {
    double best = std::numeric_limits<double>::infinity();
    int found = candidates.front();
    for (const int c : candidates) {
      const double d = (points.row(c) - point).squaredNorm();
      if (d < best) best = d, found = c;
    }
    return found;
  }

  /// Nearest points part by part, both ways, at the current pose.
  void match(std::vector<Match>& forward, std::vector<Match>& backward) const {
    forward.clear();
    backward.clear();
    for (int part = 0; part < joints_; ++part) {
      const auto& sources = source_members_[static_cast<std::size_t>(part)];
      const auto& references = reference_members_[static_cast<std::size_t>(part)];
      if (sources.empty() || references.empty()) continue;
      for (const int v : sources) forward.push_back({v, reference_.row(nearest(posed_.row(v), reference_, references)).transpose()});
      for (const int u : references) backward.push_back({nearest(reference_.row(u), posed_, sources), reference_.row(u).transpose()});
    }
  }

  /// Adds w·JᵀJ and w·Jᵀr of posed vertex `v`'s residual `r` to the normal equations, block by
  /// nonzero block of its Jacobian J (vertex_jacobian_blocks).
  void accumulate(int v, const Transforms& transforms, double w, const Eigen::Vector3d& r, Eigen::MatrixXd& normal, Eigen::VectorXd& gradient) const {
    vertex_jacobian_blocks(problem_, in_subtree_, posed_joints_, transforms, v, blocks_);
    for (const JacobianBlock& a : blocks_) {
      const Eigen::Matrix3d weighted = w * a.block.transpose();
      gradient.segment<3>(3 * a.joint) += weighted * r;
      for (const JacobianBlock& b : blocks_) normal.block<3, 3>(3 * a.joint, 3 * b.joint) += weighted * b.block;
    }
  }

  const Eigen::MatrixXd& posed() const { return posed_; }
  const Eigen::MatrixXd& posed_joints() const { return posed_joints_; }
  const Eigen::Vector3d& bone_direction(int joint) const { return bone_directions_[static_cast<std::size_t>(joint)]; }

 private:
  const PoseFitProblem& problem_;
  int joints_;
  std::vector<std::vector<char>> in_subtree_;
  std::vector<int> source_part_;
  std::vector<std::vector<int>> source_members_, reference_members_;
  Eigen::MatrixXd reference_;
  std::vector<Eigen::Vector3d> bone_directions_;
  Eigen::MatrixXd posed_, posed_joints_;
  mutable std::vector<JacobianBlock> blocks_;  // accumulate's buffer
};

double geman_mcclure(double squared, double scale2) { return scale2 * squared / (squared + scale2); }
double geman_mcclure_weight(double squared, double scale2) {
  const double t = scale2 / (squared + scale2);
  return t * t;  // IRLS weight: ρ'(r²)·2 normalised so that it is 1 at r = 0
}

/// Energy terms at the current pose; `turns` [3J] the accumulated increments (the prior).
double energy(const FitState& state, const std::vector<FitState::Match>& forward, const std::vector<FitState::Match>& backward,
              const Eigen::VectorXd& turns, const PoseFitProblem& problem, const PoseFitOptions& options) {
  const double scale2 = static_cast<double>(options.robust_scale) * options.robust_scale;
  double surface = 0;
  for (const auto* matches : {&forward, &backward}) {
    if (matches->empty()) continue;
    double sum = 0;
    for (const FitState::Match& m : *matches) sum += geman_mcclure((state.posed().row(m.vertex).transpose() - m.target).squaredNorm(), scale2);
    surface += sum / static_cast<double>(matches->size());
  }
  double bones = 0;
  const int joints = state.joints();
  for (int j = 1; j < joints; ++j) {
    const Eigen::Vector3d u = (state.posed_joints().row(j) - state.posed_joints().row(problem.parents[static_cast<std::size_t>(j)])).transpose();
    bones += (u - u.norm() * state.bone_direction(j)).squaredNorm();
  }
  bones /= std::max(joints - 1, 1);
  const double prior = turns.squaredNorm() / std::max(joints, 1);
  return surface + options.bone_weight * bones + options.prior_weight * prior;
}

}  // namespace

Transforms apply_increments(const PoseFitProblem& problem, const Transforms& transforms, const Eigen::VectorXd& step) {
  const int joints = static_cast<int>(problem.parents.size());
  if (step.size() != 3 * joints + 3) throw InvalidInputError(fmt::format("pose fit: {} increments for {} joints", step.size(), joints));
  const std::vector<std::vector<char>> in_subtree = subtree_table(problem.parents);
  Transforms out = transforms;
  for (int j = 0; j < joints; ++j) {
    const Eigen::Vector3d omega = step.segment<3>(3 * j);
    if (omega.squaredNorm() == 0.0) continue;
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
    const Eigen::Vector3d centre = apply(out[static_cast<std::size_t>(j)], problem.source_rest.row(j).transpose().cast<double>());
    Eigen::Matrix4d about = Eigen::Matrix4d::Identity();
    about.topLeftCorner<3, 3>() = turn;
    about.topRightCorner<3, 1>() = centre - turn * centre;
    for (int k = 0; k < joints; ++k) {
      if (in_subtree[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)]) out[static_cast<std::size_t>(k)] = (about * out[static_cast<std::size_t>(k)].cast<double>()).cast<float>();
    }
  }
  const Eigen::Vector3f translation = step.tail<3>().cast<float>();
  for (Eigen::Matrix4f& a : out) a.topRightCorner<3, 1>() += translation;
  return out;
}

Eigen::MatrixXd skinned_jacobian(const PoseFitProblem& problem, const Transforms& transforms) {
  check_source(problem, transforms);
  const std::vector<std::vector<char>> in_subtree = subtree_table(problem.parents);
  const Eigen::MatrixXd posed_joints = posed_joint_points(problem, transforms);
  Eigen::MatrixXd jacobian(3 * problem.source.rows(), 3 * static_cast<Eigen::Index>(problem.parents.size()) + 3);
  for (Eigen::Index v = 0; v < problem.source.rows(); ++v) {
    jacobian.middleRows(3 * v, 3) = skinned_vertex_jacobian(problem, in_subtree, posed_joints, transforms, static_cast<int>(v));
  }
  return jacobian;
}

double pose_fit_energy(const PoseFitProblem& problem, const Transforms& start, const Transforms& transforms, const PoseFitOptions& options) {
  check(problem, transforms);
  FitState state(problem, start);
  state.pose(transforms);
  std::vector<FitState::Match> forward, backward;
  state.match(forward, backward);
  // The prior of an arbitrary pair of transforms: each joint's relative rotation angle.
  Eigen::VectorXd turns = Eigen::VectorXd::Zero(3 * state.joints());
  for (int j = 0; j < state.joints(); ++j) {
    const Eigen::Matrix3d relative =
        transforms[static_cast<std::size_t>(j)].topLeftCorner<3, 3>().cast<double>() * start[static_cast<std::size_t>(j)].topLeftCorner<3, 3>().cast<double>().transpose();
    const Eigen::AngleAxisd angle_axis(relative);
    turns.segment<3>(3 * j) = angle_axis.angle() * angle_axis.axis();
  }
  return energy(state, forward, backward, turns, problem, options);
}

Transforms articulated(const Transforms& transforms, const JointPositions& rest, const std::vector<int>& parents) {
  Transforms out = transforms;
  for (std::size_t j = 0; j < transforms.size(); ++j) {
    // The nearest rotation: a blend-fitted transform need not be exactly rigid.
    const Eigen::Matrix3d rotation = nearest_rotation(transforms[j].topLeftCorner<3, 3>().cast<double>());
    const Eigen::Vector3d joint = rest.row(static_cast<Eigen::Index>(j)).transpose().cast<double>();
    const int parent = parents[j];
    const Eigen::Vector3d posed = parent < 0 ? apply(transforms[j], joint) : apply(out[static_cast<std::size_t>(parent)], joint);
    out[j].topLeftCorner<3, 3>() = rotation.cast<float>();
    out[j].topRightCorner<3, 1>() = (posed - rotation * joint).cast<float>();
  }
  return out;
}

namespace {

double mean_distance(const FitState& state, const std::vector<FitState::Match>& forward, const std::vector<FitState::Match>& backward) {
  double total = 0;
  int terms = 0;
  for (const auto* matches : {&forward, &backward}) {
    if (matches->empty()) continue;
    double sum = 0;
    for (const FitState::Match& m : *matches) sum += (state.posed().row(m.vertex).transpose() - m.target).norm();
    total += sum / static_cast<double>(matches->size());
    ++terms;
  }
  return terms > 0 ? total / terms : std::numeric_limits<double>::infinity();
}

}  // namespace

PoseFit fit_pose(const PoseFitProblem& problem, const Transforms& network_start, const PoseFitOptions& given) {
  check(problem, network_start);
  // Wide first (PoseFitOptions::wide_scale), then fine: `options` is what the step at hand uses.
  const int wide_steps = given.iterations / 2;
  PoseFitOptions options = given;
  if (wide_steps > 0) options.robust_scale *= given.wide_scale;
  const Transforms start = options.iterations > 0 ? articulated(network_start, problem.source_rest, problem.parents) : network_start;
  FitState state(problem, start);
  const int n = state.unknowns(), joints = state.joints();
  Transforms current = start;
  Eigen::VectorXd turns = Eigen::VectorXd::Zero(3 * joints);
  std::vector<FitState::Match> forward, backward;
  state.pose(current);
  state.match(forward, backward);
  double current_energy = energy(state, forward, backward, turns, problem, options);
  for (int iteration = 0; iteration < options.iterations; ++iteration) {  // none: the start's distance
    if (iteration == wide_steps && options.robust_scale != given.robust_scale) {
      options.robust_scale = given.robust_scale;
      current_energy = energy(state, forward, backward, turns, problem, options);
    }
    const double scale2 = static_cast<double>(options.robust_scale) * options.robust_scale;
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(n);
    // Surface: IRLS on the Geman-McClure cost, each direction a mean.
    for (const auto* matches : {&forward, &backward}) {
      if (matches->empty()) continue;
      const double share = 1.0 / static_cast<double>(matches->size());
      for (const FitState::Match& m : *matches) {
        const Eigen::Vector3d r = state.posed().row(m.vertex).transpose() - m.target;
        state.accumulate(m.vertex, current, share * geman_mcclure_weight(r.squaredNorm(), scale2), r, normal, gradient);
      }
    }
    // Bones: the posed bone against its length along the reference's direction.
    const double bone_share = options.bone_weight / std::max(joints - 1, 1);
    for (int j = 1; j < joints; ++j) {
      const int parent = problem.parents[static_cast<std::size_t>(j)];
      const Eigen::Vector3d u = (state.posed_joints().row(j) - state.posed_joints().row(parent)).transpose();
      const Eigen::Vector3d r = u - u.norm() * state.bone_direction(j);
      Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(3, n);
      for (int i = 0; i < joints; ++i) {
        if (state.in_subtree()[static_cast<std::size_t>(i)][static_cast<std::size_t>(parent)]) jacobian.block<3, 3>(0, 3 * i) = -skew(u);
      }
      normal.noalias() += bone_share * jacobian.transpose() * jacobian;
      gradient.noalias() += bone_share * jacobian.transpose() * r;
    }
    // Prior: the accumulated turn of each joint (its Jacobian is the identity, to first order).
    const double prior_share = options.prior_weight / std::max(joints, 1);
    normal.topLeftCorner(3 * joints, 3 * joints).diagonal().array() += prior_share;
    gradient.head(3 * joints) += prior_share * turns;

    double damping = options.damping;
    bool improved = false;
    for (int attempt = 0; attempt < 6 && !improved; ++attempt, damping *= 10) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal() += damping * normal.diagonal().cwiseMax(1e-9);
      const Eigen::VectorXd step = -damped.ldlt().solve(gradient);
      if (!step.allFinite()) break;
      const Transforms trial = apply_increments(problem, current, step);
      const Eigen::VectorXd trial_turns = turns + step.head(3 * joints);
      state.pose(trial);
      std::vector<FitState::Match> trial_forward, trial_backward;
      state.match(trial_forward, trial_backward);
      const double trial_energy = energy(state, trial_forward, trial_backward, trial_turns, problem, options);
      if (trial_energy < current_energy) {
        current = trial, turns = trial_turns, current_energy = trial_energy;
        forward = std::move(trial_forward), backward = std::move(trial_backward);
        improved = true;
      }
    }
    if (!improved) break;  // a local minimum at this damping range
    state.pose(current);
    if (iteration == 1 && mean_distance(state, forward, backward) > options.abandon_distance) break;
  }
  state.pose(current);
  state.match(forward, backward);
  return {current, mean_distance(state, forward, backward)};
}

PoseFit fit_pose_best_start(const PoseFitProblem& problem, const Transforms& start, const PoseFitOptions& options) {
  PoseFit best = fit_pose(problem, start, options);
  if (!options.also_from_rest || options.iterations == 0) return best;
  PoseFit from_rest = fit_pose(problem, Transforms(start.size(), Eigen::Matrix4f::Identity()), options);
  return from_rest.mean_distance < best.mean_distance ? from_rest : best;
}

}  // namespace skinpose
