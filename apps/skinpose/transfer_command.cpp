#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.h"
#include "frame_options.h"
#include "model_option.h"
#include "transfer_settings.h"
#include "skinpose/infer/body_plan.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/infer/sequence_transfer.h"
#include "skinpose/infer/skin_animation.h"
#include "skinpose/infer/user_frame.h"
#include "skinpose/io/animation.h"
#include "skinpose/io/gltf_io.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/render/image.h"
#include "skinpose/render/mesh_renderer.h"
#include "skinpose/util/error.h"
#include "skinpose/util/file_extension.h"
#include "skinpose/util/folder_listing.h"
#include "skinpose/util/json_file.h"

namespace skinpose::cli {

namespace {

template <typename Options>
void run_sequence(const Options& options) {
  if (!options.render.empty()) throw InvalidInputError("--render: draws single transfers; render frames with `skinpose render`");
  const std::filesystem::path sequence_path = options.reference_sequence;
  std::vector<Mesh> references;
  std::vector<std::string> names;  // for errors
  std::vector<std::string> stems;  // of the output files
  std::vector<double> times;       // seconds: the animation's own, or a folder's frames 1/fps apart
  std::string animation_name = sequence_path.stem().string();
  const std::string extension = lowercase_extension(sequence_path);
  const std::string out_extension = lowercase_extension(options.out);
  const bool animated_out = out_extension == ".glb" || out_extension == ".gltf";
  if (options.exact && !animated_out) throw InvalidInputError("--exact: keys morph targets into an animated -o OUT.glb; a folder of meshes is exact already");
  if (std::filesystem::is_regular_file(sequence_path) && is_animation_extension(extension)) {
    AnimationFrames animation = sample_animation(sequence_path, options.fps);
    for (std::size_t i = 0; i < animation.frames.size(); ++i) {
      names.push_back(fmt::format("{} ('{}' at {:.3f} s)", sequence_path.string(), animation.name, animation.times[i]));
      stems.push_back(fmt::format("{:04d}", i));
    }
    references = std::move(animation.frames);
    times = animation.times;
    animation_name = animation.name;
  } else {
    if (!std::filesystem::is_directory(sequence_path)) throw IoError(fmt::format("{}: not a folder or an animated file (.glb, .gltf, .fbx, .dae, .x, .b3d, …)", sequence_path.string()));
    const std::vector<std::filesystem::path> paths = files_in_folder(sequence_path, is_readable_mesh_extension);
    if (paths.empty()) throw InvalidInputError(fmt::format("{}: no mesh files in the folder", sequence_path.string()));
    for (const auto& path : paths) references.push_back(read_mesh(path)), names.push_back(path.string()), stems.push_back(path.stem().string());
    for (std::size_t i = 0; i < paths.size(); ++i) times.push_back(static_cast<double>(i) / options.fps);
  }
  const Mesh source = read_mesh(options.source);
  const std::unique_ptr<PoseNetworks> model = load_inference_model(options.model);
  SequenceOptions sequence;
  sequence.transfer = options.settings;
  PoseTransferOptions& transfer = sequence.transfer;
  transfer.source_frame = with_body_plan(options.frame.options(), model->config());
  transfer.reference_frame =
      with_body_plan(options.reference_frame.reference_options(options.frame, resolve_orientation(source, transfer.source_frame)), model->config());
  print_reading(source, transfer.source_frame, options.source);
  print_reading(references.front(), transfer.reference_frame, names.front());
  transfer.source_name = options.source;
  sequence.batch = options.batch;
  sequence.smoothing_frames = options.smoothing;
  sequence.keep_joints_joined = animated_out;  // what the animated rig plays
  const SequenceResult result = transfer_sequence(*model, source, references, names, sequence);
  if (animated_out) {
    AnimatedRig animated = animated_rig(source, result.source_rig, result.transforms, result.frames, times, options.exact);
    animated.animation.name = animation_name;
    write_animated_gltf(options.out, animated.mesh, animated.animation);
    fmt::print("{}: {} joints keyed at {} frames ({:.3f} s); plain skinning is {:.2f} mm per metre of height from the per-frame result at most, {:.2f} RMS{}\n",
               options.out, result.source_rig.joint_count(), times.size(), times.back() - times.front(), animated.max_error_mm_per_m,
               animated.rms_error_mm_per_m, options.exact ? " (morph targets key the difference: the file plays the per-frame result)" : " (--exact keys the difference)");
  } else {
    std::filesystem::create_directories(options.out);
    for (std::size_t i = 0; i < stems.size(); ++i) write_mesh(std::filesystem::path(options.out) / (stems[i] + options.format), result.frames[i]);
  }
  fmt::print("{} frames in {:.2f} s ({:.1f} frames/s); joint jitter {:.3f} mm/frame^2 ({:.3f} before smoothing)\n", stems.size(), result.seconds,
             static_cast<double>(stems.size()) / result.seconds, result.jitter_mm, result.raw_jitter_mm);
}

}  // namespace

void add_transfer_command(CLI::App& app) {
  struct Options {
    std::string source, reference, reference_sequence, out, model, render, report, format = ".obj";
    FrameFlags frame, reference_frame;
    double smoothing = 1.0;
    double fps = 30.0;
    int batch = 8;
    bool exact = false;
    PoseTransferOptions settings;  ///< less its frames and names, set from the flags below
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("transfer", "Pose the source mesh like the reference; the source keeps its vertices, faces and scale");
  command->add_option("--source", options->source, "the identity: mesh to pose")->required();
  auto* reference_option = command->add_option("--reference", options->reference, "the pose: mesh to copy it from");
  auto* sequence = command->add_option("--reference-sequence", options->reference_sequence,
                                       "a folder of reference frames (mesh files, in name order) or an animated file (.glb, .gltf, .fbx, .dae, .x, .b3d, …): "
                                       "-o is then a folder of meshes, or one animated .glb/.gltf (the source's rig keyed per frame)");
  reference_option->excludes(sequence);
  command->add_option("-o,--out", options->out, "posed mesh: .obj, .ply, .off, or .glb/.gltf (with the rig, bound in the new pose)")->required();
  command->add_option("--smoothing", options->smoothing, "sequences: σ of the temporal smoothing, in frames (0: none)")->check(CLI::Range(0.0, 100.0));
  add_transfer_settings(command, options->settings);
  command->add_option("--fps", options->fps, "animated references: frames sampled per second; a folder's frames: their rate in an animated -o (default 30)")->check(CLI::Range(0.01, 1000.0));
  command->add_flag("--exact", options->exact, "sequences into an animated .glb: also key what plain skinning leaves out, as one morph target per frame");
  command->add_option("--batch", options->batch, "sequences: reference frames per network pass")->check(CLI::Range(1, 1024));
  command->add_option("--format", options->format, "sequences: output format of each frame (.obj, .ply, .off, .glb)")
      ->check(CLI::IsMember({".obj", ".ply", ".off", ".glb", ".gltf"}));
  command->add_option("--render", options->render, "also write a PNG: source | reference | result");
  command->add_option("--report", options->report,
                      "also write JSON of how the meshes were read: the reading, whether a fit explained the reference and how near it came, each mesh's turn and whether its own skeleton rigged it");
  add_model_option(command, options->model);
  add_frame_options(command, options->frame, "", "the source's");
  add_facing_option(command, options->frame);
  add_frame_options(command, options->reference_frame, "reference-",
                    "the reference's (default: the source's flags, else detected; a reference only its shape could orient takes the source's axes)");
  command->callback([options] {
    if (options->reference.empty() == options->reference_sequence.empty()) {
      throw InvalidInputError("transfer: give --reference MESH or --reference-sequence DIR|ANIMATED_FILE");
    }
    if (!options->reference_sequence.empty()) {
      run_sequence(*options);
      return;
    }
    if (!options->render.empty() && lowercase_extension(options->render) != ".png") {
      throw InvalidInputError(fmt::format("{}: --render writes a .png", options->render));
    }
    const Mesh source = read_mesh(options->source);
    const Mesh reference = read_mesh(options->reference);
    const std::unique_ptr<PoseNetworks> model = load_inference_model(options->model);
    PoseTransferOptions transfer = options->settings;
    transfer.source_frame = with_body_plan(options->frame.options(), model->config());
    transfer.reference_frame =
        with_body_plan(options->reference_frame.reference_options(options->frame, resolve_orientation(source, transfer.source_frame)), model->config());
    print_reading(source, transfer.source_frame, options->source);
    print_reading(reference, transfer.reference_frame, options->reference);
    transfer.source_name = options->source;
    transfer.reference_name = options->reference;
    const PoseTransferResult result = transfer_pose(*model, source, reference, transfer);
    for (const auto& [turned, name] : {std::pair{result.source_turned, options->source}, std::pair{result.reference_turned, options->reference}}) {
      if (turned) fmt::print("{}: faces away from its front axis (from its rig): turned round for the networks\n", name);
    }
    if (const std::string reading = describe_reading(result, transfer.fit); !reading.empty()) fmt::print("{}\n", reading);
    if (!options->report.empty()) write_json_file(options->report, reading_json(result, transfer.fit));
    Mesh out = result.posed;
    const std::string extension = lowercase_extension(options->out);
    if (extension == ".glb" || extension == ".gltf") out.skin = posed_skin(result);
    write_mesh(options->out, out);
    if (!options->render.empty()) {
      // Drawn as the networks saw them: upright, in meters, so that sizes compare.
      const Mesh upright_source = to_canonical(result.source_frame, source);
      const Mesh upright_reference = to_canonical(result.reference_frame, reference);
      const Mesh upright_result = to_canonical(result.source_frame, result.posed);
      write_png(options->render, render_panels({{&upright_source, {}}, {&upright_reference, {}}, {&upright_result, {}}}));
    }
  });
}

}  // namespace skinpose::cli
