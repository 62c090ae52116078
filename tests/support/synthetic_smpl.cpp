#include "support/synthetic_smpl.h"

#include <array>

#include "skinpose/body/skeleton.h"
#include "skinpose/util/random.h"

namespace skinpose::test {

std::map<std::string, NpyArray> synthetic_smpl_arrays() {
  constexpr int n = kSyntheticSmplVertices;
  const auto& parents = human_skeleton().joint_parents();
  const int J = human_skeleton().joint_count();
  // Rest joints of a rough T-shaped figure: each joint offset from its parent.
  std::vector<std::array<double, 3>> joint(static_cast<std::size_t>(J));
  const std::vector<std::array<double, 3>> offset = {{
      {0, 0.9, 0},   {0.1, -0.05, 0}, {-0.1, -0.05, 0}, {0, 0.1, 0},    {0, -0.4, 0},   {0, -0.4, 0},
      {0, 0.12, 0},  {0, -0.4, 0},    {0, -0.4, 0},     {0, 0.08, 0},   {0, -0.05, 0.12}, {0, -0.05, 0.12},
      {0, 0.2, 0},   {0.08, 0.12, 0}, {-0.08, 0.12, 0}, {0, 0.12, 0.03}, {0.1, 0, 0},   {-0.1, 0, 0},
      {0.26, 0, 0},  {-0.26, 0, 0},   {0.25, 0, 0},     {-0.25, 0, 0},  {0.08, 0, 0},   {-0.08, 0, 0}}};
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
  NpyArray& posedirs = arrays["posedirs"] = {{n, 3, (J - 1) * 9}, {}};
  for (int i = 0; i < n * 3 * (J - 1) * 9; ++i) posedirs.values.push_back(random.uniform(-0.002, 0.002));
  NpyArray& kintree = arrays["kintree_table"] = {{2, J}, {}};
  for (int j = 0; j < J; ++j) kintree.values.push_back(parents[j] < 0 ? 4294967295.0 : parents[j]);
  for (int j = 0; j < J; ++j) kintree.values.push_back(j);
  return arrays;
}

std::filesystem::path write_synthetic_smpl(const std::filesystem::path& path) {
  write_npz(path, synthetic_smpl_arrays());
  return path;
}

}  // namespace skinpose::test
