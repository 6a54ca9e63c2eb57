// Faults at the edges (issue 19) against the real server and real SQLite
// files: storage errors on delete (an LD_PRELOAD shim failing the database's
// writes) and a full disk (a 1 MiB tmpfs), unusable data directories,
// requests from other sites' pages, Range and multipart bodies, a store
// served read-only.
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "server_process.h"

namespace cspace::testing {
namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

std::string FreshDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/cspace-faults-" + name;
  umount2(dir.c_str(), MNT_DETACH);  // a mount left by an earlier failed run
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const std::string kScene =
    R"({"name":"box","dimension":2,"obstacles":[{"outer":[[0,0],[1,0],[1,1],[0,1]]}]})";

std::string CreateScene(httplib::Client& c) {
  const auto r = c.Post("/v1/scenes", kScene, "application/json");
  if (!r || r->status != 201) return {};
  return Json::parse(r->body)["id"];
}

// Runs the server with `args` and returns its exit code and what it printed.
std::pair<int, std::string> RunServer(const std::string& prefix, const std::string& args) {
  const std::string cmd = "timeout 20 " + prefix + " " + CSPACE_SERVER_BIN +
                          " --port 0 --no-access-log " + args + " 2>&1; echo \"exit=$?\"";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[512];
  while (p && std::fgets(buf, sizeof buf, p)) out += buf;
  if (p) pclose(p);
  const auto at = out.rfind("exit=");
  return {at == std::string::npos ? -1 : std::atoi(out.c_str() + at + 5), out};
}

TEST(FaultsE2e, DeleteDuringAnIoErrorAnswers503AndKeepsTheScene) {
  const std::string dir = FreshDir("io");
  const std::string trigger = dir + "/fail-now";
  std::vector<std::string> env = {"LD_PRELOAD=" + std::string(CSPACE_FAULT_SHIM),
                                  "CSPACE_FAULT_TRIGGER=" + trigger,
                                  "ASAN_OPTIONS=verify_asan_link_order=0"};
  std::string id;
  {
    ServerProcess server(CSPACE_SERVER_BIN,
                         {"--data-dir", dir, "--no-access-log", "--no-demo-scene"}, env);
    ASSERT_TRUE(server.ok());
    httplib::Client c("127.0.0.1", server.port());
    id = CreateScene(c);
    ASSERT_FALSE(id.empty());
    std::ofstream(trigger) << "1";
    const auto del = c.Delete("/v1/scenes/" + id);
    ASSERT_TRUE(del);
    EXPECT_EQ(del->status, 503) << del->body;
    EXPECT_EQ(Json::parse(del->body).value("code", ""), "storage") << del->body;
    const auto put = c.Put("/v1/scenes/" + id, kScene, "application/json");
    ASSERT_TRUE(put);
    EXPECT_EQ(put->status, 503) << put->body;
    EXPECT_EQ(c.Get("/v1/health")->status, 200);
    fs::remove(trigger);
  }
  ServerProcess again(CSPACE_SERVER_BIN, {"--data-dir", dir, "--no-access-log", "--no-demo-scene"});
  ASSERT_TRUE(again.ok());
  httplib::Client c("127.0.0.1", again.port());
  const auto get = c.Get("/v1/scenes/" + id);
  ASSERT_TRUE(get);
  EXPECT_EQ(get->status, 200) << "the scene whose delete failed is gone";
  EXPECT_EQ(Json::parse(get->body)["version"], 1) << "the failed PUT changed the scene";
}

TEST(FaultsE2e, AFullDiskStillAllowsDeletesThatFreeSpace) {
  const std::string dir = FreshDir("full");
  if (mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=1536k") != 0) {
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root): " << std::strerror(errno);
  }
  std::vector<std::string> ids;
  {
    ServerProcess server(CSPACE_SERVER_BIN,
                         {"--data-dir", dir, "--no-access-log", "--no-demo-scene"});
    ASSERT_TRUE(server.ok());
    httplib::Client c("127.0.0.1", server.port());
    for (int i = 0; i < 3; ++i) ids.push_back(CreateScene(c));
    ASSERT_FALSE(ids.back().empty());
    // Fill what is left of the disk.
    {
      std::ofstream filler(dir + "/filler", std::ios::binary);
      const std::string block(4096, 'x');
      while (filler.write(block.data(), block.size())) {
      }
    }
    // Writes now fail with a clear 503, and nothing acknowledged is lost...
    int refused = 0;
    for (int i = 0; i < 40; ++i) {
      const auto r = c.Post("/v1/scenes", kScene, "application/json");
      ASSERT_TRUE(r);
      if (r->status == 201) ids.push_back(Json::parse(r->body)["id"]);
      if (r->status == 503) ++refused;
      EXPECT_TRUE(r->status == 201 || r->status == 503) << r->status << " " << r->body;
    }
    EXPECT_GT(refused, 0) << "the disk never filled";
    // ...but a delete, which frees space, goes through.
    const auto del = c.Delete("/v1/scenes/" + ids[0]);
    ASSERT_TRUE(del);
    EXPECT_EQ(del->status, 204) << del->body;
    EXPECT_EQ(c.Get("/v1/health")->status, 200);
  }
  ServerProcess again(CSPACE_SERVER_BIN, {"--data-dir", dir, "--no-access-log", "--no-demo-scene"});
  ASSERT_TRUE(again.ok());
  httplib::Client c("127.0.0.1", again.port());
  EXPECT_EQ(c.Get("/v1/scenes/" + ids[0])->status, 404);
  for (std::size_t i = 1; i < ids.size(); ++i) {
    EXPECT_EQ(c.Get("/v1/scenes/" + ids[i])->status, 200) << "acknowledged scene " << i << " lost";
  }
  again.Stop(SIGTERM);
  umount2(dir.c_str(), MNT_DETACH);
}

TEST(FaultsE2e, UnusableDataDirectoriesFailWithOneLineAndExitCode2) {
  const std::string base = FreshDir("dirs");
  // A corrupt store.
  fs::create_directories(base + "/corrupt");
  std::ofstream(base + "/corrupt/scenes.sqlite3") << std::string(4096, 'z');
  auto [code, out] = RunServer("", "--data-dir " + base + "/corrupt");
  EXPECT_EQ(code, 2) << out;
  EXPECT_NE(out.find(base + "/corrupt/scenes.sqlite3"), std::string::npos) << out;
  EXPECT_NE(out.find("not a database"), std::string::npos) << out;
  // A directory where the file should be.
  fs::create_directories(base + "/dir/scenes.sqlite3");
  std::tie(code, out) = RunServer("", "--data-dir " + base + "/dir");
  EXPECT_EQ(code, 2) << out;
  EXPECT_NE(out.find("is a directory"), std::string::npos) << out;
  // A data directory that is a file.
  std::ofstream(base + "/plainfile") << "x";
  std::tie(code, out) = RunServer("", "--data-dir " + base + "/plainfile");
  EXPECT_EQ(code, 2) << out;
  // A read-only directory, for a user that may not write it (root may).
  if (getuid() == 0 && std::system("command -v runuser >/dev/null") == 0) {
    fs::create_directories(base + "/ro");
    fs::permissions(base + "/ro", fs::perms::owner_read | fs::perms::owner_exec |
                                      fs::perms::group_read | fs::perms::group_exec |
                                      fs::perms::others_read | fs::perms::others_exec);
    fs::permissions(base, fs::perms::all, fs::perm_options::add);
    std::tie(code, out) = RunServer("runuser -u nobody --", "--data-dir " + base + "/ro");
    EXPECT_EQ(code, 2) << out;
    EXPECT_NE(out.find("not writable"), std::string::npos) << out;
  }
}

// What a read-only server must answer: reads and computations on stored
// scenes as before, writes 405 read_only with Allow: GET.
void ExpectReadOnlyService(const std::string& dir, const std::string& id) {
  ServerProcess server(CSPACE_SERVER_BIN,
                       {"--data-dir", dir, "--read-only", "--no-access-log", "--no-demo-scene"});
  ASSERT_TRUE(server.ok());
  httplib::Client c("127.0.0.1", server.port());
  const auto got = c.Get("/v1/scenes/" + id);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->status, 200) << got->body;
  EXPECT_EQ(Json::parse(c.Get("/v1/scenes")->body)["total"], 1);
  const std::string robot = R"({"robot":{"outer":[[0,0],[0.2,0],[0,0.2]]}})";
  const auto cspace = c.Post("/v1/scenes/" + id + "/cspace", robot, "application/json");
  ASSERT_TRUE(cspace);
  EXPECT_EQ(cspace->status, 200) << cspace->body;
  const auto refused = {c.Post("/v1/scenes", kScene, "application/json"),
                        c.Put("/v1/scenes/" + id, kScene, "application/json"),
                        c.Delete("/v1/scenes/" + id)};
  for (const auto& r : refused) {
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 405) << r->body;
    EXPECT_EQ(Json::parse(r->body).value("code", ""), "read_only") << r->body;
    EXPECT_EQ(r->get_header_value("Allow"), "GET");
  }
  EXPECT_EQ(c.Get("/v1/scenes/" + id)->status, 200) << "a refused write changed the store";
}

TEST(FaultsE2e, AReadOnlyStoreServesReadsAndRefusesWrites) {
  const std::string base = FreshDir("readonly");
  const std::string dir = base + "/store";
  std::string id;
  {
    ServerProcess server(CSPACE_SERVER_BIN,
                         {"--data-dir", dir, "--no-access-log", "--no-demo-scene"});
    ASSERT_TRUE(server.ok());
    httplib::Client c("127.0.0.1", server.port());
    id = CreateScene(c);
    ASSERT_FALSE(id.empty());
  }
  // A writable directory, the file opened read-only.
  ExpectReadOnlyService(dir, id);
  // No store to serve.
  auto [code, out] = RunServer("", "--read-only --data-dir " + base + "/none");
  EXPECT_EQ(code, 2) << out;
  EXPECT_NE(out.find("there is no store"), std::string::npos) << out;
  // A read-only mount of the directory (as a container's read-only volume).
  const std::string ro = base + "/ro";
  fs::create_directories(ro);
  if (mount(dir.c_str(), ro.c_str(), nullptr, MS_BIND, nullptr) != 0 ||
      mount(nullptr, ro.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr) != 0) {
    umount2(ro.c_str(), MNT_DETACH);
    GTEST_SKIP() << "cannot make a read-only bind mount here (needs root): "
                 << std::strerror(errno);
  }
  std::tie(code, out) = RunServer("", "--data-dir " + ro);
  EXPECT_EQ(code, 2) << out;
  EXPECT_NE(out.find("--read-only"), std::string::npos) << "the message names the way out: " << out;
  ExpectReadOnlyService(ro, id);
  umount2(ro.c_str(), MNT_DETACH);
}

TEST(FaultsE2e, RequestsFromOtherSitesPagesAreRefused) {
  ServerProcess server(CSPACE_SERVER_BIN,
                       {"--data-dir", FreshDir("origin"), "--no-access-log", "--no-demo-scene",
                        "--allow-origin", "http://localhost:3000"});
  ASSERT_TRUE(server.ok());
  httplib::Client c("127.0.0.1", server.port());
  const std::string self = "http://127.0.0.1:" + std::to_string(server.port());
  const std::string sum =
      R"({"a":{"outer":[[0,0],[1,0],[0,1]]},"b":{"outer":[[0,0],[1,0],[0,1]]}})";
  for (const auto& [path, body] : std::vector<std::pair<std::string, std::string>>{
           {"/v1/scenes", kScene}, {"/v1/minkowski/2d", sum}}) {
    // A simple request a page elsewhere may send without a preflight.
    const auto evil = c.Post(path, {{"Origin", "http://evil.example"}}, body, "text/plain");
    ASSERT_TRUE(evil);
    EXPECT_EQ(evil->status, 403) << path;
    EXPECT_EQ(evil->get_header_value("Content-Type"), "application/problem+json");
    EXPECT_FALSE(evil->has_header("Access-Control-Allow-Origin"));
    const auto fetch_meta = c.Post(path, {{"Sec-Fetch-Site", "cross-site"}}, body, "text/plain");
    EXPECT_EQ(fetch_meta->status, 403) << path;
    const auto null_origin = c.Post(path, {{"Origin", "null"}}, body, "text/plain");
    EXPECT_EQ(null_origin->status, 403) << path;
    // The server's own page, a non-browser client and an allowed origin may.
    const auto own = c.Post(path, {{"Origin", self}, {"Sec-Fetch-Site", "same-origin"}}, body,
                            "application/json");
    EXPECT_LT(own->status, 300) << path << own->body;
    EXPECT_LT(c.Post(path, body, "application/json")->status, 300) << path;
    const auto allowed =
        c.Post(path, {{"Origin", "http://localhost:3000"}}, body, "application/json");
    EXPECT_LT(allowed->status, 300) << path;
    EXPECT_EQ(allowed->get_header_value("Access-Control-Allow-Origin"), "http://localhost:3000");
  }
  EXPECT_EQ(Json::parse(c.Get("/v1/scenes")->body)["total"], 3)
      << "a refused request stored a scene";
  // A preflight for the allowed origin; none for others.
  const auto ok = c.Options("/v1/scenes", {{"Origin", "http://localhost:3000"},
                                           {"Access-Control-Request-Method", "POST"}});
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 204);
  EXPECT_NE(ok->get_header_value("Access-Control-Allow-Methods").find("POST"), std::string::npos);
  const auto no = c.Options(
      "/v1/scenes", {{"Origin", "http://evil.example"}, {"Access-Control-Request-Method", "POST"}});
  EXPECT_FALSE(no->has_header("Access-Control-Allow-Origin"));
}

TEST(FaultsE2e, RangeIsIgnoredAndMultipartIsRefused) {
  ServerProcess server(CSPACE_SERVER_BIN,
                       {"--data-dir", FreshDir("range"), "--no-access-log", "--no-demo-scene"});
  ASSERT_TRUE(server.ok());
  httplib::Client c("127.0.0.1", server.port());
  const std::string sum =
      R"({"a":{"outer":[[0,0],[1,0],[0,1]]},"b":{"outer":[[0,0],[1,0],[0,1]]}})";
  const auto ranged = c.Post("/v1/minkowski/2d", {{"Range", "bytes=0-5"}}, sum, "application/json");
  ASSERT_TRUE(ranged);
  EXPECT_EQ(ranged->status, 200);
  EXPECT_TRUE(Json::accept(ranged->body)) << ranged->body;
  const auto bad = c.Post("/v1/minkowski/2d", {{"Range", "bytes=9-2"}}, sum, "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 416);
  EXPECT_TRUE(Json::accept(bad->body)) << "truncated problem: " << bad->body;
  httplib::MultipartFormDataItems items = {{"a", sum, "", "application/json"}};
  const auto multi = c.Post("/v1/minkowski/2d", items);
  ASSERT_TRUE(multi);
  EXPECT_EQ(multi->status, 415);
  EXPECT_EQ(Json::parse(multi->body)["type"], "/problems/unsupported-media-type");
  EXPECT_EQ(c.Get("/v1/health")->status, 200);
}

}  // namespace
}  // namespace cspace::testing
