#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.h"
#include "frame_options.h"
#include "model_option.h"
#include "skinpose/infer/body_plan.h"
#include "skinpose/infer/rig_prediction.h"
#include "skinpose/util/file_extension.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/util/error.h"

namespace skinpose::cli {

void add_rig_command(CLI::App& app) {
  struct Options {
    std::string mesh, out, model;
    FrameFlags frame;
    float weight_diffusion = 0.0f;  // not diffused; transfer diffuses before skinning
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("rig", "Predict the model's joints and skinning weights for a mesh; write rig JSON or a skinned GLB");
  command->add_option("mesh", options->mesh, "mesh file")->required();
  command->add_option("-o,--out", options->out, "OUT.json (skinpose rig) or OUT.glb/.gltf (the mesh with a glTF skin)")->required();
  add_model_option(command, options->model);
  add_frame_options(command, options->frame);
  add_facing_option(command, options->frame);
  command->add_option("--weight-diffusion", options->weight_diffusion, "λ of the implicit diffusion of the predicted weights (default 0: none; transfer skins with 10). Each joint's weight is kept to its part of the surface either way")
      ->check(CLI::Range(0.0f, 1e4f));
  command->callback([options] {
    const std::string extension = lowercase_extension(options->out);
    if (extension != ".json" && extension != ".glb" && extension != ".gltf") {
      throw InvalidInputError(fmt::format("{}: rig output must be .json, .glb or .gltf", options->out));
    }
    const Mesh mesh = read_mesh(options->mesh);
    const std::unique_ptr<PoseNetworks> model = load_inference_model(options->model);
    const FrameOptions frame = with_body_plan(options->frame.options(), model->config());
    print_reading(mesh, frame, options->mesh);
    const Rig rig = predict_rig(*model, mesh, options->mesh, frame, options->weight_diffusion);
    if (extension == ".json") {
      write_rig(options->out, rig);
    } else {
      Mesh skinned = mesh;
      skinned.skin = rig_skin(rig);
      write_mesh(options->out, skinned);
    }
  });
}

}  // namespace skinpose::cli
