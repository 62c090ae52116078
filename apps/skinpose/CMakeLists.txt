# Two binaries, so that only the commands that need LibTorch load it (its ~280 shared
# libraries' initialisers cost about a second before main): `skinpose` runs everything but
# eval, train and upgrade-model, inference included, and hands those to `skinpose-networks`.
add_library(skinpose_cli_common STATIC cli_main.cpp)
target_link_libraries(skinpose_cli_common PUBLIC skinpose_util CLI11::CLI11)
skinpose_enable_warnings(skinpose_cli_common)

add_executable(skinpose_cli main.cpp bench_command.cpp convert_command.cpp forward_command.cpp frame_options.cpp generate_command.cpp info_command.cpp
                            model_option.cpp plot_command.cpp render_command.cpp rig_command.cpp serve_command.cpp stylised_options.cpp mocap_options.cpp transfer_command.cpp transfer_settings.cpp version_flag.cpp)
set_target_properties(skinpose_cli PROPERTIES OUTPUT_NAME skinpose)
target_link_libraries(skinpose_cli PRIVATE skinpose_cli_common skinpose_data skinpose_infer skinpose_render skinpose_serve)
skinpose_enable_warnings(skinpose_cli)

add_executable(skinpose_networks networks_main.cpp eval_command.cpp model_option.cpp stylised_options.cpp mocap_options.cpp train_command.cpp transfer_settings.cpp upgrade_model_command.cpp version_flag.cpp)
set_target_properties(skinpose_networks PROPERTIES OUTPUT_NAME skinpose-networks)
target_link_libraries(skinpose_networks PRIVATE skinpose_cli_common skinpose_data skinpose_eval skinpose_infer skinpose_render skinpose_runtime skinpose_serve skinpose_train)
skinpose_enable_warnings(skinpose_networks)
# The shipped model of the build tree: the source tree's. An installed binary finds its own in
# PREFIX/share/skinpose first, and SKINPOSE_MODEL overrides both (util/install_layout.h).
target_compile_definitions(skinpose_cli PRIVATE SKINPOSE_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/skinpose.pt")
target_compile_definitions(skinpose_networks PRIVATE SKINPOSE_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/skinpose.pt")
# Building `skinpose` builds what it hands over to.
add_dependencies(skinpose_cli skinpose_networks)

# The web page of `skinpose serve` goes beside the binary (web/), with the three.js files it
# imports. scripts/setup.sh installs three.js from the npm registry into web/node_modules.
set(web_source ${PROJECT_SOURCE_DIR}/web)
set(web_out ${CMAKE_CURRENT_BINARY_DIR}/web)
set(web_files index.html skinpose_page.js)
set(three_files LICENSE build/three.module.js build/three.core.js examples/jsm/controls/OrbitControls.js
                examples/jsm/loaders/GLTFLoader.js examples/jsm/utils/BufferGeometryUtils.js examples/jsm/utils/SkeletonUtils.js)
set(web_copies)
foreach(file IN LISTS web_files)
  list(APPEND web_copies ${web_source}/${file}=${web_out}/${file})
endforeach()
if(EXISTS ${web_source}/node_modules/three/package.json)
  foreach(file IN LISTS three_files)
    list(APPEND web_copies ${web_source}/node_modules/three/${file}=${web_out}/three/${file})
  endforeach()
else()
  message(WARNING "three.js not found in ${web_source}/node_modules (scripts/setup.sh installs it): `skinpose serve` shows its page without 3D views")
endif()
set(web_outputs)
foreach(copy IN LISTS web_copies)
  string(REPLACE "=" ";" copy ${copy})
  list(GET copy 0 from)
  list(GET copy 1 to)
  add_custom_command(OUTPUT ${to} COMMAND ${CMAKE_COMMAND} -E copy ${from} ${to} DEPENDS ${from} VERBATIM)
  list(APPEND web_outputs ${to})
endforeach()
add_custom_target(skinpose_web ALL DEPENDS ${web_outputs})
