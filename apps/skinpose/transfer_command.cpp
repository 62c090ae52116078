#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.h"
#include "frame_options.h"
#include "model_option.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/mesh/mesh_io.h"
#include "skinpose/render/image.h"
#include "skinpose/render/mesh_renderer.h"
#include "skinpose/util/error.h"
#include "skinpose/util/file_extension.h"

namespace skinpose::cli {

namespace {

/// The posed joint frames A_j · translate(s_j): the result's rig is bound in its new pose.
std::vector<Eigen::Matrix4f> posed_joint_frames(const Rig& rig, const Transforms& transforms) {
  std::vector<Eigen::Matrix4f> frames;
  for (int j = 0; j < rig.joint_count(); ++j) {
    Eigen::Matrix4f at_joint = Eigen::Matrix4f::Identity();
    at_joint.topRightCorner<3, 1>() = rig.joints.row(j).transpose();
    frames.push_back(transforms[static_cast<std::size_t>(j)] * at_joint);
  }
  return frames;
}

}  // namespace

void add_transfer_command(CLI::App& app) {
  struct Options {
    std::string source, reference, out, model, render;
    FrameFlags frame;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("transfer", "Pose the source mesh like the reference; the source keeps its vertices, faces and scale");
  command->add_option("--source", options->source, "the identity: mesh to pose")->required();
  command->add_option("--reference", options->reference, "the pose: mesh to copy it from")->required();
  command->add_option("-o,--out", options->out, "posed mesh: .obj, .ply, .off, or .glb/.gltf (with the rig, bound in the new pose)")->required();
  command->add_option("--render", options->render, "also write a PNG: source | reference | result");
  add_model_option(command, options->model);
  add_frame_options(command, options->frame);
  command->callback([options] {
    if (!options->render.empty() && lowercase_extension(options->render) != ".png") {
      throw InvalidInputError(fmt::format("{}: --render writes a .png", options->render));
    }
    const Mesh source = read_mesh(options->source);
    const Mesh reference = read_mesh(options->reference);
    SkinposeModel model = load_inference_model(options->model);
    PoseTransferOptions transfer;
    transfer.source_frame = transfer.reference_frame = options->frame.options();
    transfer.source_name = options->source;
    transfer.reference_name = options->reference;
    const PoseTransferResult result = transfer_pose(model, source, reference, transfer);
    Mesh out = result.posed;
    const std::string extension = lowercase_extension(options->out);
    if (extension == ".glb" || extension == ".gltf") out.skin = rig_skin(result.source_rig, posed_joint_frames(result.source_rig, result.transforms));
    write_mesh(options->out, out);
    if (!options->render.empty()) {
      write_png(options->render, render_panels({{&source, {}}, {&reference, {}}, {&result.posed, {}}}));
    }
  });
}

}  // namespace skinpose::cli
