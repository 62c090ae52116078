# One library per stage of the data flow, so that the one-way dependencies between folders
# (docs/layout.md) are enforced by the linker, and code without LibTorch loads without it.

# util/: errors, file helpers. Uses nothing of ours.
add_library(skinpose_util
  util/atomic_file.cpp
  util/file_extension.cpp
  util/read_file.cpp)
target_include_directories(skinpose_util PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(skinpose_util PUBLIC fmt::fmt)
skinpose_enable_warnings(skinpose_util)

# mesh/: the Mesh type, file formats, topology, canonical frame.
add_library(skinpose_mesh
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
  mesh/weld.cpp)
target_link_libraries(skinpose_mesh
  PUBLIC skinpose_util Eigen3::Eigen
  PRIVATE TinyGLTF::TinyGLTF assimp::assimp nlohmann_json::nlohmann_json)
skinpose_enable_warnings(skinpose_mesh)

# runtime/: process-wide compute settings (threads) for LibTorch.
add_library(skinpose_runtime runtime/threads.cpp)
target_link_libraries(skinpose_runtime PUBLIC skinpose_util torch)
skinpose_enable_warnings(skinpose_runtime)

# Everything, for the command line and for users of the library.
add_library(skinpose INTERFACE)
target_link_libraries(skinpose INTERFACE skinpose_mesh skinpose_runtime)
