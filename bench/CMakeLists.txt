# Google Benchmark targets: performance claims come from here, never from timed tests.
add_executable(skinpose_bench mesh_bench.cpp pair_bench.cpp)
target_link_libraries(skinpose_bench PRIVATE skinpose_test_meshes skinpose_data benchmark::benchmark)
skinpose_enable_warnings(skinpose_bench)
