# One library per stage of the data flow, so that the one-way dependencies between folders
# (docs/layout.md) are enforced by the linker, and code without LibTorch loads without it.

# util/: errors, file helpers. Uses nothing of ours.
add_library(skinpose_util
  util/allocator.cpp
  util/atomic_file.cpp
  util/file_extension.cpp
  util/folder_listing.cpp
  util/gzip_file.cpp
  util/install_layout.cpp
  util/isolated_call.cpp
  util/json_file.cpp
  util/notice.cpp
  util/npz.cpp
  util/zip_archive.cpp
  util/parallel_for.cpp
  util/printable_text.cpp
  util/progress_bar.cpp
  util/read_file.cpp
  util/thread_count.cpp)
# version.h is configured from the project's version into the build tree's include/.
configure_file(version.h.in ${PROJECT_BINARY_DIR}/include/skinpose/version.h @ONLY)
target_include_directories(skinpose_util PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(skinpose_util PUBLIC fmt::fmt Threads::Threads nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB PkgConfig::LIBZIP)
skinpose_enable_warnings(skinpose_util)

# mesh/: the Mesh type and its geometry: topology, canonical frame, welding, simplification, isosurfaces, bone weights, the rig.
add_library(skinpose_mesh
  mesh/bone_weights.cpp
  mesh/canonical_frame.cpp
  mesh/geometry.cpp
  mesh/hidden_parts.cpp
  mesh/isosurface.cpp
  mesh/joint_names.cpp
  mesh/layer_weights.cpp
  mesh/mesh_info.cpp
  mesh/mesh_parts.cpp
  mesh/nearest_rotation.cpp
  mesh/orientation.cpp
  mesh/point_grid.cpp
  mesh/rig.cpp
  mesh/simplify.cpp
  mesh/subdivide.cpp
  mesh/subset_interpolation.cpp
  mesh/surface_samples.cpp
  mesh/tear_repair.cpp
  mesh/topology.cpp
  mesh/triangulate.cpp
  mesh/validate.cpp
  mesh/weight_diffusion.cpp
  mesh/weight_support.cpp
  mesh/weld.cpp)
target_link_libraries(skinpose_mesh
  PUBLIC skinpose_util Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json meshoptimizer::meshoptimizer)
skinpose_enable_warnings(skinpose_mesh)

# io/: the file formats: OBJ, PLY, OFF, glTF (scenes, skins, animation playback), assimp.
add_library(skinpose_io
  io/animation.cpp
  io/assimp_animation.cpp
  io/assimp_io.cpp
  io/assimp_scene.cpp
  io/gltf_animation.cpp
  io/gltf_document.cpp
  io/gltf_io.cpp
  io/mesh_bytes.cpp
  io/mesh_io.cpp
  io/obj_io.cpp
  io/off_io.cpp
  io/ply_io.cpp
  io/text_lines.cpp
  io/zero_ad_io.cpp
  io/zero_ad_skeleton.cpp)
target_link_libraries(skinpose_io
  PUBLIC skinpose_mesh
  PRIVATE TinyGLTF::TinyGLTF assimp::assimp)
skinpose_enable_warnings(skinpose_io)

# rig/: the kinematics every rig and transfer shares: the skeleton as data, LBS, bone
# alignment and the skinning fit. Below the body models, so inference links none of them.
add_library(skinpose_rig
  rig/bone_alignment.cpp
  rig/human_bones.cpp
  rig/lbs.cpp
  rig/skeleton.cpp
  rig/skinning_fit.cpp)
target_link_libraries(skinpose_rig PUBLIC skinpose_mesh nlohmann_json::nlohmann_json)
skinpose_enable_warnings(skinpose_rig)

# body/: the body models (MakeHuman, SMPL, SMAL, the procedural quadruped), poses and their samplers.
add_library(skinpose_body
  body/body_model.cpp
  body/bvh.cpp
  body/anatomical_poses.cpp
  body/makehuman_body.cpp
  body/makehuman_data.cpp
  body/makehuman_native_skinning.cpp
  body/makehuman_poses.cpp
  body/mocap_poses.cpp
  body/makehuman_rig_files.cpp
  body/makehuman_shape.cpp
  body/makehuman_target.cpp
  body/pose.cpp
  body/pose_sampler.cpp
  body/proportions.cpp
  body/quadruped_body.cpp
  body/quadruped_poses.cpp
  body/quadruped_skeleton.cpp
  body/artist_body.cpp
  body/box_figure.cpp
  body/smpl_body.cpp)
target_link_libraries(skinpose_body PUBLIC skinpose_io skinpose_rig nlohmann_json::nlohmann_json)
skinpose_enable_warnings(skinpose_body)

# data/: training pairs and data sets on disk.
add_library(skinpose_data
  data/generator_settings.cpp
  data/pair_dataset.cpp
  data/pair_generator.cpp)
target_link_libraries(skinpose_data PUBLIC skinpose_body)
skinpose_enable_warnings(skinpose_data)

# forward/: the networks' forward pass without LibTorch (Eigen) and the model file: what
# inference runs. Uses rig/ for the skeleton-LBS prior (bone alignment), and no body model.
add_library(skinpose_forward
  forward/blas_gemm.cpp
  forward/dense_layer.cpp
  forward/edge_conv_layer.cpp
  forward/feature_knn.cpp
  forward/forward_networks.cpp
  forward/model_file.cpp
  forward/network_config.cpp
  forward/network_input.cpp
  forward/skinning_layers.cpp)
# The system BLAS is opened when the networks first run (forward/blas_gemm.cpp), not linked.
target_link_libraries(skinpose_forward PUBLIC skinpose_rig nlohmann_json::nlohmann_json PRIVATE ${CMAKE_DL_LIBS})
skinpose_enable_warnings(skinpose_forward)

# nn/: the networks (LibTorch). Uses mesh/ only for topology as tensors.
add_library(skinpose_nn
  nn/edge_conv.cpp
  nn/gather_max.cpp
  nn/gk_edge_conv.cpp
  nn/knn.cpp
  nn/mesh_topology.cpp
  nn/rigging_net.cpp
  nn/skeleton_edge_conv.cpp
  nn/skeleton_prior.cpp
  nn/skinning_pool.cpp
  nn/skinpose_model.cpp
  nn/sparse_softmax.cpp
  nn/tensor_fingerprint.cpp
  nn/torch_networks.cpp
  nn/transfer_net.cpp)
target_link_libraries(skinpose_nn PUBLIC skinpose_forward torch nlohmann_json::nlohmann_json)
skinpose_enable_warnings(skinpose_nn)

# train/: losses, the three stages, checkpoints, data-parallel training.
add_library(skinpose_train
  train/batch_prefetcher.cpp
  train/checkpoint.cpp
  train/cosine_schedule.cpp
  train/data_parallel.cpp
  train/losses.cpp
  train/trainer.cpp
  train/training_recipe.cpp
  train/training_batch.cpp
  train/training_log.cpp
  train/training_step.cpp)
target_link_libraries(skinpose_train PUBLIC skinpose_nn skinpose_data)
# c10d's backends are compiled into libtorch; their headers need gloo's (libgloo-dev) and the
# macros LibTorch was built with. NCCL comes with a CUDA LibTorch.
find_path(SKINPOSE_GLOO_INCLUDE_DIR gloo/algorithm.h HINTS ${TORCH_INSTALL_PREFIX}/include)
if(SKINPOSE_GLOO_INCLUDE_DIR)
  target_include_directories(skinpose_train PRIVATE ${SKINPOSE_GLOO_INCLUDE_DIR})
  set_property(SOURCE train/data_parallel.cpp APPEND PROPERTY COMPILE_DEFINITIONS USE_C10D_GLOO SKINPOSE_WITH_GLOO)
endif()
if(TORCH_CUDA_LIBRARIES)
  set_property(SOURCE train/data_parallel.cpp APPEND PROPERTY COMPILE_DEFINITIONS USE_C10D_NCCL SKINPOSE_WITH_NCCL)
endif()
if(NOT SKINPOSE_GLOO_INCLUDE_DIR AND NOT TORCH_CUDA_LIBRARIES)
  message(WARNING "gloo headers not found (Debian: libgloo-dev): training runs in one process only")
endif()
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE SKINPOSE_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SKINPOSE_GIT_REVISION)
  set(SKINPOSE_GIT_REVISION "unknown")
endif()
target_compile_definitions(skinpose_train PRIVATE SKINPOSE_GIT_REVISION="${SKINPOSE_GIT_REVISION}")
skinpose_enable_warnings(skinpose_train)

# infer/: the networks on a user's meshes: network resolution and back, rigs, pose transfer.
# Through forward/pose_networks.h, so it runs without LibTorch.
add_library(skinpose_infer
  infer/body_plan.cpp
  infer/network_mesh.cpp
  infer/facing.cpp
  infer/prepared_mesh.cpp
  infer/skeleton_rig.cpp
  infer/lying.cpp
  infer/pose_fitting.cpp
  infer/pose_transfer.cpp
  infer/readings.cpp
  infer/rig_prediction.cpp
  infer/sequence_transfer.cpp
  infer/skin_animation.cpp
  infer/user_frame.cpp)
target_link_libraries(skinpose_infer PUBLIC skinpose_forward skinpose_rig skinpose_io)
skinpose_enable_warnings(skinpose_infer)

# eval/: docs/design.md §6 metrics, the report of every method on generated pairs, the real-character benchmark.
add_library(skinpose_eval
  eval/animated_character.cpp
  eval/cross_characters.cpp
  eval/evaluation.cpp
  eval/limb_directions.cpp
  eval/metrics.cpp
  eval/part_integrity.cpp
  eval/real_characters.cpp)
target_link_libraries(skinpose_eval PUBLIC skinpose_infer skinpose_data skinpose_nn nlohmann_json::nlohmann_json)
skinpose_enable_warnings(skinpose_eval)

# serve/: `skinpose serve`, the HTTP server that keeps the model loaded (cpp-httplib).
add_library(skinpose_serve serve/pose_server.cpp)
target_link_libraries(skinpose_serve PUBLIC skinpose_infer PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
skinpose_enable_warnings(skinpose_serve)

# render/: PNG pictures of meshes, and line charts.
add_library(skinpose_render
  render/bitmap_font.cpp
  render/image.cpp
  render/line_plot.cpp
  render/mesh_renderer.cpp)
target_link_libraries(skinpose_render PUBLIC skinpose_io)
skinpose_enable_warnings(skinpose_render)

# runtime/: process-wide compute settings (threads) for LibTorch.
add_library(skinpose_runtime runtime/threads.cpp)
target_link_libraries(skinpose_runtime PUBLIC skinpose_util torch)
skinpose_enable_warnings(skinpose_runtime)

# What users of the installed library link (cmake/SkinposeInstall.cmake exports them):
# skinpose::skinpose, inference without LibTorch (mesh I/O, rig, transfer, sequences), and
# skinpose::training, the networks in LibTorch and their training.
add_library(skinpose_inference INTERFACE)
target_link_libraries(skinpose_inference INTERFACE skinpose_infer)
add_library(skinpose_training INTERFACE)
target_link_libraries(skinpose_training INTERFACE skinpose_train skinpose_runtime)
