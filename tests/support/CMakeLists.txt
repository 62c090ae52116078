# Procedural fixtures shared by tests and benchmarks (no test framework in here).
add_library(skinpose_test_meshes STATIC test_meshes.cpp synthetic_smpl.cpp)
target_include_directories(skinpose_test_meshes PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(skinpose_test_meshes PUBLIC skinpose_body)
skinpose_enable_warnings(skinpose_test_meshes)
