#include <fmt/format.h>

#include "commands.h"
#include "libtorch_commands.h"
#include "skinpose/nn/skinpose_model.h"

namespace skinpose::cli {

void add_upgrade_model_command(CLI::App& app) {
  struct Options {
    std::string in, out;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("upgrade-model", std::string(libtorch_command_description("upgrade-model")));
  command->add_option("model", options->in, "model file of any format")->required();
  command->add_option("-o,--out", options->out, "the same model as format 3 (may be the input: it is replaced atomically)")->required();
  command->callback([options] {
    const LoadedModel loaded = load_model(options->in);
    SkinposeModel model = loaded.model;
    save_model(options->out, model, loaded.metadata);
    fmt::print("{} -> {} (model format {})\n", options->in, options->out, kModelFormatVersion);
  });
}

}  // namespace skinpose::cli
