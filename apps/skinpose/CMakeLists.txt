add_executable(skinpose_cli main.cpp bench_command.cpp eval_command.cpp frame_options.cpp generate_command.cpp info_command.cpp model_option.cpp render_command.cpp rig_command.cpp
                            serve_command.cpp train_command.cpp transfer_command.cpp)
set_target_properties(skinpose_cli PROPERTIES OUTPUT_NAME skinpose)
target_link_libraries(skinpose_cli PRIVATE skinpose skinpose_serve CLI11::CLI11)
skinpose_enable_warnings(skinpose_cli)
# The shipped model, found wherever the binary runs from (SKINPOSE_MODEL overrides it).
target_compile_definitions(skinpose_cli PRIVATE SKINPOSE_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/skinpose.pt")
