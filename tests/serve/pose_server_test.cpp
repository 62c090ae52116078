#include "skinpose/serve/pose_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <future>
#include <thread>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "skinpose/forward/forward_networks.h"
#include "skinpose/io/animation.h"
#include "skinpose/io/mesh_io.h"
#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"
#include "skinpose/version.h"
#include "support/test_meshes.h"

// Last: it brings <resolv.h>, whose `_res` macro breaks Eigen headers included after it.
#include <httplib.h>

namespace skinpose {
namespace {

/// The shipped model behind a server on a free loopback port, for the whole suite.
class PoseServerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { start({}); }
  static void TearDownTestSuite() { stop(); }

  static void start(ServerOptions options) {
    options.port = 0;
    server_ = std::make_unique<PoseServer>(open_forward_networks(SKINPOSE_DEFAULT_MODEL), options);
    port_ = server_->bind();
    thread_ = std::thread([] { server_->run(); });
  }
  static void stop() {
    server_->stop();
    thread_.join();
    server_.reset();
  }
  static httplib::Client client() {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(120);
    return c;
  }

  test::ScratchDir dir;
  /// `mesh` as the bytes of a file of that extension.
  std::string file_bytes(const Mesh& mesh, const std::string& name) const {
    write_mesh(dir.path(name), mesh);
    return read_file_bytes(dir.path(name));
  }
  Mesh body() const { return test::icosphere(3); }
  Mesh other_body() const {
    Mesh mesh = test::icosphere(3);
    mesh.vertices.col(1) *= 1.8f;  // stretched: another shape to take the pose of
    return mesh;
  }
  static nlohmann::json error_of(const httplib::Result& result) { return nlohmann::json::parse(result->body); }

  static inline std::unique_ptr<PoseServer> server_;
  static inline std::thread thread_;
  static inline int port_ = 0;
};

TEST_F(PoseServerTest, AnswersHealth) {
  const auto result = client().Get("/health");
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 200);
  EXPECT_EQ(result->body, fmt::format(R"({{"status":"ok","version":"{}"}})", kVersion));
}

TEST_F(PoseServerTest, TransfersAnAnimationIntoOneAnimatedGlb) {
  // The bundled animated example (34 keys, 10 a second) as the reference.
  const std::string animation = read_file_bytes(std::filesystem::path(SKINPOSE_SOURCE_DIR) / "examples/bodies/motion_1.glb");
  const httplib::MultipartFormDataItems items = {{"source", file_bytes(body(), "s.obj"), "s.obj", "text/plain"},
                                                 {"reference", animation, "dance.glb", "model/gltf-binary"},
                                                 {"fps", "5", "", ""}};
  const auto answer = client().Post("/transfer-animation", items);
  ASSERT_TRUE(answer);
  ASSERT_EQ(answer->status, 200) << answer->body;
  EXPECT_EQ(answer->get_header_value("X-Skinpose-Frames"), "17");  // 0 to 3.3 s at 5 a second
  EXPECT_NE(answer->get_header_value("X-Skinpose-Plain-Skinning").find("mm per metre of height"), std::string::npos);
  std::ofstream(dir.path("animated.glb"), std::ios::binary) << answer->body;
  const AnimationFrames played = sample_animation(dir.path("animated.glb"), 5.0);
  EXPECT_EQ(played.name, "Epileptisch");  // the reference's own animation's name, as BCN_Epileptic.X named it
  ASSERT_EQ(played.frames.size(), 17u);
  EXPECT_EQ(played.frames.back().vertex_count(), body().vertex_count());

  // Bad requests are one-line errors: a still mesh as the animation, an fps out of range.
  httplib::MultipartFormDataItems still = items;
  still[1] = {"reference", file_bytes(other_body(), "r.ply"), "r.ply", "application/octet-stream"};
  const auto unanimated = client().Post("/transfer-animation", still);
  ASSERT_TRUE(unanimated);
  EXPECT_EQ(unanimated->status, 415);
  EXPECT_EQ(nlohmann::json::parse(unanimated->body)["error"], "reference 'r.ply': unknown animation format '.ply'");
  httplib::MultipartFormDataItems fast = items;
  fast[2] = {"fps", "1000", "", ""};
  const auto too_fast = client().Post("/transfer-animation", fast);
  ASSERT_TRUE(too_fast);
  EXPECT_EQ(too_fast->status, 400);
  EXPECT_EQ(nlohmann::json::parse(too_fast->body)["error"], "fps '1000': expected 1 to 120");
}

TEST_F(PoseServerTest, TransfersToGlbAndObjInTheSourcesVertexOrder) {
  const httplib::MultipartFormDataItems items = {{"source", file_bytes(body(), "s.obj"), "s.obj", "text/plain"},
                                                 {"reference", file_bytes(other_body(), "r.ply"), "r.ply", "application/octet-stream"}};
  const auto glb = client().Post("/transfer", items);
  ASSERT_TRUE(glb);
  ASSERT_EQ(glb->status, 200) << glb->body;
  EXPECT_EQ(glb->body.substr(0, 4), "glTF");
  // How the meshes were read (percent-encoded on the wire; cpp-httplib's client decodes it,
  // the page does with decodeURIComponent), and the fit's distance or "none".
  const std::string reading = glb->get_header_value("X-Skinpose-Reading");
  EXPECT_TRUE(reading.rfind("reading: ", 0) == 0 || reading.rfind("note: ", 0) == 0) << reading;
  EXPECT_FALSE(glb->get_header_value("X-Skinpose-Fit-Distance").empty());
  std::ofstream(dir.path("out.glb"), std::ios::binary) << glb->body;
  const Mesh posed = read_mesh(dir.path("out.glb"));
  EXPECT_EQ(posed.vertex_count(), body().vertex_count());
  ASSERT_TRUE(posed.skin.has_value());
  EXPECT_EQ(posed.skin->joint_count(), 24);

  httplib::MultipartFormDataItems as_obj = items;
  as_obj.push_back({"format", "obj", "", ""});
  const auto obj = client().Post("/transfer", as_obj);
  ASSERT_TRUE(obj);
  ASSERT_EQ(obj->status, 200) << obj->body;
  std::ofstream(dir.path("out.obj"), std::ios::binary) << obj->body;
  const Mesh from_obj = read_mesh(dir.path("out.obj"));
  ASSERT_EQ(from_obj.vertex_count(), posed.vertex_count());
  EXPECT_LT((from_obj.vertices - posed.vertices).cwiseAbs().maxCoeff(), 1e-4f);
}

TEST_F(PoseServerTest, RigsToASkinnedGlb) {
  const auto result = client().Post("/rig", httplib::MultipartFormDataItems{{"mesh", file_bytes(body(), "m.off"), "m.off", ""}});
  ASSERT_TRUE(result);
  ASSERT_EQ(result->status, 200) << result->body;
  std::ofstream(dir.path("rig.glb"), std::ios::binary) << result->body;
  const Mesh rigged = read_mesh(dir.path("rig.glb"));
  ASSERT_TRUE(rigged.skin.has_value());
  EXPECT_EQ(rigged.skin->joint_count(), 24);
  EXPECT_EQ(rigged.skin->joint_names.front(), "pelvis");
}

TEST_F(PoseServerTest, BadInputIsAOneLineJsonErrorAndTheServerGoesOn) {
  const std::string good = file_bytes(body(), "s.obj");
  struct Case {
    httplib::MultipartFormDataItems items;
    int status;
    std::string needle;
  };
  const std::vector<Case> cases = {
      {{{"source", good, "s.obj", ""}}, 400, "missing multipart field 'reference'"},
      {{{"source", "v 1 2\nf 1 2 3\n", "broken.obj", ""}, {"reference", good, "r.obj", ""}}, 400, "source 'broken.obj'"},
      {{{"source", good, "s.xyz", ""}, {"reference", good, "r.obj", ""}}, 415, "unknown mesh format '.xyz'"},
      {{{"source", good, "s.obj", ""}, {"reference", good, "r.obj", ""}, {"format", "fbx", "", ""}}, 400, "format 'fbx'"},
  };
  for (const Case& c : cases) {
    const auto result = client().Post("/transfer", c.items);
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, c.status) << result->body;
    EXPECT_NE(error_of(result).at("error").get<std::string>().find(c.needle), std::string::npos) << result->body;
    EXPECT_EQ(std::count(result->body.begin(), result->body.end(), '\n'), 1) << result->body;
  }
  const auto missing = client().Get("/nothing");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_NE(error_of(missing).at("error").get<std::string>().find("no such endpoint: GET /nothing"), std::string::npos);
  const auto health = client().Get("/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
}

TEST_F(PoseServerTest, ServesRequestsAtOnce) {
  const httplib::MultipartFormDataItems items = {{"source", file_bytes(body(), "s.obj"), "s.obj", ""},
                                                 {"reference", file_bytes(other_body(), "r.obj"), "r.obj", ""}};
  std::vector<std::future<int>> transfers;
  for (int i = 0; i < 2; ++i) {
    transfers.push_back(std::async(std::launch::async, [&items] {
      const auto result = client().Post("/transfer", items);
      return result ? result->status : -1;
    }));
  }
  // While the networks are busy, the server still answers.
  const auto health = client().Get("/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  for (auto& transfer : transfers) EXPECT_EQ(transfer.get(), 200);
}

TEST_F(PoseServerTest, RefusesRequestsOverTheLimit) {
  stop();
  ServerOptions small;
  small.max_request_bytes = 4096;
  start(small);
  const std::string big = file_bytes(body(), "s.obj");
  ASSERT_GT(big.size(), small.max_request_bytes);
  const auto result = client().Post("/rig", httplib::MultipartFormDataItems{{"mesh", big, "s.obj", ""}});
  ASSERT_TRUE(result);
  EXPECT_EQ(result->status, 413);
  EXPECT_NE(error_of(result).at("error").get<std::string>().find("larger than the limit of 4096 bytes"), std::string::npos) << result->body;
  EXPECT_EQ(client().Get("/health")->status, 200);
  stop();
  start({});
}

TEST_F(PoseServerTest, ServesTheWebPageAtTheRootBesideTheApi) {
  stop();
  ServerOptions with_page;
  with_page.web_root = dir.path("web");
  dir.write("web/index.html", "<!doctype html><title>page</title>");
  dir.write("web/examples/body.obj", "v 0 0 0\n");
  start(with_page);
  const auto page = client().Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->body, "<!doctype html><title>page</title>");
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html");
  EXPECT_EQ(client().Get("/examples/body.obj")->get_header_value("Content-Type"), "text/plain");
  EXPECT_EQ(client().Get("/health")->body, fmt::format(R"({{"status":"ok","version":"{}"}})", kVersion));
  EXPECT_EQ(client().Get("/nothing.js")->status, 404);
  stop();
  start({});
}

TEST(PoseServer, AMissingWebPageFolderIsAnError) {
  ServerOptions options;
  options.web_root = "/nonexistent/skinpose/web";
  try {
    PoseServer server(open_forward_networks(SKINPOSE_DEFAULT_MODEL), options);
    ADD_FAILURE() << "a server started with no page folder";
  } catch (const IoError& error) {
    EXPECT_EQ(std::string(error.what()), "/nonexistent/skinpose/web: the web page's folder does not exist");
  }
}

TEST(PoseServer, AnAddressInUseIsAnError) {
  ServerOptions options;
  options.port = 0;
  PoseServer first(open_forward_networks(SKINPOSE_DEFAULT_MODEL), options);
  options.port = first.bind();
  PoseServer second(open_forward_networks(SKINPOSE_DEFAULT_MODEL), options);
  try {
    second.bind();
    ADD_FAILURE() << "a second server bound the same port";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find(fmt::format("cannot listen on 127.0.0.1:{}", options.port)), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace skinpose

namespace skinpose {
namespace {

/// A raw TCP connection to the server, for traffic no HTTP client sends.
class RawConnection {
 public:
  explicit RawConnection(int port) : socket_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(socket_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0;
    const timeval wait{5, 0};
    ::setsockopt(socket_, SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof(wait));
  }
  ~RawConnection() { ::close(socket_); }
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;
  bool connected() const { return connected_; }
  void send(const std::string& bytes) const { (void)::send(socket_, bytes.data(), bytes.size(), MSG_NOSIGNAL); }
  /// What the server answers first (empty when it closes without a word).
  std::string answer() const {
    char buffer[4096];
    const ssize_t got = ::recv(socket_, buffer, sizeof(buffer), 0);
    return got > 0 ? std::string(buffer, static_cast<std::size_t>(got)) : std::string();
  }

 private:
  int socket_;
  bool connected_ = false;
};

long resident_kilobytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

TEST(PoseServer, StalledClientsKeepNoOtherClientOut) {
  ServerOptions options;
  options.port = 0;
  // Long, so that clients kept waiting behind the stalled connections would wait it out (the
  // stalled ones are closed at the end, not timed out); at 3 s a loaded CI machine took 7.8 s
  // to serve the 100 clients with nothing in the way.
  options.timeout = std::chrono::seconds(30);
  PoseServer server(open_forward_networks(SKINPOSE_DEFAULT_MODEL), options);
  const int port = server.bind();
  std::thread serving([&server] { server.run(); });
  const long before = resident_kilobytes();

  // Stalled clients: a request line and half a header, then nothing.
  std::vector<std::unique_ptr<RawConnection>> stalled;
  for (int i = 0; i < 12; ++i) {
    stalled.push_back(std::make_unique<RawConnection>(port));
    ASSERT_TRUE(stalled.back()->connected());
    stalled.back()->send("POST /transfer HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Le");
  }
  // 100 clients at once while the stalled ones still hold their connections: all served.
  std::atomic<int> served{0};
  std::vector<std::thread> clients;
  const auto started = std::chrono::steady_clock::now();
  for (int i = 0; i < 100; ++i) {
    clients.emplace_back([&served, port] {
      httplib::Client client("127.0.0.1", port);
      client.set_read_timeout(40);
      const auto result = client.Get("/health");
      if (result && result->status == 200) ++served;
    });
  }
  for (std::thread& client : clients) client.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(served.load(), 100);
  EXPECT_LT(seconds, 0.5 * static_cast<double>(options.timeout.count())) << "clients waited behind the stalled connections";
  stalled.clear();
  EXPECT_LT(resident_kilobytes() - before, 100 * 1024) << "KB grown";
  server.stop();
  serving.join();
}

TEST(PoseServer, MalformedRequestsAndAHugeUploadAreAnsweredNeverACrash) {
  ServerOptions options;
  options.port = 0;
  options.timeout = std::chrono::seconds(3);  // the 413 comes once the body's read gives up
  PoseServer server(open_forward_networks(SKINPOSE_DEFAULT_MODEL), options);
  const int port = server.bind();
  std::thread serving([&server] { server.run(); });
  const long before = resident_kilobytes();
  // Malformed HTTP and a declared 1 TB upload get an answer (or a close), never a crash.
  for (int i = 0; i < 10; ++i) {
    const RawConnection garbage(port);
    std::string bytes(200, '\0');
    for (std::size_t b = 0; b < bytes.size(); ++b) bytes[b] = static_cast<char>((b * 37 + static_cast<std::size_t>(i) * 11) % 256);
    garbage.send(bytes + "\r\n\r\n");
    const std::string answer = garbage.answer();
    EXPECT_TRUE(answer.empty() || answer.rfind("HTTP/1.1 4", 0) == 0) << answer.substr(0, 80);
  }
  {
    const RawConnection huge(port);
    huge.send("POST /transfer HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: multipart/form-data; boundary=x\r\nContent-Length: 1099511627776\r\n\r\n--x\r\n");
    EXPECT_EQ(huge.answer().substr(0, 12), "HTTP/1.1 413");
  }
  EXPECT_LT(resident_kilobytes() - before, 100 * 1024) << "KB grown";
  // The server still serves.
  httplib::Client client("127.0.0.1", port);
  const auto health = client.Get("/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  server.stop();
  serving.join();
}

}  // namespace
}  // namespace skinpose
