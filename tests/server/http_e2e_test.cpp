// End-to-end: the real cspace-server binary over HTTP, and the cspace CLI.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "cspace/server/base64.h"
#include "server_process.h"
#include "test_files.h"

namespace cspace::testing {
namespace {

using Json = nlohmann::json;

const Json kSquare = {{"outer", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}}};
const Json kSumBody = {{"a", kSquare}, {"b", {{"outer", {{0, 0}, {2, 0}, {0, 1}}}}}};

class HttpE2e : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    server_ =
        new ServerProcess(CSPACE_SERVER_BIN, {"--data-dir", ::testing::TempDir() + "/cspace-e2e",
                                              "--max-body-mb", "1", "--no-access-log"});
    ASSERT_TRUE(server_->ok()) << "server did not start";
  }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void TearDown() override {
    // Whatever a test sent, the server is still up and healthy.
    ASSERT_TRUE(server_->Alive());
    auto r = Client().Get("/v1/health");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
  }
  static httplib::Client Client() {
    httplib::Client c("127.0.0.1", server_->port());
    c.set_read_timeout(30, 0);
    c.set_tcp_nodelay(true);
    return c;
  }
  static void ExpectProblem(const httplib::Result& r, int status) {
    ASSERT_TRUE(r) << "no response";
    EXPECT_EQ(r->status, status) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
    const Json p = Json::parse(r->body);
    EXPECT_EQ(p["status"], status);
    for (const char* key : {"type", "title", "detail"}) EXPECT_TRUE(p[key].is_string()) << key;
    EXPECT_TRUE(p["errors"].is_array());
  }
  static ServerProcess* server_;
};

ServerProcess* HttpE2e::server_ = nullptr;

TEST_F(HttpE2e, Health) {
  auto r = Client().Get("/v1/health");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/json");
  const Json j = Json::parse(r->body);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_TRUE(j["version"].is_string());
}

TEST_F(HttpE2e, MinkowskiSum) {
  auto r = Client().Post("/v1/minkowski/2d", kSumBody.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const Json j = Json::parse(r->body);
  EXPECT_DOUBLE_EQ(j["area"].get<double>(), 1.0 + 1.0 + 3.0);
  const Json& outer = j["polygons"][0]["outer"];
  ASSERT_EQ(outer.size(), 5u);
  double twice_area = 0;  // counter-clockwise: positive signed area
  for (size_t i = 0; i < outer.size(); ++i) {
    const Json& p = outer[i];
    const Json& q = outer[(i + 1) % outer.size()];
    twice_area += p[0].get<double>() * q[1].get<double>() - p[1].get<double>() * q[0].get<double>();
  }
  EXPECT_DOUBLE_EQ(twice_area / 2, 5.0);
}

// Server-Timing (W3C) on every answer: queue, parse, validate, compute,
// encode and total in milliseconds, the parts adding up to the total, the use
// case's own elapsed_ms within it.
std::map<std::string, double> ServerTiming(const httplib::Result& r) {
  std::map<std::string, double> out;
  std::regex metric(R"(([a-z]+);dur=([0-9.]+))");
  const std::string h = r->get_header_value("Server-Timing");
  for (auto it = std::sregex_iterator(h.begin(), h.end(), metric); it != std::sregex_iterator();
       ++it) {
    out[(*it)[1]] = std::stod((*it)[2]);
  }
  return out;
}

TEST_F(HttpE2e, EveryAnswerCarriesServerTiming) {
  auto c = Client();
  const auto sum = c.Post("/v1/minkowski/2d", kSumBody.dump(), "application/json");
  const auto health = c.Get("/v1/health");
  const auto problem = c.Post("/v1/minkowski/2d", "{", "application/json");
  for (const auto* r : {&sum, &health, &problem}) {
    ASSERT_TRUE(*r);
    const auto t = ServerTiming(*r);
    ASSERT_EQ(t.size(), 6u) << (*r)->get_header_value("Server-Timing");
    for (const char* name : {"queue", "parse", "validate", "compute", "encode", "total"}) {
      EXPECT_TRUE(t.count(name)) << name;
    }
    // Each part is rounded to a microsecond in the header.
    EXPECT_NEAR(t.at("queue") + t.at("parse") + t.at("validate") + t.at("compute") + t.at("encode"),
                t.at("total"), 0.004);
  }
  const auto t = ServerTiming(sum);
  EXPECT_GT(t.at("parse"), 0);
  EXPECT_GT(t.at("encode"), 0);
  EXPECT_EQ(ServerTiming(health).at("validate"), 0);  // nothing to validate
  // A star of 2000 vertices is not convex: its ring is swept for contacts,
  // which takes more than the header's microsecond, as a summand and as an
  // obstacle (validated inside the library's C-space build).
  Json star = {{"outer", Json::array()}};
  for (int i = 0; i < 2000; ++i) {
    const double r = i % 2 ? 1.0 : 3.0, a = 2 * M_PI * i / 2000;
    star["outer"].push_back({r * std::cos(a), r * std::sin(a)});
  }
  const Json triangle = kSumBody["b"];
  const auto star_sum =
      c.Post("/v1/minkowski/2d", Json{{"a", star}, {"b", triangle}}.dump(), "application/json");
  const auto cspace = c.Post(
      "/v1/cspace/2d", Json{{"obstacles", {star}}, {"robot", triangle}}.dump(), "application/json");
  // The same star as the obstacle of a disk robot: its validation is inside
  // the curved C-space build (issue 11: it was counted as compute, validate 0).
  const auto disk_cspace =
      c.Post("/v1/cspace/2d",
             Json{{"obstacles", {star}}, {"robot", {{"disk", 0.2}}}, {"tolerance", 0.01}}.dump(),
             "application/json");
  for (const auto* r : {&star_sum, &cspace, &disk_cspace}) {
    ASSERT_TRUE(*r);
    ASSERT_EQ((*r)->status, 200) << (*r)->body;
    EXPECT_GT(ServerTiming(*r).at("validate"), 0) << (*r)->get_header_value("Server-Timing");
  }
  EXPECT_LE(Json::parse(sum->body)["stats"]["elapsed_ms"].get<double>(), t.at("total") + 0.001);
}

// Binary bodies (issue 14): a CBOR or MessagePack request, answered in the
// format Accept asks for, is the same document as the JSON exchange; errors
// stay problem+json; a malformed or too deeply nested binary body is a 400.
// A disk robot through the real server, in JSON and CBOR: the same
// conservative C-space, and a plan that keeps the disk clear of the wall.
TEST_F(HttpE2e, DiskRobotThroughTheServer) {
  auto c = Client();
  const Json wall_lo = {{"outer", {{4.5, -1}, {5.5, -1}, {5.5, 4.4}, {4.5, 4.4}}}};
  const Json wall_hi = {{"outer", {{4.5, 5.6}, {5.5, 5.6}, {5.5, 11}, {4.5, 11}}}};
  const Json body = {{"obstacles", {wall_lo, wall_hi}},
                     {"robot", {{"disk", 0.5}}},
                     {"tolerance", 0.01},
                     {"start", {2, 5}},
                     {"goal", {8, 5}},
                     {"resolution", 0.02},
                     {"bounds", {{"min", {0, 0}}, {"max", {10, 10}}}}};
  const auto plan = c.Post("/v1/plan/2d", body.dump(), "application/json");
  ASSERT_TRUE(plan);
  ASSERT_EQ(plan->status, 200) << plan->body;
  const Json p = Json::parse(plan->body);
  ASSERT_EQ(p["status"], "found");
  EXPECT_EQ(p["curved"]["conservative"], true);
  EXPECT_LE(p["curved"]["bound"].get<double>(), 0.01);
  // The gap is 1.2 wide for a disk of diameter 1: the path crosses the wall
  // at |y - 5| < 0.1, where the disk clears both walls.
  const Json& path = p["path"];
  for (std::size_t k = 1; k < path.size(); ++k) {
    for (int i = 0; i <= 1000; ++i) {
      const double t = i / 1000.0;
      const double x = path[k - 1][0].get<double>() * (1 - t) + path[k][0].get<double>() * t;
      const double y = path[k - 1][1].get<double>() * (1 - t) + path[k][1].get<double>() * t;
      if (x > 4.5 - 0.5 && x < 5.5 + 0.5) {
        EXPECT_LT(std::fabs(y - 5), 0.1) << x << " " << y;
      }
    }
  }
  Json cs = {{"obstacles", body["obstacles"]}, {"robot", body["robot"]}, {"tolerance", 0.01}};
  const auto json = c.Post("/v1/cspace/2d", cs.dump(), "application/json");
  const std::vector<std::uint8_t> cbor_body = Json::to_cbor(cs);
  const auto cbor = c.Post("/v1/cspace/2d", {{"Accept", "application/cbor"}},
                           std::string(cbor_body.begin(), cbor_body.end()), "application/cbor");
  ASSERT_TRUE(json && cbor);
  ASSERT_EQ(json->status, 200) << json->body;
  ASSERT_EQ(cbor->status, 200) << cbor->body;
  const Json a = Json::parse(json->body);
  const Json b = Json::from_cbor(cbor->body);
  EXPECT_EQ(a["area"], b["area"]);
  EXPECT_EQ(a["curved"], b["curved"]);
  // As lines and exact arcs, in CBOR: each wall grown by the disk is four
  // lines and four arcs of radius 0.5 about its corners, and the pieces
  // read back as obstacles give the same C-space once grown again.
  cs["curves"] = true;
  const std::vector<std::uint8_t> arcs_body = Json::to_cbor(cs);
  const auto arcs = c.Post("/v1/cspace/2d", {{"Accept", "application/cbor"}},
                           std::string(arcs_body.begin(), arcs_body.end()), "application/cbor");
  ASSERT_TRUE(arcs);
  ASSERT_EQ(arcs->status, 200) << arcs->body;
  const Json curves = Json::from_cbor(arcs->body)["curves"];
  EXPECT_EQ(curves["arcs"], 8);
  EXPECT_EQ(curves["lines"], 8);
  EXPECT_LE(curves["bound"].get<double>(), 12 * 0x1p-42);  // 2^-43 of the scene's magnitude, 11.5
  for (const Json& ring : curves["polygons"]) {
    for (const Json& piece : ring["outer"]) {
      if (!piece.contains("arc")) continue;
      EXPECT_GE(piece["arc"]["radius"].get<double>(), 0.5);
      EXPECT_LE(piece["arc"]["radius"].get<double>(), 0.5 + 1e-12);
    }
  }
  const Json point = {{"obstacles", curves["polygons"]}, {"robot", Json{{"disk", 1e-3}}}};
  const auto back = c.Post("/v1/cspace/2d", point.dump(), "application/json");
  ASSERT_TRUE(back);
  ASSERT_EQ(back->status, 200) << back->body;
  // Two 1 x 5.4 walls grown by 0.5 (5.4 + 6.4 + pi / 4 each), then by 1e-3
  // more: 2 x perimeter 15.94 x 1e-3 at most.
  const double exact = 2 * (5.4 + 6.4 + std::numbers::pi / 4);
  EXPECT_GE(Json::parse(back->body)["area"].get<double>(), exact);
  EXPECT_LE(Json::parse(back->body)["area"].get<double>(), exact + 0.035);
}

TEST_F(HttpE2e, CborAndMessagePackBodiesAndAnswers) {
  auto c = Client();
  const auto json = c.Post("/v1/minkowski/2d", kSumBody.dump(), "application/json");
  ASSERT_TRUE(json);
  Json want = Json::parse(json->body);
  want["stats"].erase("elapsed_ms");
  struct Case {
    const char* type;
    std::vector<std::uint8_t> (*encode)(const Json&);
    Json (*decode)(const std::string&);
    char array_of_one;  // the byte that opens an array of one element
  };
  const Case cases[] = {
      {"application/cbor", [](const Json& j) { return Json::to_cbor(j); },
       [](const std::string& b) { return Json::from_cbor(b); }, '\x81'},
      {"application/msgpack", [](const Json& j) { return Json::to_msgpack(j); },
       [](const std::string& b) { return Json::from_msgpack(b); }, '\x91'},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.type);
    const std::vector<std::uint8_t> bytes = k.encode(kSumBody);
    const std::string body(bytes.begin(), bytes.end());
    const auto r = c.Post("/v1/minkowski/2d", {{"Accept", k.type}}, body, k.type);
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200);
    EXPECT_EQ(r->get_header_value("Content-Type"), k.type);
    EXPECT_TRUE(r->has_header("Server-Timing"));
    Json got = k.decode(r->body);
    got["stats"].erase("elapsed_ms");
    EXPECT_EQ(got, want);
    // A binary request answered as JSON (no Accept), and the reverse.
    const auto as_json = c.Post("/v1/minkowski/2d", body, k.type);
    ASSERT_TRUE(as_json);
    EXPECT_EQ(as_json->get_header_value("Content-Type"), "application/json");
    Json got_json = Json::parse(as_json->body);
    got_json["stats"].erase("elapsed_ms");
    EXPECT_EQ(got_json, want);
    const auto binary_answer =
        c.Post("/v1/minkowski/2d", {{"Accept", k.type}}, kSumBody.dump(), "application/json");
    ASSERT_TRUE(binary_answer);
    Json got_binary = k.decode(binary_answer->body);
    got_binary["stats"].erase("elapsed_ms");
    EXPECT_EQ(got_binary, want);
    // Errors: malformed, truncated, too deep; all problem+json.
    ExpectProblem(
        c.Post("/v1/minkowski/2d", {{"Accept", k.type}}, body.substr(0, body.size() / 2), k.type),
        400);
    ExpectProblem(c.Post("/v1/minkowski/2d", std::string(100000, k.array_of_one), k.type), 400);
  }
}

// curl's default content type is form-encoded; httplib caps such bodies at
// 8 KiB unless the body is read as a stream. A 40-vertex polygon body is
// larger than that and must still be parsed as JSON.
TEST_F(HttpE2e, FormContentTypeIsParsedAsJsonWhateverItsSize) {
  Json big = {{"outer", Json::array()}};
  for (int i = 0; i < 400; ++i) {
    const double t = 2 * M_PI * i / 400;
    big["outer"].push_back({1000.123456789 * std::cos(t), 1000.123456789 * std::sin(t)});
  }
  const std::string body = Json{{"a", big}, {"b", kSquare}}.dump();
  ASSERT_GT(body.size(), 8192u);
  auto r = Client().Post("/v1/minkowski/2d", body, "application/x-www-form-urlencoded");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body.substr(0, 300);
}

TEST_F(HttpE2e, MalformedJsonIs400) {
  ExpectProblem(Client().Post("/v1/minkowski/2d", "{not json", "application/json"), 400);
}

TEST_F(HttpE2e, SchemaViolationIs422WithPointer) {
  const Json body = {{"a", kSquare}, {"b", {{"outer", {{0, 0}, {1, true}, {1, 1}}}}}};
  auto r = Client().Post("/v1/minkowski/2d", body.dump(), "application/json");
  ExpectProblem(r, 422);
  EXPECT_EQ(Json::parse(r->body)["errors"][0]["pointer"], "/b/outer/1/1");
}

TEST_F(HttpE2e, InvalidGeometryIs422WithPointers) {
  const Json body = {{"a", {{"outer", {{0, 0}, {1, 1}, {1, 0}, {0, 1}}}}}, {"b", kSquare}};
  auto r = Client().Post("/v1/minkowski/2d", body.dump(), "application/json");
  ExpectProblem(r, 422);
  const Json p = Json::parse(r->body);
  EXPECT_EQ(p["code"], "self_intersection");
  EXPECT_EQ(p["errors"][0]["pointer"], "/a/outer/0");
  EXPECT_EQ(p["errors"][1]["pointer"], "/a/outer/2");
}

TEST_F(HttpE2e, BodyOverTheLimitIs413) {
  const std::string body(2u << 20, ' ');  // 2 MiB against --max-body-mb 1
  ExpectProblem(Client().Post("/v1/minkowski/2d", body, "application/json"), 413);
}

TEST_F(HttpE2e, UnknownRouteIs404) {
  ExpectProblem(Client().Get("/v1/nope"), 404);
  ExpectProblem(Client().Post("/v2/minkowski/2d", "{}", "application/json"), 404);
}

TEST_F(HttpE2e, WrongMethodIs405WithAllow) {
  auto r = Client().Get("/v1/minkowski/2d");
  ExpectProblem(r, 405);
  EXPECT_EQ(r->get_header_value("Allow"), "POST");
  ExpectProblem(Client().Delete("/v1/health"), 405);
}

TEST_F(HttpE2e, KeepAliveServesManyRequestsOnOneConnection) {
  httplib::Client c("127.0.0.1", server_->port());
  c.set_keep_alive(true);
  c.set_tcp_nodelay(true);  // headers and body are separate writes
  for (int i = 0; i < 50; ++i) {
    auto r = c.Post("/v1/minkowski/2d", kSumBody.dump(), "application/json");
    ASSERT_TRUE(r) << "request " << i;
    ASSERT_EQ(r->status, 200);
  }
}

// A client socket written and read by hand, every read bounded by
// `timeout_s` so that an answer the server holds back fails the test.
class RawSocket {
 public:
  RawSocket(int port, int timeout_s) : fd_(socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<uint16_t>(port));
    inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
    timeval timeout{timeout_s, 0};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    connected_ = connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  }
  ~RawSocket() { close(fd_); }
  bool connected() const { return connected_; }
  bool Send(const std::string& s) {
    return send(fd_, s.data(), s.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(s.size());
  }
  // Reads until `text` holds `n` whole answers (heads with Content-Length
  // bodies; 1xx heads count as answers); false on a timeout or a close.
  bool ReadAnswers(std::size_t n) {
    while (Answers() < n) {
      char buf[65536];
      const ssize_t got = recv(fd_, buf, sizeof buf, 0);
      if (got <= 0) return false;
      text.append(buf, static_cast<std::size_t>(got));
    }
    return true;
  }
  std::string text;

 private:
  std::size_t Answers() const {
    std::size_t count = 0;
    for (std::size_t at = 0;;) {
      const std::size_t head_end = text.find("\r\n\r\n", at);
      if (head_end == std::string::npos) return count;
      const std::string head = text.substr(at, head_end - at);
      std::size_t length = 0;
      if (const auto l = head.find("Content-Length: "); l != std::string::npos) {
        length = std::stoul(head.substr(l + 16));
      }
      if (text.size() < head_end + 4 + length) return count;
      at = head_end + 4 + length;
      ++count;
    }
  }
  int fd_;
  bool connected_ = false;
};

// The server may hold its writes back to send an answer in one piece; an
// interim "100 Continue" must still reach a client that waits for it before
// it sends its body, and pipelined requests each get their answer, in order.
TEST_F(HttpE2e, ContinueAndPipelinedAnswersAreNotHeldBack) {
  const std::string body = kSumBody.dump();
  {
    RawSocket s(server_->port(), 2);  // the server's read timeout is 5 s
    ASSERT_TRUE(s.connected());
    ASSERT_TRUE(
        s.Send("POST /v1/minkowski/2d HTTP/1.1\r\nHost: x\r\nContent-Type: "
               "application/json\r\nExpect: 100-continue\r\nContent-Length: " +
               std::to_string(body.size()) + "\r\n\r\n"));
    ASSERT_TRUE(s.ReadAnswers(1)) << "no interim answer: " << s.text;
    EXPECT_EQ(s.text.rfind("HTTP/1.1 100 Continue\r\n", 0), 0u) << s.text;
    ASSERT_TRUE(s.Send(body));
    ASSERT_TRUE(s.ReadAnswers(2)) << s.text;
    const auto final_head = s.text.find("HTTP/1.1 200 OK\r\n");
    ASSERT_NE(final_head, std::string::npos) << s.text;
    EXPECT_NE(s.text.find("\"area\":5.0", final_head), std::string::npos) << s.text;
  }
  {
    RawSocket s(server_->port(), 2);
    ASSERT_TRUE(s.connected());
    const std::string sum =
        "POST /v1/minkowski/2d HTTP/1.1\r\nHost: x\r\nContent-Type: "
        "application/json\r\nContent-Length: " +
        std::to_string(body.size()) + "\r\n\r\n" + body;
    ASSERT_TRUE(s.Send(sum + "GET /v1/health HTTP/1.1\r\nHost: x\r\n\r\n" + sum));
    ASSERT_TRUE(s.ReadAnswers(3)) << s.text;
    const auto first = s.text.find("\"area\":5.0");
    const auto health = s.text.find("\"status\":\"ok\"");
    const auto third = s.text.find("\"area\":5.0", first + 1);
    ASSERT_NE(first, std::string::npos) << s.text;
    ASSERT_NE(health, std::string::npos) << s.text;
    EXPECT_LT(first, health);
    EXPECT_LT(health, third);
    EXPECT_NE(third, std::string::npos);
  }
}

// Clients that close as soon as their answer is in: the worker that served
// a connection re-arms it and then takes the lock to let go of it, and in
// between another worker may take up the client's end of stream and close
// the connection. The first must not reach the closed connection (found in
// review; a use after free that ASan reports when the window is hit, which
// these 4 x 300 short connections, each also sending a second request on a
// kept-alive one, make likely but not certain). Every answer must arrive and
// the server stay up.
TEST_F(HttpE2e, ClientsThatCloseRightAfterTheirAnswerAreServed) {
  const std::string request = "GET /v1/health HTTP/1.1\r\nHost: x\r\n\r\n";
  std::atomic<int> answered{0};
  std::vector<std::thread> clients;
  for (int t = 0; t < 4; ++t) {
    clients.emplace_back([&] {
      for (int i = 0; i < 300; ++i) {
        RawSocket s(server_->port(), 10);
        if (!s.connected() || !s.Send(request) || !s.ReadAnswers(1)) continue;
        if (i % 2 == 0 && (!s.Send(request) || !s.ReadAnswers(2))) continue;
        ++answered;
      }  // closed here, right after the answer
    });
  }
  for (std::thread& c : clients) c.join();
  EXPECT_EQ(answered.load(), 1200);
  httplib::Client c("127.0.0.1", server_->port());
  const auto health = c.Get("/v1/health");
  ASSERT_TRUE(health) << "the server is down";
  EXPECT_EQ(health->status, 200);
}

std::string RunCli(const std::string& args, int* exit_code) {
  const std::string cmd = std::string(CSPACE_CLI_BIN) + " " + args;
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int status = pclose(p);
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

Json WithoutTiming(Json j) {
  if (j.contains("stats")) {
    j["stats"].erase("elapsed_ms");
    j["stats"].erase("layers_ms");
  }
  return j;
}

TEST_F(HttpE2e, CliAnswersLikeTheServer) {
  const std::string file = ::testing::TempDir() + "/cspace-cli-body.json";
  std::ofstream(file) << kSumBody.dump();
  int code = -1;
  const std::string out = RunCli("minkowski2d --in " + file, &code);
  EXPECT_EQ(code, 0);
  auto r = Client().Post("/v1/minkowski/2d", kSumBody.dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(WithoutTiming(Json::parse(out)), WithoutTiming(Json::parse(r->body)));

  // stdin, and an error: the same problem body, exit code 1.
  const std::string bad = ::testing::TempDir() + "/cspace-cli-bad.json";
  std::ofstream(bad) << "{\"a\": 3}";
  const std::string err = RunCli("minkowski2d --in - < " + bad, &code);
  EXPECT_EQ(code, 1);
  auto rb = Client().Post("/v1/minkowski/2d", "{\"a\": 3}", "application/json");
  EXPECT_EQ(Json::parse(err), Json::parse(rb->body));
}

TEST_F(HttpE2e, CspaceOfNonConvexObstaclesWithHoles) {
  std::ifstream in(std::string(CSPACE_TEST_DATA_DIR) + "/cspace2d_l_and_box.json");
  const Json body = Json::parse(in);
  auto r = Client().Post("/v1/cspace/2d", body.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const Json j = Json::parse(r->body);
  // L-shape dilated by the unit square: [-0.5,4.5]x[-0.5,1.5] u [-0.5,1.5]x[-0.5,4.5].
  // Box with a 1x2 hole: [5.5,8.5]x[-0.5,3.5]; a unit robot just fits the hole's width,
  // so the hole fills.
  ASSERT_EQ(j["obstacles"].size(), 2u);
  EXPECT_NEAR(j["area"].get<double>(), (10.0 + 10.0 - 4.0) + 12.0, 1e-12);
  // The CLI answers the same.
  int code = -1;
  const std::string out = RunCli(
      std::string("cspace2d --in ") + CSPACE_TEST_DATA_DIR + "/cspace2d_l_and_box.json", &code);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(WithoutTiming(Json::parse(out)), WithoutTiming(j));
}

TEST_F(HttpE2e, CliRunsMovingAiScenarios) {
  int code = -1;
  const std::string maps = std::string(CSPACE_TEST_DATA_DIR) + "/maps/";
  const std::string out =
      RunCli("movingai " + maps + "corner.map " + maps + "corner.scen 2>&1", &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("\n4 passed, 0 failed\n"), std::string::npos) << out;
  const std::string any = RunCli(
      "movingai " + maps + "corner.map " + maps + "corner.scen --search any_angle 2>&1", &code);
  EXPECT_EQ(code, 0) << any;
  EXPECT_NE(any.find("\n4 passed, 0 failed\n"), std::string::npos) << any;
  // The exact shortest paths: never longer than the 8-connected optimum.
  const std::string exact =
      RunCli("movingai " + maps + "corner.map " + maps + "corner.scen --search exact 2>&1", &code);
  EXPECT_EQ(code, 0) << exact;
  EXPECT_NE(exact.find("\n4 passed, 0 failed\n"), std::string::npos) << exact;
  // A wrong optimal length fails, and says which scenario.
  const std::string bad = ::testing::TempDir() + "/cspace-bad.scen";
  std::ofstream(bad) << "version 1\n0\tcorner.map\t5\t3\t0\t0\t4\t2\t5.41421356\n";
  const std::string out2 = RunCli("movingai " + maps + "corner.map " + bad + " 2>&1", &code);
  EXPECT_EQ(code, 1);
  EXPECT_NE(out2.find("scenario 1"), std::string::npos) << out2;
  EXPECT_NE(out2.find("0 passed, 1 failed"), std::string::npos) << out2;
}

TEST_F(HttpE2e, CliExampleFromTestData) {
  int code = -1;
  const std::string out = RunCli(
      std::string("minkowski2d --in ") + CSPACE_TEST_DATA_DIR + "/minkowski2d_hexagon_square.json",
      &code);
  ASSERT_EQ(code, 0) << out;
  // Regular hexagon of circumradius 1 (+) the square [-1,1]^2.
  const double hexagon = 3.0 * std::sqrt(3.0) / 2.0;
  const double mixed = 2.0 * (2.0 + std::sqrt(3.0));  // perimeter-width terms
  EXPECT_NEAR(Json::parse(out)["area"].get<double>(), hexagon + mixed + 4.0, 1e-9);
}

// Cube [-1,1]^3 (+) unit octahedron over HTTP: JSON and OBJ (query and body
// forms), and the CLI answers the same bytes.
TEST_F(HttpE2e, MinkowskiSum3dJsonAndObj) {
  const std::string file = std::string(CSPACE_TEST_DATA_DIR) + "/minkowski3d_cube_octahedron.json";
  std::ifstream in(file);
  const Json body = Json::parse(in);
  auto r = Client().Post("/v1/minkowski/3d", body.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const Json j = Json::parse(r->body);
  EXPECT_EQ(j["faces"].size(), 26u);
  EXPECT_NEAR(j["volume"].get<double>(), 8.0 + 24.0 + 12.0 + 8.0 / 6.0, 1e-12);

  auto obj = Client().Post("/v1/minkowski/3d?format=obj", body.dump(), "application/json");
  ASSERT_TRUE(obj);
  EXPECT_EQ(obj->status, 200);
  EXPECT_EQ(obj->get_header_value("Content-Type"), "model/obj");
  EXPECT_NE(obj->body.find("\nv "), std::string::npos);
  EXPECT_NE(obj->body.find("\nf "), std::string::npos);

  int code = -1;
  const std::string cli = RunCli("minkowski3d --in " + file, &code);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(WithoutTiming(Json::parse(cli)), WithoutTiming(j));
  const std::string cli_obj = RunCli("minkowski3d --format obj --in " + file, &code);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(cli_obj, obj->body);

  auto bad = Client().Post(
      "/v1/cspace/3d",
      R"({"obstacles": [{"vertices": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]]}], "robot": {"vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]]}})",
      "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 422);
  EXPECT_NE(bad->body.find("/obstacles/0"), std::string::npos) << bad->body;
}

TEST_F(HttpE2e, Plan3dServerAndCliAgree) {
  const std::string file = std::string(CSPACE_TEST_DATA_DIR) + "/plan3d_wall.json";
  std::ifstream in(file);
  const Json body = Json::parse(in);
  auto r = Client().Post("/v1/plan/3d", body.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const Json j = Json::parse(r->body);
  EXPECT_EQ(j["status"], "found");
  int code = -1;
  const std::string cli = RunCli("plan3d --in " + file, &code);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(WithoutTiming(Json::parse(cli)), WithoutTiming(j));
}

// A rod 1.6 long turning the corner of a 1-wide L corridor
// (tests/data/plan_se2_corridor.json) through the real server and the CLI:
// the same plan, and every pose of it, and of its motions sampled 200 times
// each, keeps 41 points along the rod's long sides out of the walls.
TEST_F(HttpE2e, TurningRodThroughTheServerAndTheCli) {
  const std::string file = std::string(CSPACE_TEST_DATA_DIR) + "/plan_se2_corridor.json";
  std::ifstream in(file);
  const Json body = Json::parse(in);
  auto r = Client().Post("/v1/plan/se2", body.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_GT(ServerTiming(r).at("validate"), 0) << r->get_header_value("Server-Timing");
  const Json j = Json::parse(r->body);
  ASSERT_EQ(j["status"], "found");
  int code = -1;
  const std::string cli = RunCli("planse2 --in " + file, &code);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(WithoutTiming(Json::parse(cli)), WithoutTiming(j));

  auto in_wall = [&body](double x, double y) {
    for (const Json& o : body["obstacles"]) {
      const Json& v = o["outer"];
      if (x >= v[0][0].get<double>() && x <= v[2][0].get<double>() && y >= v[0][1].get<double>() &&
          y <= v[2][1].get<double>())
        return true;
    }
    return false;
  };
  auto pose_collides = [&](double x, double y, double theta) {
    const double c = std::cos(theta), s = std::sin(theta);
    for (int i = 0; i <= 40; ++i) {
      const double u = -0.8 + 1.6 * i / 40;
      for (const double w : {-0.05, 0.05}) {
        if (in_wall(x + c * u - s * w, y + s * u + c * w)) return true;
      }
    }
    return false;
  };
  const Json& path = j["path"];
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Json &a = path[k - 1], &b = path[k];
    const double turn = std::remainder(b[2].get<double>() - a[2].get<double>(), 2 * M_PI);
    for (int i = 0; i <= 200; ++i) {
      const double t = i / 200.0;
      const double x = a[0].get<double>() * (1 - t) + b[0].get<double>() * t;
      const double y = a[1].get<double>() * (1 - t) + b[1].get<double>() * t;
      ASSERT_FALSE(pose_collides(x, y, a[2].get<double>() + t * turn))
          << "motion " << k << " t " << t;
    }
  }
}

// Map files: `cspace planse2 --map` reads a ROS map's YAML and the image
// beside it, `--map F.map` a Moving AI map; the server answers the same
// requests with the files inline.
TEST_F(HttpE2e, MapFilesThroughTheCliAndTheServer) {
  const std::string file = std::string(CSPACE_TEST_DATA_DIR) + "/plan_se2_ros_map.json";
  const std::string yaml = std::string(CSPACE_TEST_DATA_DIR) + "/maps/ros/tb3_sandbox.yaml";
  int code = -1;
  const std::string cli = RunCli("planse2 --in " + file + " --map " + yaml, &code);
  ASSERT_EQ(code, 0) << cli;
  Json body = Json::parse(ReadFileBytes(file));
  body["map"] = {{"yaml", ReadFileBytes(yaml)},
                 {"pgm", server::Base64Encode(ReadFileBytes(std::string(CSPACE_TEST_DATA_DIR) +
                                                            "/maps/ros/tb3_sandbox.pgm"))}};
  auto r = Client().Post("/v1/plan/se2", body.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const Json j = Json::parse(r->body);
  EXPECT_EQ(j["status"], "found");
  EXPECT_EQ(j["map"]["resolution"], 0.05);
  EXPECT_EQ(WithoutTiming(Json::parse(cli)), WithoutTiming(j));
  RunCli("planse2 --in " + file + " --map /nonexistent/map.yaml", &code);
  EXPECT_EQ(code, 2);

  // A Moving AI .map file the same way, on the 2D planner.
  const std::string movingai = std::string(CSPACE_TEST_DATA_DIR) + "/maps/corridor.map";
  const std::string plan_file = ::testing::TempDir() + "/cspace-cli-movingai.json";
  std::ofstream(plan_file) << Json({{"start", {0, 1}}, {"goal", {6, 1}}}).dump();
  const std::string plan_cli = RunCli("plan2d --in " + plan_file + " --map " + movingai, &code);
  ASSERT_EQ(code, 0) << plan_cli;
  const Json plan_body = {
      {"grid", {{"movingai", ReadFileBytes(movingai)}}}, {"start", {0, 1}}, {"goal", {6, 1}}};
  r = Client().Post("/v1/plan/2d", plan_body.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(Json::parse(r->body)["length"], 6.0);
  EXPECT_EQ(WithoutTiming(Json::parse(plan_cli)), WithoutTiming(Json::parse(r->body)));
  // A ROS map is refused on the 2D planner, which has no world-units form.
  RunCli("plan2d --in " + plan_file + " --map " + yaml, &code);
  EXPECT_EQ(code, 2);
}

// A C-space grid through the real server and through `cspace cspacegrid`:
// the same cells, and a Server-Timing header on the answer.
TEST_F(HttpE2e, CspaceGridOverHttpAndCli) {
  const Json body = {{"frame", {{"origin", {-1, -1, -1}}, {"cell", 0.05}, {"size", {40, 40, 40}}}},
                     {"obstacle", {{"solid", {{"periodic", {{"family", "G"}}}}}}},
                     {"robot", {{"polytope", {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}}}}}};
  auto r = Client().Post("/v1/cspace/grid", body.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_NE(r->get_header_value("Server-Timing").find("compute"), std::string::npos);
  const Json answer = Json::parse(r->body);
  EXPECT_GT(answer["occupied"].get<std::size_t>(), 0u);
  EXPECT_LT(answer["occupied"].get<std::size_t>(), 50u * 50 * 50);
  const std::string file = ::testing::TempDir() + "/cspace-cli-grid.json";
  std::ofstream(file) << body.dump();
  int code = -1;
  const std::string out = RunCli("cspacegrid --in " + file, &code);
  ASSERT_EQ(code, 0) << out.substr(0, 300);
  EXPECT_EQ(WithoutTiming(Json::parse(out)), WithoutTiming(answer));
  ExpectProblem(Client().Post("/v1/cspace/grid", R"({"frame": 1})", "application/json"), 422);
}

}  // namespace
}  // namespace cspace::testing
