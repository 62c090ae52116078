include(GoogleTest)


# One executable per source folder keeps link time low; ctest sees every test.
function(skinpose_add_tests name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE skinpose_test_meshes GTest::gtest_main)
  skinpose_enable_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  set_property(GLOBAL APPEND PROPERTY skinpose_test_executables ${name})
endfunction()

skinpose_add_tests(util_tests util/atomic_file_test.cpp util/isolated_call_test.cpp util/json_file_test.cpp util/npz_test.cpp util/printable_text_test.cpp util/random_test.cpp)

skinpose_add_tests(runtime_tests runtime/threads_test.cpp)
target_link_libraries(runtime_tests PRIVATE skinpose_runtime)

skinpose_add_tests(mesh_tests
  mesh/bone_weights_test.cpp
  mesh/canonical_frame_test.cpp
  mesh/canonical_frame_units_test.cpp
  mesh/geometry_test.cpp
  mesh/hidden_parts_test.cpp
  mesh/isosurface_test.cpp
  mesh/layer_weights_test.cpp
  mesh/mesh_info_test.cpp
  mesh/orientation_test.cpp
  mesh/rig_test.cpp
  mesh/simplify_test.cpp
  mesh/subdivide_test.cpp
  mesh/tear_repair_test.cpp
  mesh/subset_interpolation_test.cpp
  mesh/topology_test.cpp
  mesh/validate_test.cpp
  mesh/weight_diffusion_test.cpp
  mesh/weight_support_test.cpp
  mesh/weld_test.cpp)
target_link_libraries(mesh_tests PRIVATE nlohmann_json::nlohmann_json)

skinpose_add_tests(io_tests
  io/assimp_animation_test.cpp
  io/assimp_io_test.cpp
  io/gltf_animation_test.cpp
  io/gltf_io_test.cpp
  io/makehuman_mesh_test.cpp
  io/mesh_bytes_test.cpp
  io/mesh_io_test.cpp
  io/obj_io_test.cpp
  io/off_io_test.cpp
  io/ply_io_test.cpp
  io/zero_ad_io_test.cpp)
target_link_libraries(io_tests PRIVATE assimp::assimp TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
# Tests that need MakeHuman data read it from $SKINPOSE_MAKEHUMAN, else from beside the repo.
target_compile_definitions(io_tests PRIVATE SKINPOSE_DEFAULT_MAKEHUMAN="${PROJECT_SOURCE_DIR}/../shared/data/makehuman")

skinpose_add_tests(body_tests
  body/bone_alignment_test.cpp
  rig/human_bones_test.cpp
  body/artist_body_test.cpp
  body/box_figure_test.cpp
  body/bvh_test.cpp
  body/lbs_test.cpp
  body/anatomical_poses_test.cpp
  body/makehuman_body_test.cpp
  body/makehuman_rig_files_test.cpp
  body/proportions_test.cpp
  body/quadruped_test.cpp
  body/makehuman_native_skinning_test.cpp
  body/makehuman_shape_test.cpp
  body/mocap_poses_test.cpp
  body/pose_test.cpp
  body/skeleton_test.cpp
  body/skinning_fit_test.cpp
  body/smpl_body_test.cpp)
target_compile_definitions(body_tests PRIVATE SKINPOSE_DEFAULT_MAKEHUMAN="${PROJECT_SOURCE_DIR}/../shared/data/makehuman"
                                              SKINPOSE_DEFAULT_MOCAP="${PROJECT_SOURCE_DIR}/../shared/data/mocap")

skinpose_add_tests(data_tests
  data/native_protocol_test.cpp
  data/pair_dataset_test.cpp
  data/pair_generator_test.cpp)
target_link_libraries(data_tests PRIVATE skinpose_data nlohmann_json::nlohmann_json)
target_compile_definitions(data_tests PRIVATE SKINPOSE_DEFAULT_MAKEHUMAN="${PROJECT_SOURCE_DIR}/../shared/data/makehuman")

skinpose_add_tests(nn_tests
  nn/layers_test.cpp
  nn/skeleton_prior_test.cpp
  nn/skinpose_model_test.cpp)
target_link_libraries(nn_tests PRIVATE skinpose_nn)

# The forward pass without LibTorch, tested against LibTorch's on the same weights.
skinpose_add_tests(forward_tests forward/forward_networks_test.cpp forward/model_file_test.cpp)
target_link_libraries(forward_tests PRIVATE skinpose_nn skinpose_infer skinpose_data)
target_compile_definitions(forward_tests PRIVATE SKINPOSE_DEFAULT_MAKEHUMAN="${PROJECT_SOURCE_DIR}/../shared/data/makehuman"
                                                 SKINPOSE_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/skinpose.pt")

skinpose_add_tests(infer_tests infer/body_plan_test.cpp infer/facing_test.cpp infer/lying_test.cpp infer/pose_fitting_test.cpp infer/pose_transfer_test.cpp infer/readings_test.cpp infer/skeleton_rig_test.cpp infer/sequence_transfer_test.cpp infer/skin_animation_test.cpp)
target_link_libraries(infer_tests PRIVATE skinpose_infer skinpose_nn)  # LibTorch to initialise the tiny networks' weights
target_compile_definitions(infer_tests PRIVATE SKINPOSE_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/skinpose.pt")

skinpose_add_tests(eval_tests eval/cross_characters_test.cpp eval/evaluation_test.cpp eval/facing_test.cpp eval/limb_directions_test.cpp eval/metrics_test.cpp eval/part_integrity_test.cpp eval/real_characters_test.cpp eval/resolution_sweep_test.cpp
                    eval/self_pair_test.cpp)
target_link_libraries(eval_tests PRIVATE skinpose_eval)
target_compile_definitions(eval_tests PRIVATE SKINPOSE_DEFAULT_MAKEHUMAN="${PROJECT_SOURCE_DIR}/../shared/data/makehuman"
                                              SKINPOSE_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/skinpose.pt")

skinpose_add_tests(train_tests train/checkpoint_test.cpp train/trainer_test.cpp train/distributed_training_test.cpp train/training_recipe_test.cpp)
target_link_libraries(train_tests PRIVATE skinpose_train)
# The other ranks of the distributed tests run as processes of their own.
add_executable(distributed_training_worker train/distributed_training_worker.cpp)
target_link_libraries(distributed_training_worker PRIVATE skinpose_train skinpose_test_meshes)
skinpose_enable_warnings(distributed_training_worker)
target_compile_definitions(train_tests PRIVATE SKINPOSE_DISTRIBUTED_WORKER_PATH="$<TARGET_FILE:distributed_training_worker>")
add_dependencies(train_tests distributed_training_worker)

skinpose_add_tests(serve_tests serve/pose_server_test.cpp)
target_link_libraries(serve_tests PRIVATE skinpose_serve PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
target_compile_definitions(serve_tests PRIVATE SKINPOSE_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/skinpose.pt" SKINPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

skinpose_add_tests(render_tests render/line_plot_test.cpp render/mesh_renderer_test.cpp)
target_link_libraries(render_tests PRIVATE skinpose_render)

skinpose_add_tests(cli_tests apps/cli_test.cpp)
target_link_libraries(cli_tests PRIVATE skinpose_forward nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE SKINPOSE_CLI_PATH="$<TARGET_FILE:skinpose_cli>" SKINPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests skinpose_cli)

skinpose_add_tests(cli_model_tests apps/cli_model_test.cpp apps/cli_kill_test.cpp)
target_link_libraries(cli_model_tests PRIVATE skinpose_nn skinpose_train assimp::assimp nlohmann_json::nlohmann_json)
target_compile_definitions(cli_model_tests PRIVATE SKINPOSE_CLI_PATH="$<TARGET_FILE:skinpose_cli>" SKINPOSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_model_tests skinpose_cli)

# The Python module (pytest, from the repository root so that ../shared is found as the CLI finds it).
if(SKINPOSE_BUILD_PYTHON)
  add_test(NAME Python.module COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_skinpose.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.module PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SKINPOSE_CLI=$<TARGET_FILE:skinpose_cli>"
                       TIMEOUT 600)
endif()

# The Blender add-on in Debian's Blender, headless (skips where Blender is absent; needs only the bundled examples).
if(SKINPOSE_BUILD_PYTHON)
  add_test(NAME Blender.addon COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_blender_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:skinpose_cli>
                                      ${CMAKE_CURRENT_BINARY_DIR}/blender_work)
  set_tests_properties(Blender.addon PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

# Issue 41: an animated GLB of a retargeted sequence in Blender's own glTF importer (skips where
# Blender is absent; needs only the bundled examples).
add_test(NAME Blender.animated_glb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/run_animated_glb_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:skinpose_cli>
                                           ${CMAKE_CURRENT_BINARY_DIR}/animated_glb_work)
set_tests_properties(Blender.animated_glb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# scripts/get_makehuman.sh on a local copy laid out like MakeHuman's repositories (skips
# without MakeHuman's data, from which the test makes that copy).
add_test(NAME Scripts.get_makehuman COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/get_makehuman_test.sh)
set_tests_properties(Scripts.get_makehuman PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# The page of `skinpose serve` in Debian's headless Chromium (skips where Chromium,
# playwright-core or MakeHuman's data is absent). Its test data is made by the test.
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME Web.page COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/web/browser_test.mjs $<TARGET_FILE:skinpose_cli>
                                 ${CMAKE_CURRENT_BINARY_DIR}/web_work)
  set_tests_properties(Web.page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

# One target that builds every test executable and what the tests read beside them, the
# web page of `skinpose serve` (scripts/sanitize.sh builds only this).
get_property(test_executables GLOBAL PROPERTY skinpose_test_executables)
add_custom_target(skinpose_tests)
add_dependencies(skinpose_tests ${test_executables} skinpose_web)

# Issue 42: skinpose installed to a prefix that is then moved, used from there (the CMake
# package, pkg-config, the binary, the Python module, the add-on's zip in Blender), and the
# Debian packages unpacked into a temporary root and run.
if(SKINPOSE_BUILD_PYTHON)
  add_test(NAME Install.prefix COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                                       ${CMAKE_CURRENT_BINARY_DIR}/install_work ${PROJECT_VERSION} ${Python_EXECUTABLE})
  set_tests_properties(Install.prefix PROPERTIES TIMEOUT 600)
endif()
add_test(NAME Install.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb_work ${PROJECT_VERSION})
set_tests_properties(Install.deb PROPERTIES TIMEOUT 600)
