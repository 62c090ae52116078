// skinpose-networks: the skinpose commands that need LibTorch (eval, train, upgrade-model).
// Users run them as `skinpose COMMAND`, which hands them here with the same arguments.
#include <CLI/CLI.hpp>

#include "cli_main.h"
#include "commands.h"
#include "version_flag.h"
#include "skinpose/util/allocator.h"
#include "skinpose/runtime/threads.h"

int main(int argc, char** argv) {
  skinpose::keep_freed_memory_for_reuse();
  CLI::App app("skinpose: pose transfer between character meshes, and automatic rigging (the commands that need LibTorch)", "skinpose");
  app.require_subcommand(1);
  skinpose::cli::add_threads_option(app, skinpose::set_thread_count);
  skinpose::cli::add_version_flag(app);
  skinpose::cli::add_eval_command(app);
  skinpose::cli::add_train_command(app);
  skinpose::cli::add_upgrade_model_command(app);
  return skinpose::cli::run_cli(app, argc, argv);
}
