// Throughput of the mesh core on a 40k-vertex icosphere (a dense scanned character's size).
#include <benchmark/benchmark.h>

#include "skinpose/io/mesh_io.h"
#include "skinpose/io/ply_io.h"
#include "skinpose/mesh/topology.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

const Mesh& dense_mesh() {
  static const Mesh mesh = test::icosphere(6);  // 40962 vertices, 81920 triangles
  return mesh;
}

const test::ScratchDir& scratch() {
  static const test::ScratchDir dir;
  return dir;
}

void read_format(benchmark::State& state, const char* name) {
  const auto path = scratch().path(name);
  write_mesh(path, dense_mesh());
  for (auto _ : state) benchmark::DoNotOptimize(read_mesh(path));
  state.SetItemsProcessed(state.iterations() * dense_mesh().vertex_count());
}

void BM_ReadObj(benchmark::State& state) { read_format(state, "dense.obj"); }
void BM_ReadPlyBinary(benchmark::State& state) { read_format(state, "dense.ply"); }
void BM_ReadGlb(benchmark::State& state) { read_format(state, "dense.glb"); }

void BM_WriteObj(benchmark::State& state) {
  const auto path = scratch().path("written.obj");
  for (auto _ : state) write_mesh(path, dense_mesh());
  state.SetItemsProcessed(state.iterations() * dense_mesh().vertex_count());
}

void BM_VertexRings(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(vertex_rings(dense_mesh().vertex_count(), dense_mesh().triangles));
  state.SetItemsProcessed(state.iterations() * dense_mesh().vertex_count());
}

void BM_ConnectedComponents(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(connected_components(dense_mesh().vertex_count(), dense_mesh().triangles));
  state.SetItemsProcessed(state.iterations() * dense_mesh().vertex_count());
}

BENCHMARK(BM_ReadObj)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadPlyBinary)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadGlb)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteObj)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VertexRings)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ConnectedComponents)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace skinpose

BENCHMARK_MAIN();
