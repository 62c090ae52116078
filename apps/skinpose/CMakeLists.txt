add_executable(skinpose_cli main.cpp generate_command.cpp info_command.cpp render_command.cpp train_command.cpp)
set_target_properties(skinpose_cli PROPERTIES OUTPUT_NAME skinpose)
target_link_libraries(skinpose_cli PRIVATE skinpose CLI11::CLI11)
skinpose_enable_warnings(skinpose_cli)
