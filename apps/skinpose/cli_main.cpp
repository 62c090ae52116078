#include "cli_main.h"

#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "skinpose/util/error.h"
#include "skinpose/util/thread_count.h"

namespace skinpose::cli {

namespace {
/// LibTorch's errors carry their C++ stack trace on the lines after the message.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }
}  // namespace

void add_threads_option(CLI::App& app, void (*apply)(int)) {
  auto threads = std::make_shared<int>(hardware_thread_count());
  app.add_option("--threads", *threads, "compute threads (default: all cores)")->check(CLI::Range(1, 1024));
  app.parse_complete_callback([threads, apply] { apply(*threads); });
}

int run_cli(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    // CLI11 reports an unknown command word as a missing subcommand; name the word instead.
    const std::vector<std::string> leftover = app.remaining();
    if (app.get_subcommands().empty() && !leftover.empty()) {
      std::cerr << "skinpose: error: unknown command '" << leftover.front() << "' (see skinpose --help)\n";
    } else {
      std::cerr << "skinpose: error: " << error.what() << " (see skinpose --help)\n";
    }
    return 2;
  } catch (const Error& error) {
    std::cerr << "skinpose: error: " << first_line(error.what()) << "\n";
    return 1;
  } catch (const std::exception& error) {
    // Not raised on purpose (a library bug or out of memory): still one line, non-zero.
    std::cerr << "skinpose: error: internal: " << first_line(error.what()) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace skinpose::cli
