// The regression corpus (tests/data/regressions/*.json) against the real
// server: every bug found or reported is kept as a file with the request that
// showed it and what a correct answer must satisfy. One test per file; the
// server must also stay up after each.
//
// A file: {"issue", "what", "setup": [request...]?, "request", "expect"},
// request = {"method", "path", "body"? (or "body_hex": raw bytes, with
// "content_type"; or "body_from": another file whose request body, with
// "body_patch" merged into it (RFC 7386), is this one's), "headers"?,
// "half_close"?}; "{scene}"
// in a path is the id of the scene the first setup request created; with
// "half_close": true the request is sent on a raw socket whose sending side
// is then shut down (the answer must still arrive). expect:
//   "status": [allowed HTTP statuses]
//   "problem_code", "pointer": for a problem answer, its code and one pointer
//   "equals": {pointer: value}, "min" / "max": {pointer: lower / upper bound},
//   "finite": [pointer...] (a number, not null), "count": {pointer: array size}
//   "server_timing_min": {part: bound} (the Server-Timing part's duration,
//   in ms, must be above the bound)
//   "wall_max_ms": bound (the answer arrives within it on loopback: for a
//   request whose deadline must cut it short; a hang detector with room)
//   "admitted_memory_min_mb": bound (while the request runs, the memory
//   admission counts for the running computations, polled from /metrics,
//   reaches it: for a small body whose computation holds far more)
//   "simple_rings": pointer to polygons each of whose rings, alone, must pass
//   our own validation (a simple ring of non-zero area); holes may touch the
//   outer ring at a point, as in CGAL's output and OGC's simple features.
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "cspace/geometry/validate_2d.h"
#include "server_process.h"

namespace cspace::testing {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

std::vector<std::string> CorpusFiles() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(CSPACE_REGRESSION_DIR)) {
    if (e.path().extension() == ".json") files.push_back(e.path().stem().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

geometry::Ring DecodeRing(const Json& ring) {
  geometry::Ring r;
  for (const Json& p : ring) r.push_back({p[0].get<double>(), p[1].get<double>()});
  return r;
}

struct Answer {
  int status = 0;
  std::string body;
  std::string content_type;
  std::string server_timing;  // the Server-Timing header (empty on a raw socket)
};

// The request written by hand on a socket that is half-closed once the
// request is sent; the answer read to end of stream, interim 1xx answers
// skipped. nullopt when no final answer arrives.
std::optional<Answer> SendHalfClosed(int port, const std::string& method, const std::string& path,
                                     const std::string& body) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
  timeval timeout{120, 0};  // a hang detector
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  std::string text;
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0) {
    const std::string request = method + " " + path +
                                " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                                "Content-Length: " +
                                std::to_string(body.size()) + "\r\n\r\n" + body;
    if (send(fd, request.data(), request.size(), MSG_NOSIGNAL) ==
        static_cast<ssize_t>(request.size())) {
      shutdown(fd, SHUT_WR);
      char buf[65536];
      for (ssize_t n; (n = recv(fd, buf, sizeof buf, 0)) > 0;) text.append(buf, n);
    }
  }
  close(fd);
  for (;;) {
    const auto head_end = text.find("\r\n\r\n");
    if (text.rfind("HTTP/1.1 ", 0) != 0 || head_end == std::string::npos) return std::nullopt;
    Answer a;
    a.status = std::atoi(text.c_str() + 9);
    const std::string head = text.substr(0, head_end + 2);
    text.erase(0, head_end + 4);
    if (a.status < 200) continue;
    auto header = [&head](const std::string& name) {
      const auto at = head.find(name + ": ");
      if (at == std::string::npos) return std::string();
      const auto from = at + name.size() + 2;
      return head.substr(from, head.find("\r\n", from) - from);
    };
    a.content_type = header("Content-Type");
    const std::string length = header("Content-Length");
    if (!length.empty() && text.size() != std::stoul(length)) return std::nullopt;  // cut short
    a.body = text;
    return a;
  }
}

std::optional<Answer> Send(httplib::Client& client, int port, const Json& request,
                           const std::string& scene) {
  std::string path = request.at("path").get<std::string>();
  if (const auto at = path.find("{scene}"); at != std::string::npos) path.replace(at, 7, scene);
  httplib::Headers headers;
  if (request.contains("headers")) {
    for (const auto& [k, v] : request["headers"].items()) headers.emplace(k, v.get<std::string>());
  }
  const std::string method = request.at("method").get<std::string>();
  std::string body = request.contains("body") ? request["body"].dump() : "";
  if (request.contains("body_from")) {  // a large body shared with another file
    std::ifstream in(std::string(CSPACE_REGRESSION_DIR) + "/" +
                     request["body_from"].get<std::string>() + ".json");
    Json shared = Json::parse(in).at("request").at("body");
    shared.merge_patch(request.value("body_patch", Json::object()));
    body = shared.dump();
  }
  if (request.contains("body_hex")) {  // raw bytes: a CBOR or MessagePack body
    const std::string hex = request["body_hex"].get<std::string>();
    body.clear();
    for (std::size_t k = 0; k + 1 < hex.size(); k += 2)
      body.push_back(static_cast<char>(std::stoi(hex.substr(k, 2), nullptr, 16)));
  }
  const std::string type = request.value("content_type", "application/json");
  if (request.value("half_close", false)) return SendHalfClosed(port, method, path, body);
  const httplib::Result r = method == "GET"      ? client.Get(path, headers)
                            : method == "PUT"    ? client.Put(path, headers, body, type.c_str())
                            : method == "DELETE" ? client.Delete(path, headers)
                                                 : client.Post(path, headers, body, type.c_str());
  if (!r) return std::nullopt;
  return Answer{r->status, r->body, r->get_header_value("Content-Type"),
                r->get_header_value("Server-Timing")};
}

void CheckExpectations(const Json& expect, const std::optional<Answer>& r) {
  const std::vector<int> statuses = expect.at("status").get<std::vector<int>>();
  ASSERT_NE(std::find(statuses.begin(), statuses.end(), r->status), statuses.end())
      << "status " << r->status << ": " << r->body.substr(0, 2000);
  const Json body = Json::parse(r->body, nullptr, /*allow_exceptions=*/false);
  ASSERT_FALSE(body.is_discarded()) << "not JSON: " << r->body.substr(0, 200);
  if (r->status >= 400) {
    EXPECT_EQ(r->content_type, "application/problem+json");
  }
  const Json timing_mins = expect.value("server_timing_min", Json::object());
  for (const auto& [part, bound] : timing_mins.items()) {
    const std::size_t at = r->server_timing.find(part + ";dur=");
    ASSERT_NE(at, std::string::npos) << "no " << part << " in Server-Timing: " << r->server_timing;
    const double ms = std::stod(r->server_timing.substr(at + part.size() + 5));
    EXPECT_GT(ms, bound.get<double>()) << part << " in Server-Timing: " << r->server_timing;
  }
  if (expect.contains("problem_code")) {
    EXPECT_EQ(body.value("code", ""), expect["problem_code"]);
  }
  if (expect.contains("pointer")) {
    bool named = false;
    const Json errors = body.value("errors", Json::array());
    for (const Json& e : errors) named |= e["pointer"] == expect["pointer"];
    EXPECT_TRUE(named) << "no error names " << expect["pointer"] << ": " << body.dump();
  }
  const Json none = Json::object();
  const Json& equals = expect.contains("equals") ? expect["equals"] : none;
  const Json& mins = expect.contains("min") ? expect["min"] : none;
  const Json& maxes = expect.contains("max") ? expect["max"] : none;
  const Json& counts = expect.contains("count") ? expect["count"] : none;
  for (const auto& [ptr, want] : equals.items()) {
    EXPECT_EQ(body.value(Json::json_pointer(ptr), Json()), want)
        << ptr << " in " << r->body.substr(0, 500);
  }
  for (const auto& [ptr, bound] : mins.items()) {
    const Json v = body.value(Json::json_pointer(ptr), Json());
    ASSERT_TRUE(v.is_number()) << ptr << " is " << v.dump();
    EXPECT_GE(v.get<double>(), bound.get<double>()) << ptr;
  }
  for (const auto& [ptr, bound] : maxes.items()) {
    const Json v = body.value(Json::json_pointer(ptr), Json());
    ASSERT_TRUE(v.is_number()) << ptr << " is " << v.dump();
    EXPECT_LE(v.get<double>(), bound.get<double>()) << ptr;
  }
  const Json finite = expect.value("finite", Json::array());
  for (const Json& ptr : finite) {
    const Json v = body.value(Json::json_pointer(ptr.get<std::string>()), Json());
    EXPECT_TRUE(v.is_number()) << ptr << " is " << v.dump();
  }
  for (const auto& [ptr, n] : counts.items()) {
    const Json v = body.value(Json::json_pointer(ptr), Json());
    ASSERT_TRUE(v.is_array()) << ptr << " is " << v.dump();
    EXPECT_EQ(v.size(), n.get<std::size_t>()) << ptr << ": " << v.dump();
  }
  if (expect.contains("simple_rings")) {
    const Json& polygons = body.at(Json::json_pointer(expect["simple_rings"].get<std::string>()));
    for (std::size_t i = 0; i < polygons.size(); ++i) {
      std::vector<Json> rings = {polygons[i]["outer"]};
      for (const Json& h : polygons[i].value("holes", Json::array())) rings.push_back(h);
      for (std::size_t k = 0; k < rings.size(); ++k) {
        const auto valid = geometry::ValidatePolygon({DecodeRing(rings[k]), {}});
        EXPECT_TRUE(valid.ok()) << "polygon " << i << " ring " << k << ": "
                                << (valid.ok() ? "" : valid.error().message);
      }
    }
  }
}

// The largest value of the admission memory gauge seen on /metrics, polled
// every 10 ms until *done.
double PollAdmittedMemory(int port, const std::atomic<bool>* done) {
  httplib::Client probe("127.0.0.1", port);
  double most = 0;
  const std::string key = "\ncspace_admission_memory_bytes ";  // the sample, not its # HELP
  while (!done->load()) {
    const auto m = probe.Get("/metrics");
    const auto at = m ? m->body.find(key) : std::string::npos;
    if (at != std::string::npos) most = std::max(most, std::stod(m->body.substr(at + key.size())));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return most;
}

class Regression : public ::testing::TestWithParam<std::string> {};

TEST_P(Regression, AnswersCorrectlyAndStaysUp) {
  std::ifstream in(std::string(CSPACE_REGRESSION_DIR) + "/" + GetParam() + ".json");
  const Json c = Json::parse(in);
  SCOPED_TRACE(c.value("what", ""));
  const std::string dir = ::testing::TempDir() + "/cspace-regression-" + GetParam();
  fs::remove_all(dir);
  std::vector<std::string> args = {"--data-dir", dir, "--no-access-log", "--no-demo-scene"};
  for (const Json& a : c.value("server_args", Json::array())) args.push_back(a.get<std::string>());
  ServerProcess server(CSPACE_SERVER_BIN, args);
  ASSERT_TRUE(server.ok());
  httplib::Client client("127.0.0.1", server.port());
  // A hang detector, not a timing assertion: every corpus request is small.
  client.set_read_timeout(120, 0);
  std::string scene;
  for (const Json& step : c.value("setup", Json::array())) {
    const auto r = Send(client, server.port(), step, scene);
    ASSERT_TRUE(r) << "setup request failed";
    ASSERT_LT(r->status, 300) << r->body;
    if (scene.empty()) scene = Json::parse(r->body).value("id", "");
  }
  const Json& expect = c.at("expect");
  std::atomic<bool> answered{false};
  double admitted = 0;
  std::thread poll;
  if (expect.contains("admitted_memory_min_mb")) {
    poll = std::thread([&] { admitted = PollAdmittedMemory(server.port(), &answered); });
  }
  const auto sent = std::chrono::steady_clock::now();
  const auto r = Send(client, server.port(), c.at("request"), scene);
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sent).count();
  answered = true;
  if (poll.joinable()) poll.join();
  ASSERT_TRUE(r) << "no answer (the server died or hung)";
  CheckExpectations(expect, r);
  if (expect.contains("admitted_memory_min_mb")) {
    EXPECT_GE(admitted / 1e6, expect["admitted_memory_min_mb"].get<double>())
        << "admission counted less than the computation held";
  }
  if (expect.contains("wall_max_ms")) {
    EXPECT_LT(wall_ms, expect["wall_max_ms"].get<double>()) << "the answer came late";
  }
  const auto health = client.Get("/v1/health");
  ASSERT_TRUE(health) << "the server is down after the request";
  EXPECT_EQ(health->status, 200);
  EXPECT_TRUE(server.Alive());
}

INSTANTIATE_TEST_SUITE_P(Corpus, Regression, ::testing::ValuesIn(CorpusFiles()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace cspace::testing
