#include "skinpose/serve/pose_server.h"

#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <functional>
#include <thread>
#include <mutex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "skinpose/infer/body_plan.h"
#include "skinpose/infer/pose_transfer.h"
#include "skinpose/infer/rig_prediction.h"
#include "skinpose/infer/sequence_transfer.h"
#include "skinpose/infer/skin_animation.h"
#include "skinpose/io/animation.h"
#include "skinpose/io/gltf_io.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/util/error.h"
#include "skinpose/util/file_extension.h"
#include "skinpose/util/read_file.h"
#include "skinpose/version.h"

// Last: it brings <resolv.h>, whose `_res` macro breaks Eigen headers included after it.
#include <httplib.h>

namespace skinpose {

namespace {

/// A private folder for one request's files, removed with it. The readers and writers work
/// on paths, so uploads are written out under their own extension.
class RequestFolder {
 public:
  RequestFolder() {
    static std::atomic<unsigned long long> counter{0};
    path_ = std::filesystem::temp_directory_path() / fmt::format("skinpose-serve-{}-{}", ::getpid(), counter++);
    std::filesystem::create_directories(path_);
  }
  ~RequestFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  RequestFolder(const RequestFolder&) = delete;
  RequestFolder& operator=(const RequestFolder&) = delete;
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// A 4xx answer: the message names the field or upload and the problem.
class RequestError : public Error {
 public:
  RequestError(int http_status, const std::string& message) : Error(message), status(http_status) {}
  int status;
};

void send_error(httplib::Response& response, int status, const std::string& message) {
  response.status = status;
  response.set_content(nlohmann::json{{"error", message}}.dump() + "\n", "application/json");
}

/// An upload saved in the request's folder under its own extension, and how errors name it.
struct Upload {
  std::filesystem::path path;
  std::string named;  ///< "field 'user's file name'"
};

/// Saves multipart field `field`; `accepts` checks its extension (`kind`: "mesh", "animation").
Upload save_upload(const httplib::Request& request, const std::string& field, const RequestFolder& folder, bool (*accepts)(const std::string&),
                   const std::string& kind) {
  if (!request.is_multipart_form_data() || !request.has_file(field)) {
    throw RequestError(400, fmt::format("missing multipart field '{}' (a {} file)", field, kind));
  }
  const httplib::MultipartFormData upload = request.get_file_value(field);
  const std::string extension = lowercase_extension(upload.filename);
  if (!accepts(extension)) throw RequestError(415, fmt::format("{} '{}': unknown {} format '{}'", field, upload.filename, kind, extension));
  const std::filesystem::path path = folder.file(field + extension);
  {
    std::ofstream stream(path, std::ios::binary);
    stream.write(upload.content.data(), static_cast<std::streamsize>(upload.content.size()));
    if (!stream) throw IoError(fmt::format("{}: cannot write the upload", path.string()));
  }
  return {path, fmt::format("{} '{}'", field, upload.filename)};
}

/// `read(upload.path)`, its errors naming the upload, not the temp file.
template <typename Read>
auto read_named(const Upload& upload, Read read) {
  try {
    return read(upload.path);
  } catch (const Error& error) {
    std::string message = error.what();
    const std::string temporary = upload.path.string();
    for (std::size_t at = message.find(temporary); at != std::string::npos; at = message.find(temporary, at + upload.named.size())) {
      message.replace(at, temporary.size(), upload.named);
    }
    throw RequestError(400, message);
  }
}

/// The upload of multipart field `field` read as a mesh.
Mesh read_upload(const httplib::Request& request, const std::string& field, const RequestFolder& folder) {
  return read_named(save_upload(request, field, folder, is_readable_mesh_extension, "mesh"),
                    [](const std::filesystem::path& path) { return read_mesh(path); });
}

/// A text field, or `fallback` where the request has none.
std::string text_field(const httplib::Request& request, const std::string& field, const std::string& fallback) {
  return request.has_file(field) ? request.get_file_value(field).content : fallback;
}

/// `mesh` in `extension`'s format, as bytes.
std::string mesh_bytes(const Mesh& mesh, const std::string& extension, const RequestFolder& folder) {
  const std::filesystem::path path = folder.file("out" + extension);
  write_mesh(path, mesh);
  return read_file_bytes(path);
}

/// `text` with '%' and every byte past ASCII as %XX: a header value stays ASCII ("°" is
/// "%C2%B0"), and the page reads it back with decodeURIComponent.
std::string percent_encoded(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (byte >= 0x80 || ch == '%') out += fmt::format("%{:02X}", byte);
    else out += ch;
  }
  return out;
}

}  // namespace

struct PoseServer::State {
  std::unique_ptr<PoseNetworks> networks;
  ServerOptions options;
  httplib::Server http;
  std::mutex networks_busy;  // one request at a time through the networks
  bool bound = false;
  std::atomic<bool> running{false}, stop_requested{false};

  /// Runs `handle`; skinpose errors become one-line JSON 4xx answers.
  void guarded(httplib::Response& response, const std::function<void()>& handle) {
    try {
      handle();
    } catch (const RequestError& error) {
      send_error(response, error.status, error.what());
    } catch (const Error& error) {
      send_error(response, 400, error.what());
    } catch (const std::exception& error) {
      send_error(response, 500, fmt::format("internal: {}", error.what()));
    }
  }

  void rig(const httplib::Request& request, httplib::Response& response) {
    const RequestFolder folder;
    Mesh mesh = read_upload(request, "mesh", folder);
    Rig rig;
    {
      const std::lock_guard<std::mutex> lock(networks_busy);
      rig = predict_rig(*networks, mesh, "mesh", {.detect_axes = true});
    }
    mesh.skin = rig_skin(rig);
    response.set_content(mesh_bytes(mesh, ".glb", folder), "model/gltf-binary");
  }

  /// The server's transfer settings for this source, axes found as the command line finds
  /// them (frame_options.h): a reference only its shape could orient takes the source's.
  PoseTransferOptions transfer_options_for(const Mesh& source) const {
    PoseTransferOptions transfer_options = options.transfer;
    transfer_options.source_name = "source";
    transfer_options.reference_name = "reference";
    transfer_options.source_frame = with_body_plan({.detect_axes = true}, networks->config());
    transfer_options.reference_frame = with_body_plan({.detect_axes = true}, networks->config());
    transfer_options.reference_frame.axes_when_shape_only = resolve_orientation(source, transfer_options.source_frame);
    return transfer_options;
  }

  void transfer(const httplib::Request& request, httplib::Response& response) {
    const RequestFolder folder;
    const std::string format = text_field(request, "format", "glb");
    if (format != "glb" && format != "obj") throw RequestError(400, fmt::format("format '{}': expected glb or obj", format));
    const Mesh source = read_upload(request, "source", folder);
    const Mesh reference = read_upload(request, "reference", folder);
    const PoseTransferOptions transfer_options = transfer_options_for(source);
    PoseTransferResult result;
    {
      const std::lock_guard<std::mutex> lock(networks_busy);
      result = transfer_pose(*networks, source, reference, transfer_options);
    }
    // How the meshes were read, and whether any fit explained the reference (infer/readings.h).
    response.set_header("X-Skinpose-Reading", percent_encoded(describe_reading(result, transfer_options.fit)));
    response.set_header("X-Skinpose-Fit-Distance", std::isfinite(result.fit_distance) ? fmt::format("{:.4f}", result.fit_distance) : "none");
    Mesh out = std::move(result.posed);
    if (format == "glb") out.skin = posed_skin(result);
    response.set_content(mesh_bytes(out, "." + format, folder), format == "glb" ? "model/gltf-binary" : "text/plain");
  }

  /// The source posed like every frame of an animated reference, as one animated GLB
  /// (infer/skin_animation.h): what the page plays.
  void transfer_animation(const httplib::Request& request, httplib::Response& response) {
    const RequestFolder folder;
    const std::string fps_text = text_field(request, "fps", "30"), exact_text = text_field(request, "exact", "0");
    char* end = nullptr;
    const double fps = std::strtod(fps_text.c_str(), &end);
    if (end == fps_text.c_str() || *end != '\0' || !(fps >= 1 && fps <= 120)) throw RequestError(400, fmt::format("fps '{}': expected 1 to 120", fps_text));
    if (exact_text != "0" && exact_text != "1") throw RequestError(400, fmt::format("exact '{}': expected 0 or 1", exact_text));
    const Mesh source = read_upload(request, "source", folder);
    const Upload upload = save_upload(request, "reference", folder, is_animation_extension, "animation");
    AnimationFrames animation = read_named(upload, [&](const std::filesystem::path& path) { return sample_animation(path, fps, 0, options.max_animation_frames); });
    std::vector<std::string> names;
    for (const double time : animation.times) names.push_back(fmt::format("{} at {:.3f} s", upload.named, time));
    SequenceOptions sequence;
    sequence.transfer = transfer_options_for(source);
    sequence.show_progress = false;
    sequence.keep_joints_joined = true;  // what the animated rig plays
    SequenceResult result;
    {
      const std::lock_guard<std::mutex> lock(networks_busy);
      result = transfer_sequence(*networks, source, animation.frames, names, sequence);
    }
    AnimatedRig animated = animated_rig(source, result.source_rig, result.transforms, result.frames, animation.times, exact_text == "1");
    animated.animation.name = animation.name;
    const std::filesystem::path out = folder.file("out.glb");
    write_animated_gltf(out, animated.mesh, animated.animation);
    response.set_header("X-Skinpose-Frames", std::to_string(animation.times.size()));
    response.set_header("X-Skinpose-Plain-Skinning",
                        fmt::format("{:.2f} mm per metre of height at most, {:.2f} RMS", animated.max_error_mm_per_m, animated.rms_error_mm_per_m));
    response.set_content(read_file_bytes(out), "model/gltf-binary");
  }
};

PoseServer::PoseServer(std::unique_ptr<PoseNetworks> networks, ServerOptions options) : state_(std::make_unique<State>()) {
  state_->networks = std::move(networks);
  state_->options = std::move(options);
  State& state = *state_;
  httplib::Server& http = state.http;
  // cpp-httplib's default SO_REUSEPORT would let a second server share the port unnoticed.
  http.set_socket_options([](int socket) {
    const int yes = 1;
    ::setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  http.new_task_queue = [threads = state.options.connection_threads] { return new httplib::ThreadPool(static_cast<std::size_t>(threads)); };
  http.set_payload_max_length(state.options.max_request_bytes);
  http.set_read_timeout(state.options.timeout.count());
  http.set_write_timeout(state.options.timeout.count());
  if (!state.options.web_root.empty()) {
    if (!http.set_mount_point("/", state.options.web_root.string())) {
      throw IoError(fmt::format("{}: the web page's folder does not exist", state.options.web_root.string()));
    }
    // Files the page fetches that cpp-httplib has no type for: bundled example meshes.
    http.set_file_extension_and_mimetype_mapping("obj", "text/plain");
    http.set_file_extension_and_mimetype_mapping("glb", "model/gltf-binary");
  }
  http.Get("/health", [](const httplib::Request&, httplib::Response& response) {
    response.set_content(nlohmann::json{{"status", "ok"}, {"version", kVersion}}.dump(), "application/json");
  });
  http.Post("/rig", [&state](const httplib::Request& request, httplib::Response& response) {
    state.guarded(response, [&] { state.rig(request, response); });
  });
  http.Post("/transfer", [&state](const httplib::Request& request, httplib::Response& response) {
    state.guarded(response, [&] { state.transfer(request, response); });
  });
  http.Post("/transfer-animation", [&state](const httplib::Request& request, httplib::Response& response) {
    state.guarded(response, [&] { state.transfer_animation(request, response); });
  });
  // Statuses cpp-httplib sets itself (404, 413 for a request over the limit, ...) get a JSON body too.
  http.set_error_handler([&state](const httplib::Request& request, httplib::Response& response) {
    if (!response.body.empty()) return;
    const std::string message = response.status == 413 ? fmt::format("request larger than the limit of {} bytes", state.options.max_request_bytes)
                                : response.status == 404 ? fmt::format("no such endpoint: {} {}", request.method, request.path)
                                                         : fmt::format("HTTP {}", response.status);
    send_error(response, response.status, message);
  });
}

PoseServer::~PoseServer() = default;

int PoseServer::bind() {
  State& state = *state_;
  const bool ok = state.options.port == 0 ? (state.options.port = state.http.bind_to_any_port(state.options.host)) > 0
                                          : state.http.bind_to_port(state.options.host, state.options.port);
  if (!ok) throw IoError(fmt::format("serve: cannot listen on {}:{} (address in use, or no such host)", state.options.host, state.options.port));
  state.bound = true;
  return state.options.port;
}

void PoseServer::run() {
  State& state = *state_;
  if (!state.bound) bind();
  state.running = true;
  if (!state.stop_requested) state.http.listen_after_bind();
  state.running = false;
}

void PoseServer::stop() {
  State& state = *state_;
  state.stop_requested = true;
  // cpp-httplib's stop() does nothing before its loop runs: a stop right after run() began
  // waits for the loop (run() itself returns at once when the stop came first).
  while (state.running && !state.http.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  state.http.stop();
}

}  // namespace skinpose
