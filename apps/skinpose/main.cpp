// skinpose: moves the pose of one character mesh onto another. This binary parses the
// command line and runs every command but training's: inference runs without LibTorch
// (src/skinpose/forward/), so commands start in milliseconds. It hands the commands that
// need LibTorch (eval, train, upgrade-model) to skinpose-networks beside it.
// All work happens in the library.
#include <CLI/CLI.hpp>

#include "cli_main.h"
#include "commands.h"
#include "version_flag.h"
#include "forward_command.h"
#include "skinpose/util/allocator.h"
#include "skinpose/util/thread_count.h"

int main(int argc, char** argv) {
  skinpose::keep_freed_memory_for_reuse();
  CLI::App app("skinpose: pose transfer between character meshes, and automatic rigging");
  app.require_subcommand(1);
  skinpose::cli::add_threads_option(app, skinpose::set_requested_thread_count);
  skinpose::cli::add_version_flag(app);
  skinpose::cli::add_info_command(app);
  skinpose::cli::add_convert_command(app);
  skinpose::cli::add_generate_command(app);
  skinpose::cli::add_render_command(app);
  skinpose::cli::add_plot_command(app);
  skinpose::cli::add_rig_command(app);
  skinpose::cli::add_transfer_command(app);
  skinpose::cli::add_bench_command(app);
  skinpose::cli::add_serve_command(app);
  skinpose::cli::add_libtorch_command_forwards(app, argv);
  return skinpose::cli::run_cli(app, argc, argv);
}
