#include "support/synthetic_smpl.h"

#include <array>

#include "skinpose/rig/skeleton.h"
#include "skinpose/util/random.h"

namespace skinpose::test {

namespace {

/// An octahedron of radius 3 cm around each joint, the joints placed by `offset` from their
/// parents, weighted 0.7 to their joint and 0.3 to its parent.
std::map<std::string, NpyArray> skinned_octahedra(const std::vector<int>& parents, const std::vector<std::array<double, 3>>& offset, bool pose_directions) {
  const int J = static_cast<int>(parents.size());
  const int n = 6 * J;
  std::vector<std::array<double, 3>> joint(static_cast<std::size_t>(J));
  for (int j = 0; j < J; ++j) {
    for (int c = 0; c < 3; ++c) joint[j][c] = (parents[j] >= 0 ? joint[parents[j]][c] : 0.0) + offset[j][c];
  }
  const double corners[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};

  std::map<std::string, NpyArray> arrays;
  NpyArray& v_template = arrays["v_template"] = {{n, 3}, {}};
  NpyArray& weights = arrays["weights"] = {{n, J}, std::vector<double>(n * J, 0.0)};
  NpyArray& regressor = arrays["J_regressor"] = {{J, n}, std::vector<double>(J * n, 0.0)};
  NpyArray& f = arrays["f"] = {{J * 8, 3}, {}};
  for (int j = 0; j < J; ++j) {
    for (int k = 0; k < 6; ++k) {
      const int v = 6 * j + k;
      for (int c = 0; c < 3; ++c) v_template.values.push_back(joint[j][c] + 0.03 * corners[k][c]);
      if (parents[j] >= 0) {
        weights.values[v * J + j] = 0.7;
        weights.values[v * J + parents[j]] = 0.3;
      } else {
        weights.values[v * J + j] = 1.0;
      }
      regressor.values[j * n + v] = 1.0 / 6.0;
    }
    for (const auto& face : faces) {
      for (const int corner : face) f.values.push_back(6 * j + corner);
    }
  }
  Random random(2024);
  NpyArray& shapedirs = arrays["shapedirs"] = {{n, 3, kSyntheticSmplBetas}, {}};
  for (int i = 0; i < n * 3 * kSyntheticSmplBetas; ++i) shapedirs.values.push_back(random.uniform(-0.01, 0.01));
  if (pose_directions) {
    NpyArray& posedirs = arrays["posedirs"] = {{n, 3, (J - 1) * 9}, {}};
    for (int i = 0; i < n * 3 * (J - 1) * 9; ++i) posedirs.values.push_back(random.uniform(-0.002, 0.002));
  }
  NpyArray& kintree = arrays["kintree_table"] = {{2, J}, {}};
  for (int j = 0; j < J; ++j) kintree.values.push_back(parents[j] < 0 ? 4294967295.0 : parents[j]);
  for (int j = 0; j < J; ++j) kintree.values.push_back(j);
  return arrays;
}

}  // namespace

std::map<std::string, NpyArray> synthetic_smpl_arrays() {
  // Rest joints of a rough T-shaped figure: each joint offset from its parent.
  const std::vector<std::array<double, 3>> offset = {{
      {0, 0.9, 0},   {0.1, -0.05, 0}, {-0.1, -0.05, 0}, {0, 0.1, 0},    {0, -0.4, 0},   {0, -0.4, 0},
      {0, 0.12, 0},  {0, -0.4, 0},    {0, -0.4, 0},     {0, 0.08, 0},   {0, -0.05, 0.12}, {0, -0.05, 0.12},
      {0, 0.2, 0},   {0.08, 0.12, 0}, {-0.08, 0.12, 0}, {0, 0.12, 0.03}, {0.1, 0, 0},   {-0.1, 0, 0},
      {0.26, 0, 0},  {-0.26, 0, 0},   {0.25, 0, 0},     {-0.25, 0, 0},  {0.08, 0, 0},   {-0.08, 0, 0}}};
  return skinned_octahedra(human_skeleton().joint_parents(), offset, true);
}

std::map<std::string, NpyArray> synthetic_smal_arrays(bool sides_swapped) {
  // SMAL's 33-joint order in a Z-up file facing −X, so the character's left is −Y; with
  // `sides_swapped` the legs named left stand on the right.
  const double left = sides_swapped ? 0.12 : -0.12;
  std::vector<int> parents = {-1, 0, 1, 2, 3, 4, 5};
  std::vector<std::array<double, 3>> offset = {{0, 0, 0.6}, {-0.05, 0, 0}, {-0.05, 0, 0}, {-0.05, 0, 0}, {-0.05, 0, 0}, {-0.05, 0, 0}, {-0.05, 0, 0}};
  const auto leg = [&](int top, double side, std::array<double, 3> start) {
    for (int s = 0; s < 4; ++s) {
      parents.push_back(s == 0 ? top : static_cast<int>(parents.size()) - 1);
      offset.push_back(s == 0 ? std::array<double, 3>{start[0], side, start[2]} : std::array<double, 3>{0, 0, -0.14});
    }
  };
  leg(6, left, {0, 0, -0.05}), leg(6, -left, {0, 0, -0.05});
  parents.insert(parents.end(), {6, 15});                       // neck, head
  offset.insert(offset.end(), {{-0.1, 0, 0.1}, {-0.15, 0, 0.05}});
  leg(0, left, {0.02, 0, -0.05}), leg(0, -left, {0.02, 0, -0.05});
  for (int t = 0; t < 7; ++t) {
    parents.push_back(t == 0 ? 0 : static_cast<int>(parents.size()) - 1);
    offset.push_back({0.06, 0, -0.02});
  }
  parents.push_back(16);  // mouth
  offset.push_back({-0.08, 0, -0.04});
  return skinned_octahedra(parents, offset, false);
}

std::filesystem::path write_synthetic_smal(const std::filesystem::path& path, bool sides_swapped) {
  write_npz(path, synthetic_smal_arrays(sides_swapped));
  return path;
}

std::filesystem::path write_synthetic_smpl(const std::filesystem::path& path) {
  write_npz(path, synthetic_smpl_arrays());
  return path;
}

}  // namespace skinpose::test
