#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.h"
#include "frame_options.h"
#include "skinpose/mesh/canonical_frame.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/render/image.h"
#include "skinpose/render/mesh_renderer.h"
#include "skinpose/util/error.h"

namespace skinpose::cli {

void add_render_command(CLI::App& app) {
  struct Options {
    std::vector<std::string> meshes;
    std::string out;
    std::vector<std::string> rigs;
    int columns = 0;
    float yaw = 25.0f;
    int panel_height = 360;
    FrameFlags frame;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("render", "Draw meshes side by side into a PNG, optionally coloured by dominant joint");
  command->add_option("meshes", options->meshes, "mesh files")->required();
  command->add_option("-o,--out", options->out, "output .png")->required();
  command->add_option("--rig", options->rigs, "rig JSON per mesh, in order (colours vertices by dominant joint)");
  command->add_option("--columns", options->columns, "panels per row (default: one row)")->check(CLI::Range(1, 1000));
  command->add_option("--yaw", options->yaw, "view turn about the vertical, degrees")->check(CLI::Range(-180.0f, 180.0f));
  command->add_option("--height", options->panel_height, "panel height in pixels")->check(CLI::Range(64, 4096));
  command->add_option("--up", options->frame.up, "the meshes' up axis, drawn upright: x, y, z, -x, -y or -z (default: detected per mesh)");
  command->add_option("--front", options->frame.front, "the axis the meshes face, drawn towards the viewer (default: detected with up)");
  command->callback([options] {
    if (options->rigs.size() > options->meshes.size()) {
      throw InvalidInputError(fmt::format("--rig: {} rigs for {} meshes", options->rigs.size(), options->meshes.size()));
    }
    const FrameOptions frame = options->frame.options();
    std::vector<Mesh> meshes;
    for (const std::string& path : options->meshes) {
      // Drawn as the networks see them: upright, facing the viewer, in meters.
      meshes.push_back(read_mesh(path));
      meshes.back().vertices = to_canonical(canonical_frame(meshes.back(), frame, path), meshes.back().vertices);
    }
    std::vector<RenderPanel> panels(meshes.size());
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      panels[i].mesh = &meshes[i];
      if (i >= options->rigs.size()) continue;
      const Rig rig = read_rig(options->rigs[i]);
      if (rig.vertex_count() != meshes[i].vertex_count()) {
        throw InvalidInputError(fmt::format("{}: rig has {} vertices, mesh {} has {}", options->rigs[i], rig.vertex_count(),
                                            options->meshes[i], meshes[i].vertex_count()));
      }
      const std::vector<int> dominant = dominant_joints(rig);
      panels[i].colors.resize(meshes[i].vertex_count(), 3);
      for (int v = 0; v < meshes[i].vertex_count(); ++v) panels[i].colors.row(v) = joint_color(dominant[v]).transpose();
    }
    RenderOptions render;
    render.columns = options->columns;
    render.yaw_degrees = options->yaw;
    render.panel_height = options->panel_height;
    render.panel_width = options->panel_height * 2 / 3;
    write_png(options->out, render_panels(panels, render));
  });
}

}  // namespace skinpose::cli
