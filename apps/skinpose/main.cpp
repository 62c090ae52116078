// skinpose: moves the pose of one character mesh onto another. This file only parses
// arguments and reports errors; all work happens in the library.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "skinpose/util/error.h"
#include "skinpose/runtime/allocator.h"
#include "skinpose/runtime/threads.h"

int main(int argc, char** argv) {
  skinpose::keep_freed_memory_for_reuse();
  CLI::App app("skinpose: pose transfer between character meshes, and automatic rigging");
  app.require_subcommand(1);
  int threads = skinpose::hardware_thread_count();
  app.add_option("--threads", threads, "compute threads (default: all cores)")->check(CLI::Range(1, 1024));
  app.parse_complete_callback([&threads] { skinpose::set_thread_count(threads); });
  skinpose::cli::add_info_command(app);
  skinpose::cli::add_generate_command(app);
  skinpose::cli::add_render_command(app);
  skinpose::cli::add_rig_command(app);
  skinpose::cli::add_transfer_command(app);
  skinpose::cli::add_eval_command(app);
  skinpose::cli::add_bench_command(app);
  skinpose::cli::add_train_command(app);
  skinpose::cli::add_serve_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& error) {
    // CLI11 reports an unknown command word as a missing subcommand; name the word instead.
    const std::vector<std::string> leftover = app.remaining();
    if (app.get_subcommands().empty() && !leftover.empty()) {
      std::cerr << "skinpose: error: unknown command '" << leftover.front() << "' (see skinpose --help)\n";
    } else {
      std::cerr << "skinpose: error: " << error.what() << " (see skinpose --help)\n";
    }
    return 2;
  } catch (const skinpose::Error& error) {
    std::cerr << "skinpose: error: " << error.what() << "\n";
    return 1;
  } catch (const std::exception& error) {
    // Not raised on purpose (a library bug or out of memory): still one line, non-zero.
    std::cerr << "skinpose: error: internal: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
