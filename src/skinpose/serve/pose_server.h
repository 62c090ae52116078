#pragma once
/// \file pose_server.h
/// `skinpose serve`: a local HTTP server that keeps the model loaded (cpp-httplib).
///   GET  /health     → {"status":"ok","version":"0.1.0"}
///   POST /rig        multipart `mesh` → the mesh with its predicted rig, GLB
///   POST /transfer   multipart `source`, `reference` [, `format` = glb|obj] → the posed source
///   POST /transfer-animation  multipart `source`, `reference` (an animated file) [, `fps` = 30,
///                    `exact` = 0|1] → the source's rig keyed per frame, one animated GLB
///                    (docs/animation.md); X-Skinpose-Frames, X-Skinpose-Plain-Skinning
///   GET  /           the web page (web/, with three.js), when ServerOptions::web_root is set
/// Each upload's file name gives its format. Bad input is a 4xx with a one-line JSON error
/// ({"error": "..."}) and the server keeps serving. Requests are read and written on a
/// thread pool; the networks run one request at a time (on 2 cores that is also the fastest).

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "skinpose/forward/pose_networks.h"
#include "skinpose/infer/pose_transfer.h"

namespace skinpose {

struct ServerOptions {
  std::string host = "127.0.0.1";  ///< nothing is served beyond this address
  int port = 8080;                  ///< 0: any free port (bind() says which)
  std::size_t max_request_bytes = std::size_t{200} << 20;
  std::chrono::seconds timeout{10};  ///< read and write timeout of every connection (each read, not the whole upload)
  /// Connections served at once. A client that stalls holds one until its timeout, so there
  /// are many more than the 2 requests the networks run at a time (one after the other).
  int connection_threads = 32;
  std::filesystem::path web_root;    ///< the page's folder, served at / (empty: no page)
  /// The most frames /transfer-animation samples from one animation (a request's cost).
  int max_animation_frames = 600;
  /// How every transfer runs; its frames and names are each request's own.
  PoseTransferOptions transfer;
};

class PoseServer {
 public:
  /// Throws IoError when `options.web_root` is set but is not a folder.
  PoseServer(std::unique_ptr<PoseNetworks> networks, ServerOptions options);
  ~PoseServer();
  PoseServer(const PoseServer&) = delete;
  PoseServer& operator=(const PoseServer&) = delete;

  /// Binds the address; returns the port. Throws IoError when it cannot (in use, no such host).
  int bind();
  /// Serves until stop(); call bind() first.
  void run();
  /// Makes run() return (from any thread; before run() starts, run() then returns at once).
  void stop();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace skinpose
