# Google Benchmark targets: performance claims come from here, never from timed tests.
add_executable(skinpose_bench mesh_bench.cpp pair_bench.cpp)
target_link_libraries(skinpose_bench PRIVATE skinpose_test_meshes skinpose_data benchmark::benchmark)
skinpose_enable_warnings(skinpose_bench)

# The networks: a separate binary, so the mesh and data benchmarks need no LibTorch.
add_executable(skinpose_nn_bench nn_bench.cpp)
target_link_libraries(skinpose_nn_bench PRIVATE skinpose_test_meshes skinpose_nn skinpose_runtime skinpose_train benchmark::benchmark benchmark::benchmark_main)
skinpose_enable_warnings(skinpose_nn_bench)
