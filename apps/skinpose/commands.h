#pragma once
/// \file commands.h
/// Each `skinpose` subcommand registers its flags on the app and the action to run. Eval,
/// train and upgrade-model need LibTorch and run in `skinpose-networks`
/// (libtorch_commands.h); the rest run in `skinpose`.

#include <CLI/CLI.hpp>

namespace skinpose::cli {

void add_info_command(CLI::App& app);
void add_convert_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_serve_command(CLI::App& app);
void add_rig_command(CLI::App& app);
void add_transfer_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_upgrade_model_command(CLI::App& app);

}  // namespace skinpose::cli
