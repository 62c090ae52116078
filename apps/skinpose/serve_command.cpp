#include <signal.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "commands.h"
#include "model_option.h"
#include "transfer_settings.h"
#include "skinpose/serve/pose_server.h"
#include "skinpose/util/install_layout.h"

namespace skinpose::cli {

namespace {
std::atomic<bool> stop_requested{false};  // set by SIGINT/SIGTERM (lock-free: signal-safe)

/// The page the build puts beside the binary, or the installed one (util/install_layout.h).
std::filesystem::path bundled_web_root() { return shipped_page_folder(executable_folder()); }

/// The bundled page, or none when the build made none (the API still serves).
std::filesystem::path default_web_root() {
  const std::filesystem::path root = bundled_web_root();
  return std::filesystem::is_regular_file(root / "index.html") ? root : std::filesystem::path();
}
}  // namespace

void add_serve_command(CLI::App& app) {
  struct Options {
    std::string host = "127.0.0.1", model, web;
    int port = 8080;
    double max_request_mb = 200;
    int timeout = 10;
    PoseTransferOptions settings;  ///< every request's, less its frames and names
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("serve", "A local HTTP server that keeps the model loaded, with a web page: GET /, GET /health, POST /rig, POST /transfer");
  command->add_option("--host", options->host, "address to listen on (default 127.0.0.1: this machine only)");
  command->add_option("--port", options->port, "port (0: any free one)")->check(CLI::Range(0, 65535));
  command->add_option("--max-request-mb", options->max_request_mb, "largest request accepted, in MB")->check(CLI::Range(0.001, 1e5));
  command->add_option("--timeout", options->timeout, "read and write timeout of a connection, in seconds")->check(CLI::Range(1, 86400));
  command->add_option("--web", options->web, "folder of the web page served at / (default: web/ beside the binary, made by the build)");
  add_model_option(command, options->model);
  add_transfer_settings(command, options->settings);
  command->callback([options] {
    ServerOptions server_options;
    server_options.transfer = options->settings;
    server_options.host = options->host;
    server_options.port = options->port;
    server_options.max_request_bytes = static_cast<std::size_t>(options->max_request_mb * 1024 * 1024);
    server_options.timeout = std::chrono::seconds(options->timeout);
    server_options.web_root = options->web.empty() ? default_web_root() : std::filesystem::path(options->web);
    PoseServer server(load_inference_model(options->model), server_options);
    const int port = server.bind();
    // SIGINT/SIGTERM end the server cleanly: the handler only raises a flag (any thread may
    // receive the signal), and a watcher thread stops the server.
    struct sigaction action {};
    action.sa_handler = [](int) { stop_requested = true; };
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    fmt::print("skinpose: serving on http://{}:{} (model {}); Ctrl-C stops\n", options->host, port, options->model);
    if (server_options.web_root.empty()) {
      fmt::print("skinpose: no web page: {} not found (scripts/setup.sh builds it)\n", bundled_web_root().string());
    } else {
      fmt::print("skinpose: web page at http://{}:{}/ (from {})\n", options->host, port, server_options.web_root.string());
    }
    std::fflush(stdout);
    std::atomic<bool> finished{false};
    std::thread watcher([&server, &finished] {
      while (!stop_requested && !finished) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      server.stop();
    });
    server.run();
    finished = true;
    watcher.join();
  });
}

}  // namespace skinpose::cli
