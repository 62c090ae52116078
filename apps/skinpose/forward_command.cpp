#include "forward_command.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "libtorch_commands.h"
#include "skinpose/util/error.h"

namespace skinpose::cli {

namespace {

std::filesystem::path networks_binary() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw IoError(fmt::format("cannot find this binary's folder (/proc/self/exe: {})", error.message()));
  return self.parent_path() / std::string(kLibTorchBinary);
}

[[noreturn]] void run_networks_binary(char** argv) {
  const std::filesystem::path binary = networks_binary();
  ::execv(binary.c_str(), argv);
  throw IoError(fmt::format("{}: cannot run it ({}); it is built beside skinpose and runs the commands that need LibTorch", binary.string(),
                            std::strerror(errno)));
}

}  // namespace

void add_libtorch_command_forwards(CLI::App& app, char** argv) {
  for (const auto& [name, description] : kLibTorchCommands) {
    CLI::App* command = app.add_subcommand(std::string(name), std::string(description));
    command->set_help_flag();  // `skinpose transfer --help` is answered by the binary that has its options
    command->allow_extras();
    command->prefix_command();
    command->callback([argv] { run_networks_binary(argv); });
  }
}

}  // namespace skinpose::cli
