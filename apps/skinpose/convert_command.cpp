#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.h"
#include "skinpose/io/mesh_io.h"

namespace skinpose::cli {

void add_convert_command(CLI::App& app) {
  struct Options {
    std::string in, out;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("convert", "Rewrite a mesh in another format (by extension); a skin is kept where the format has one (GLB)");
  command->add_option("in", options->in, "mesh file to read (.obj .ply .off .gltf .glb .fbx .dae …)")->required();
  command->add_option("out", options->out, "mesh file to write (.obj .ply .off .glb)")->required();
  command->callback([options] {
    const Mesh mesh = read_mesh(options->in);
    write_mesh(options->out, mesh);
    fmt::print("{}: {} vertices, {} triangles\n", options->out, mesh.vertex_count(), mesh.triangles.rows());
  });
}

}  // namespace skinpose::cli
