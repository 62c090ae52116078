// skinpose-networks: the skinpose commands that run the networks (LibTorch). Users run them
// as `skinpose COMMAND`, which hands them here with the same arguments.
#include <CLI/CLI.hpp>

#include "cli_main.h"
#include "commands.h"
#include "skinpose/runtime/allocator.h"
#include "skinpose/runtime/threads.h"

int main(int argc, char** argv) {
  skinpose::keep_freed_memory_for_reuse();
  CLI::App app("skinpose: pose transfer between character meshes, and automatic rigging (the network commands)", "skinpose");
  app.require_subcommand(1);
  skinpose::cli::add_threads_option(app, skinpose::set_thread_count);
  skinpose::cli::add_rig_command(app);
  skinpose::cli::add_transfer_command(app);
  skinpose::cli::add_eval_command(app);
  skinpose::cli::add_bench_command(app);
  skinpose::cli::add_train_command(app);
  skinpose::cli::add_serve_command(app);
  return skinpose::cli::run_cli(app, argc, argv);
}
