# The skinpose library: one folder per stage of the data flow (see docs/layout.md).
add_library(skinpose
  util/atomic_file.cpp
  util/file_extension.cpp
  util/read_file.cpp
  util/threads.cpp
  mesh/assimp_io.cpp
  mesh/canonical_frame.cpp
  mesh/geometry.cpp
  mesh/gltf_io.cpp
  mesh/mesh_info.cpp
  mesh/mesh_io.cpp
  mesh/obj_io.cpp
  mesh/off_io.cpp
  mesh/ply_io.cpp
  mesh/text_lines.cpp
  mesh/topology.cpp
  mesh/triangulate.cpp
  mesh/validate.cpp
  mesh/weld.cpp
)
target_include_directories(skinpose PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skinpose
  PUBLIC Eigen3::Eigen torch fmt::fmt
  PRIVATE TinyGLTF::TinyGLTF assimp::assimp nlohmann_json::nlohmann_json)
skinpose_enable_warnings(skinpose)
