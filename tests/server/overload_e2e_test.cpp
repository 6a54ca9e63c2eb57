// Hostile clients against the real server (issue 18): many expensive
// computations at once, a thousand idle connections, a token with a NUL after
// it. Cheap routes must keep answering; the bounds below are hang detectors
// ten times the targets, not timings (the figures are measured by
// tests/bench/overload.sh).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "prism_bodies.h"
#include "server_process.h"

namespace cspace::testing {
namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/cspace-overload-" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

// A spiky star: n vertices alternating between radius r and r * inner.
Json Star(int n, double r, double inner) {
  Json ring = Json::array();
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n, rr = i % 2 ? r * inner : r;
    ring.push_back({rr * std::cos(a), rr * std::sin(a)});
  }
  return {{"outer", ring}};
}

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The slowest of 20 health requests on one connection, in ms; a negative
// value when one got no answer or not 200.
double WorstHealthMs(int port) {
  httplib::Client health("127.0.0.1", port);
  health.set_read_timeout(30, 0);
  double worst = 0;
  for (int i = 0; i < 20; ++i) {
    const auto t0 = Clock::now();
    const auto r = health.Get("/v1/health");
    if (!r || r->status != 200) return -1;
    worst = std::max(worst, MsSince(t0));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return worst;
}

int Connect(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

// The whole answer to a raw request (the server closes after it).
std::string RawExchange(int port, const std::string& request) {
  const int fd = Connect(port);
  if (fd < 0) return {};
  timeval tv{10, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  (void)!write(fd, request.data(), request.size());
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = read(fd, buf, sizeof buf)) > 0;) out.append(buf, static_cast<size_t>(n));
  close(fd);
  return out;
}

TEST(OverloadE2e, HealthAnswersWhileSeventyExpensiveSumsRun) {
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", FreshDir("seventy"), "--no-access-log",
                                           "--no-demo-scene", "--compute-queue", "8"});
  ASSERT_TRUE(server.ok());
  // Each sum runs until its 0.5 s deadline (star 2000 + star 400 takes
  // longer than that alone).
  const std::string body =
      Json{{"a", Star(2000, 10, 0.3)}, {"b", Star(400, 2, 0.4)}, {"timeout_ms", 500}}.dump();
  std::atomic<int> done{0}, refused{0}, other{0};
  std::vector<std::thread> clients;
  for (int i = 0; i < 70; ++i) {
    clients.emplace_back([&] {
      httplib::Client c("127.0.0.1", server.port());
      c.set_read_timeout(120, 0);
      const auto r = c.Post("/v1/minkowski/2d", body, "application/json");
      if (r && r->status == 503 && r->has_header("Retry-After")) {
        ++refused;
      } else if (r && (r->status == 200 || r->status == 503)) {
        ++done;
      } else {
        ++other;
      }
    });
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double worst = WorstHealthMs(server.port());
  for (std::thread& t : clients) t.join();
  EXPECT_GE(worst, 0) << "a health request failed with 70 sums in flight";
  EXPECT_LT(worst, 1000) << "health took " << worst << " ms with 70 sums in flight";
  EXPECT_EQ(other, 0);
  EXPECT_GT(refused, 0) << "with 2 slots and a queue of 8, some of 70 must be refused";
  EXPECT_GT(done, 0);
  httplib::Client c("127.0.0.1", server.port());
  const auto metrics = c.Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_NE(metrics->body.find("cspace_admission_refused_total"), std::string::npos);
}

// Whether the admission memory gauge on /metrics passes `bytes` within
// `tries` polls, `pause` apart.
bool AwaitAdmittedMemory(httplib::Client& probe, double bytes, int tries,
                         std::chrono::milliseconds pause) {
  const std::string key = "\ncspace_admission_memory_bytes ";  // the sample, not its # HELP
  for (int i = 0; i < tries; ++i) {
    const auto m = probe.Get("/metrics");
    const auto at = m ? m->body.find(key) : std::string::npos;
    if (at != std::string::npos && std::stod(m->body.substr(at + key.size())) > bytes) return true;
    std::this_thread::sleep_for(pause);
  }
  return false;
}

// Planning grids count against the memory budget (issue 19): with 16 MB for
// all computations, a 3 M-cell plan (78 MB: it runs alone) and a 0.5 M-cell
// plan (13 MB) sent just after it do not run side by side. The small one is
// quick (its start sees its goal) and the large one slow (a wall leaves no
// path: half the grid is searched), so without the budget the small one would
// answer while the large one still computes; with it, it waits for the large
// one's memory, which is given back only after the large one's computation
// (its stats.elapsed_ms, counted from after its request was sent) ends.
TEST(OverloadE2e, PlanningGridsWaitForTheMemoryBudget) {
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", FreshDir("grids"), "--no-access-log",
                                           "--no-demo-scene", "--memory-mb", "16"});
  ASSERT_TRUE(server.ok());
  const Json square = {{"outer", {{-0.25, -0.25}, {0.25, -0.25}, {0.25, 0.25}, {-0.25, 0.25}}}};
  const Json wall = {{"outer", {{500, -10}, {501, -10}, {501, 2010}, {500, 2010}}}};
  const Json large = {{"obstacles", {wall}}, {"robot", square},
                      {"start", {10, 10}},   {"goal", {990, 10}},
                      {"resolution", 1},     {"bounds", {{"min", {0, 0}}, {"max", {1500, 2000}}}}};
  const Json small = {{"obstacles", Json::array()},
                      {"robot", square},
                      {"start", {10, 10}},
                      {"goal", {20, 10}},
                      {"resolution", 1},
                      {"bounds", {{"min", {0, 0}}, {"max", {1000, 500}}}}};
  Clock::time_point small_done{};
  std::string large_status, small_status;
  double large_ms = 0, small_ms = 0;
  auto run = [&](const Json& body, Clock::time_point* done, std::string* status, double* ms) {
    httplib::Client c("127.0.0.1", server.port());
    c.set_read_timeout(120, 0);
    const auto r = c.Post("/v1/plan/2d", body.dump(), "application/json");
    *done = Clock::now();
    const Json answer = r ? Json::parse(r->body, nullptr, false) : Json();
    *status = r ? std::to_string(r->status) + " " + answer.value("status", "") : "no answer";
    *ms = r && answer.contains("stats") ? answer["stats"].value("elapsed_ms", 0.0) : 0.0;
  };
  Clock::time_point large_done{};
  const Clock::time_point large_sent = Clock::now();
  std::thread first(run, large, &large_done, &large_status, &large_ms);
  // The small plan is sent once the large one holds its grid's memory.
  httplib::Client probe("127.0.0.1", server.port());
  const bool held = AwaitAdmittedMemory(probe, 70e6, 2000, std::chrono::milliseconds(5));
  if (!held) first.join();
  ASSERT_TRUE(held) << "the large plan never held its grid's memory";
  std::thread second(run, small, &small_done, &small_status, &small_ms);
  first.join();
  second.join();
  EXPECT_EQ(large_status, "200 no_path");
  EXPECT_EQ(small_status, "200 found");
  const auto large_computed =
      large_sent + std::chrono::microseconds(static_cast<long long>(large_ms * 1000));
  EXPECT_GE(small_done, large_computed)
      << "the small plan (" << small_ms << " ms) ran beside the large one (" << large_ms << " ms)";
  // Every byte taken, the grids' included, is given back.
  httplib::Client c("127.0.0.1", server.port());
  const auto metrics = c.Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_NE(metrics->body.find("cspace_admission_memory_bytes 0\n"), std::string::npos);
}

// A disk robot among a star of 1000 sharp tips rounded by 1, at tolerance
// 8e-9: a 70 KB body whose offset curve and trimming ask for gigabytes.
Json SharpRoundedStar() {
  Json star = Json::array();
  for (int k = 0; k < 2000; ++k) {
    const double r = k % 2 == 0 ? 1.0 : 0.3, t = k * M_PI / 1000;
    star.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return {{"obstacles", {{{"polygon", {{"outer", star}}}, {"radius", 1}}}},
          {"robot", {{"disk", 0.01}, {"center", {0, 0}}}},
          {"tolerance", 8e-9}};
}

// The memory budget also counts what a computation learns it needs (issue
// 11: a 70 KB body whose offset curve and its trimming hold gigabytes was
// admitted for the 3 MB its size suggests, and others ran beside it). A
// disk robot among a rounded star of 1000 sharp tips at tolerance 8e-9: the
// offset asks for about 2 GB, so with 256 MB for all computations a small
// sum sent once that is counted waits until the large request has left at
// its deadline (5 s after it was sent, at the earliest), then answers.
TEST(OverloadE2e, AnOffsetLargerThanItsBodyMakesOthersWaitForTheMemory) {
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", FreshDir("offset"), "--no-access-log",
                                           "--no-demo-scene", "--memory-mb", "256"});
  ASSERT_TRUE(server.ok());
  Json large = SharpRoundedStar();
  large["timeout_ms"] = 5000;
  const Json square = {{"outer", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}}};
  const Json small = {{"obstacles", {square}}, {"robot", square}};
  int large_status = 0, small_status = 0;
  Clock::time_point small_done{};
  auto post = [&](const Json& body, int* status, Clock::time_point* done) {
    httplib::Client c("127.0.0.1", server.port());
    c.set_read_timeout(120, 0);
    const auto r = c.Post("/v1/cspace/2d", body.dump(), "application/json");
    *status = r ? r->status : 0;
    if (done != nullptr) *done = Clock::now();
  };
  const Clock::time_point large_sent = Clock::now();
  std::thread first(post, large, &large_status, nullptr);
  httplib::Client probe("127.0.0.1", server.port());
  const bool held = AwaitAdmittedMemory(probe, 256e6, 4000, std::chrono::milliseconds(1));
  if (!held) first.join();
  ASSERT_TRUE(held) << "the offset's memory was never counted past the budget";
  std::thread second(post, small, &small_status, &small_done);
  first.join();
  second.join();
  EXPECT_EQ(large_status, 503);  // its deadline
  EXPECT_EQ(small_status, 200);
  EXPECT_GE(small_done, large_sent + std::chrono::milliseconds(5000))
      << "the small sum ran beside the offset, "
      << std::chrono::duration<double, std::milli>(small_done - large_sent).count()
      << " ms after it was sent";
  const auto metrics = probe.Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_NE(metrics->body.find("cspace_admission_memory_bytes 0\n"), std::string::npos);
}

// Two such offsets admitted side by side on 3000 MB: the first to reach its
// trimming segments takes about 2 GB, and the second's ask must wait. It
// waits no longer than its own deadline (2 s): a 503 timeout then, not the
// admission's 30 s wait or the first one's 6 s. (Should the first also wait
// for memory while the second waits, the second, holding less, gives way at
// once: a 503 overloaded, sooner still.)
TEST(OverloadE2e, AComputationWaitingForMemoryStopsAtItsDeadline) {
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", FreshDir("offset2"), "--no-access-log",
                                           "--no-demo-scene", "--memory-mb", "3000"});
  ASSERT_TRUE(server.ok());
  Json first = SharpRoundedStar(), second = SharpRoundedStar();
  first["timeout_ms"] = 6000;
  second["timeout_ms"] = 2000;
  int first_status = 0, second_status = 0;
  std::string second_code;
  Clock::time_point second_done{};
  auto post = [&](const Json& body, int* status, std::string* code, Clock::time_point* done) {
    httplib::Client c("127.0.0.1", server.port());
    c.set_read_timeout(120, 0);
    const auto r = c.Post("/v1/cspace/2d", body.dump(), "application/json");
    *status = r ? r->status : 0;
    if (code != nullptr && r) *code = Json::parse(r->body, nullptr, false).value("code", "");
    if (done != nullptr) *done = Clock::now();
  };
  std::thread a(post, first, &first_status, nullptr, nullptr);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const Clock::time_point second_sent = Clock::now();
  std::thread b(post, second, &second_status, &second_code, &second_done);
  b.join();
  a.join();
  EXPECT_EQ(first_status, 503);
  EXPECT_EQ(second_status, 503);
  EXPECT_TRUE(second_code == "timeout" || second_code == "overloaded") << second_code;
  const double waited =
      std::chrono::duration<double, std::milli>(second_done - second_sent).count();
  EXPECT_LT(waited, 4000) << "the second offset waited for memory past its deadline";
}

// Two 3D sums that each come to need more memory than the other leaves
// (about 210 MB each on a 256 MB budget) would both wait out the admission's
// 30 s and both be refused. The one holding less gives way at once (503
// overloaded), and the other is answered.
TEST(OverloadE2e, TwoSumsThatNeedEachOthersMemoryDoNotWaitForEachOther) {
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", FreshDir("stall"), "--no-access-log",
                                           "--no-demo-scene", "--memory-mb", "256"});
  ASSERT_TRUE(server.ok());
  const std::string body = CrossedPrisms(1000).dump();
  int status[2] = {0, 0};
  std::string code[2];
  auto post = [&](int k) {
    httplib::Client c("127.0.0.1", server.port());
    c.set_read_timeout(120, 0);
    const auto r = c.Post("/v1/minkowski/3d", body, "application/json");
    status[k] = r ? r->status : 0;
    if (r && r->status != 200) code[k] = Json::parse(r->body, nullptr, false).value("code", "");
  };
  const Clock::time_point sent = Clock::now();
  std::thread first(post, 0), second(post, 1);
  first.join();
  second.join();
  const double took = std::chrono::duration<double, std::milli>(Clock::now() - sent).count();
  EXPECT_EQ((status[0] == 200) + (status[1] == 200), 1) << status[0] << " " << status[1];
  EXPECT_EQ(code[0] + code[1], "overloaded");
  EXPECT_LT(took, 20000) << "the two sums waited for each other";
  httplib::Client probe("127.0.0.1", server.port());
  const auto metrics = probe.Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_NE(metrics->body.find("cspace_admission_memory_stalls_broken_total 1\n"),
            std::string::npos);
  EXPECT_NE(metrics->body.find("cspace_admission_memory_bytes 0\n"), std::string::npos);
}

TEST(OverloadE2e, HealthAnswersBesideAThousandIdleConnections) {
  rlimit lim{};
  getrlimit(RLIMIT_NOFILE, &lim);
  lim.rlim_cur = std::min<rlim_t>(lim.rlim_max, 8192);
  setrlimit(RLIMIT_NOFILE, &lim);
  ASSERT_GE(lim.rlim_cur, 1100u) << "the test needs 1100 file descriptors";
  ServerProcess server(CSPACE_SERVER_BIN,
                       {"--data-dir", FreshDir("idle"), "--no-access-log", "--no-demo-scene"});
  ASSERT_TRUE(server.ok());
  std::vector<int> idle;
  for (int i = 0; i < 1000; ++i) {
    const int fd = Connect(server.port());
    ASSERT_GE(fd, 0) << "connection " << i << " refused";
    idle.push_back(fd);
  }
  const double worst = WorstHealthMs(server.port());
  EXPECT_GE(worst, 0) << "a health request failed beside 1000 idle connections";
  EXPECT_LT(worst, 1000) << "health took " << worst << " ms beside 1000 idle connections";
  for (const int fd : idle) close(fd);
}

// A connection between requests holds no worker: with two workers at most,
// a hundred idle connections (fifty of them after a request, kept alive)
// and a client stalled halfway through its request headers, health still
// answers; a thread per connection would have none left for it.
TEST(OverloadE2e, IdleConnectionsHoldNoWorker) {
  ServerProcess server(CSPACE_SERVER_BIN,
                       {"--data-dir", FreshDir("workers"), "--no-access-log", "--no-demo-scene",
                        "--threads", "2", "--read-timeout-s", "60"});
  ASSERT_TRUE(server.ok());
  std::vector<int> idle;
  for (int i = 0; i < 100; ++i) {
    const int fd = Connect(server.port());
    ASSERT_GE(fd, 0);
    if (i % 2 == 0) {
      static constexpr char kHealth[] = "GET /v1/health HTTP/1.1\r\nHost: x\r\n\r\n";
      ASSERT_EQ(write(fd, kHealth, sizeof kHealth - 1), static_cast<ssize_t>(sizeof kHealth - 1));
      timeval tv{10, 0};
      setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
      char buf[1024];
      ASSERT_GT(read(fd, buf, sizeof buf), 0) << "no answer on connection " << i;
    }
    idle.push_back(fd);
  }
  const int stalled = Connect(server.port());
  ASSERT_GE(stalled, 0);
  static constexpr char kHalf[] = "GET /v1/health HTTP/1.1\r\nHo";
  ASSERT_EQ(write(stalled, kHalf, sizeof kHalf - 1), static_cast<ssize_t>(sizeof kHalf - 1));
  const double worst = WorstHealthMs(server.port());
  EXPECT_GE(worst, 0) << "a health request failed beside 100 idle connections";
  EXPECT_LT(worst, 1000) << "health took " << worst << " ms beside 100 idle connections";
  close(stalled);
  for (const int fd : idle) close(fd);
}

// Connections idle past --read-timeout-s are closed, before their first
// request and between requests.
TEST(OverloadE2e, IdleConnectionsAreClosedAfterTheReadTimeout) {
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", FreshDir("timeout"), "--no-access-log",
                                           "--no-demo-scene", "--read-timeout-s", "1"});
  ASSERT_TRUE(server.ok());
  const int fresh = Connect(server.port());
  const int used = Connect(server.port());
  ASSERT_GE(fresh, 0);
  ASSERT_GE(used, 0);
  static constexpr char kHealth[] = "GET /v1/health HTTP/1.1\r\nHost: x\r\n\r\n";
  ASSERT_EQ(write(used, kHealth, sizeof kHealth - 1), static_cast<ssize_t>(sizeof kHealth - 1));
  const auto t0 = Clock::now();
  for (const int fd : {fresh, used}) {
    timeval tv{10, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    std::string got;
    char buf[1024];
    ssize_t n;
    while ((n = read(fd, buf, sizeof buf)) > 0) got.append(buf, static_cast<size_t>(n));
    EXPECT_EQ(n, 0) << "not closed within 10 s";
    if (fd == used) {
      EXPECT_EQ(got.rfind("HTTP/1.1 200 OK", 0), 0u) << got;
    } else {
      EXPECT_TRUE(got.empty()) << got;
    }
    close(fd);
  }
  const double ms = MsSince(t0);
  EXPECT_GT(ms, 900) << "closed before the read timeout";
  EXPECT_LT(ms, 5000);
}

TEST(OverloadE2e, IdleConnectionsOfOneClientAreCapped) {
  ServerProcess server(CSPACE_SERVER_BIN,
                       {"--data-dir", FreshDir("cap"), "--no-access-log", "--no-demo-scene",
                        "--max-connections-per-client", "50"});
  ASSERT_TRUE(server.ok());
  std::vector<int> idle;
  for (int i = 0; i < 200; ++i) {
    const int fd = Connect(server.port());
    ASSERT_GE(fd, 0);
    idle.push_back(fd);
  }
  // An active client of the same address, past the cap, keeps being served.
  httplib::Client active("127.0.0.1", server.port());
  for (int i = 0; i < 10; ++i) {
    const auto r = active.Get("/v1/health");
    ASSERT_TRUE(r) << "the active connection was cut";
    EXPECT_EQ(r->status, 200);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  int closed = 0;
  for (const int fd : idle) {
    char c;
    timeval tv{2, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    closed += recv(fd, &c, 1, 0) <= 0 ? 1 : 0;
    close(fd);
  }
  EXPECT_GE(closed, 150) << "the server kept more than 50 idle connections of one client";
}

TEST(OverloadE2e, TokenWithANulAfterItIsRefused) {
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", FreshDir("nul"), "--no-access-log",
                                           "--no-demo-scene", "--token", "s3cret"});
  ASSERT_TRUE(server.ok());
  const std::string body =
      R"({"name":"x","dimension":2,"obstacles":[{"outer":[[0,0],[1,0],[0,1]]}]})";
  auto request = [&](const std::string& auth) {
    return "POST /v1/scenes HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n"
           "Authorization: " +
           auth +
           "\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) +
           "\r\n\r\n" + body;
  };
  for (const std::string& bad :
       {std::string("Bearer s3cret\0", 14), std::string("Bearer s3cret\0x", 15),
        std::string("Bearer s3cre"), std::string("Bearer s3cretX"), std::string("Bearer  s3cret"),
        std::string("Bearer s3cret\x7f", 14), std::string("Basic s3cret"), std::string("s3cret")}) {
    const std::string answer = RawExchange(server.port(), request(bad));
    ASSERT_FALSE(answer.empty());
    const std::string status = answer.substr(0, answer.find("\r\n"));
    EXPECT_TRUE(status.find(" 401 ") != std::string::npos ||
                status.find(" 400 ") != std::string::npos)
        << status;
  }
  httplib::Client c("127.0.0.1", server.port());
  const auto list = c.Get("/v1/scenes");
  ASSERT_TRUE(list);
  EXPECT_EQ(Json::parse(list->body)["total"], 0) << "a refused token stored a scene";
  // The scheme is case-insensitive; whitespace around a header value is not
  // part of it (RFC 9110), so these are the right token.
  for (const char* ok : {"Bearer s3cret", "bearer s3cret", "Bearer s3cret "}) {
    const std::string good = RawExchange(server.port(), request(ok));
    EXPECT_NE(good.find(" 201 "), std::string::npos) << ok << ": " << good.substr(0, 200);
  }
}

}  // namespace
}  // namespace cspace::testing
