#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "frame_options.h"
#include "skinpose/mesh/mesh_info.h"
#include "skinpose/io/mesh_io.h"

namespace skinpose::cli {

void add_info_command(CLI::App& app) {
  struct Options {
    std::string mesh;
    bool json = false;
    FrameFlags frame;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("info", "Summarise a mesh: counts, bounds, area, topology, skin");
  command->add_option("mesh", options->mesh, "mesh file (.obj .ply .off .gltf .glb .fbx .dae …)")->required();
  command->add_flag("--json", options->json, "print one JSON object instead of text");
  add_frame_options(command, options->frame);
  command->callback([options] {
    const Mesh mesh = read_mesh(options->mesh);
    const MeshInfo info = describe_mesh(mesh, options->mesh, options->frame.options());
    std::cout << (options->json ? mesh_info_json(info) + "\n" : mesh_info_text(info));
  });
}

}  // namespace skinpose::cli
