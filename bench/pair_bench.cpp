// Pair generation throughput and the detail kept at each network resolution, on the
// MakeHuman data in ../shared (or $SKINPOSE_MAKEHUMAN). Run: ./build/bench/skinpose_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "skinpose/body/body_model.h"
#include "skinpose/body/makehuman_body.h"
#include "skinpose/data/pair_generator.h"
#include "skinpose/mesh/simplify.h"

namespace skinpose {
namespace {

std::shared_ptr<const BodyModel> makehuman_at(int vertices) {
  const std::filesystem::path directory = MakeHumanData::default_directory();
  if (!std::filesystem::exists(directory / "mesh" / "base.obj")) return nullptr;
  return open_body_model("makehuman", vertices);
}

void BM_GeneratePairs(benchmark::State& state) {
  static const std::shared_ptr<const BodyModel> body = makehuman_at(kDefaultNetworkVertexCount);
  if (!body) return state.SkipWithError("MakeHuman data not found (set SKINPOSE_MAKEHUMAN)");
  const PairGenerator generator(body);
  const int threads = static_cast<int>(state.range(0));
  const int batch = 16 * threads;
  std::uint64_t first = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(generator.generate_batch(1, first, batch, threads));
    first += static_cast<std::uint64_t>(batch);
  }
  state.SetItemsProcessed(state.iterations() * batch);
  state.counters["vertices"] = body->vertex_count();
}
BENCHMARK(BM_GeneratePairs)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Ericson, Real-Time Collision Detection §5.1.5: the closest point by Voronoi region.
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denominator = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denominator) + ac * (vc * denominator))).norm();
}

/// How far the full-resolution body lies from the simplified one (mm), and how long the
/// simplified body takes to make a pair: the trade-off behind kDefaultNetworkVertexCount.
void BM_NetworkResolution(benchmark::State& state) {
  static const std::shared_ptr<const BodyModel> full = makehuman_at(0);
  if (!full) return state.SkipWithError("MakeHuman data not found (set SKINPOSE_MAKEHUMAN)");
  const int vertices = static_cast<int>(state.range(0));
  const std::shared_ptr<const BodyModel> body = makehuman_at(vertices);
  const auto& makehuman = dynamic_cast<const MakeHumanBody&>(*body);
  const ShapedBody reference = full->shaped(std::vector<float>(dynamic_cast<const MakeHumanBody&>(*full).shape_space().default_shape()));
  const ShapedBody simplified = body->shaped(makehuman.shape_space().default_shape());
  double sum = 0.0, worst = 0.0;
  for (Eigen::Index v = 0; v < reference.vertices.rows(); ++v) {
    const Eigen::Vector3d p = reference.vertices.row(v).transpose().cast<double>();
    double best = 1e9;
    for (Eigen::Index f = 0; f < body->triangles().rows(); ++f) {
      const auto t = body->triangles().row(f);
      best = std::min(best, point_triangle_distance(p, simplified.vertices.row(t(0)).transpose().cast<double>(),
                                                    simplified.vertices.row(t(1)).transpose().cast<double>(),
                                                    simplified.vertices.row(t(2)).transpose().cast<double>()));
    }
    sum += best;
    worst = std::max(worst, best);
  }
  const PairGenerator generator(body);
  std::uint64_t index = 0;
  for (auto _ : state) benchmark::DoNotOptimize(generator.generate(1, index++));
  state.counters["vertices"] = body->vertex_count();
  state.counters["mean_mm"] = 1000.0 * sum / static_cast<double>(reference.vertices.rows());
  state.counters["max_mm"] = 1000.0 * worst;
}
BENCHMARK(BM_NetworkResolution)->Arg(1000)->Arg(1500)->Arg(2000)->Arg(3000)->Arg(4000)->Unit(benchmark::kMillisecond)->Iterations(50);

}  // namespace
}  // namespace skinpose
