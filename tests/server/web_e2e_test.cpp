// The web page at "/" in headless Chromium against the real server: it lists
// the stored scenes, draws the demo scene with its C-obstacles, plans between
// the start and goal given in its URL (the code path of two clicks) and shows
// the path.
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <thread>

#include "server_process.h"

namespace cspace::testing {
namespace {

// Percent-encodes a query parameter value.
std::string Encode(const std::string& s) {
  std::string out;
  char buf[4];
  for (unsigned char ch : s) {
    if (std::isalnum(ch) || ch == '-' || ch == '.' || ch == '_') {
      out += static_cast<char>(ch);
    } else {
      std::snprintf(buf, sizeof buf, "%%%02X", ch);
      out += buf;
    }
  }
  return out;
}

std::string Shell(const std::string& cmd) {
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  std::size_t n;
  while (p && (n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  if (p) pclose(p);
  return out;
}

// The command line of headless Chromium that prints the DOM of `url` once
// the page is idle (or after 15 s of virtual time); empty without Chromium.
std::string DumpDomCommand(const std::string& profile, const std::string& url) {
  const std::string chromium = Shell("command -v chromium || command -v chromium-browser");
  if (chromium.empty()) return {};
  return "timeout 90 " + chromium.substr(0, chromium.find('\n')) +
         " --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run "
         "--user-data-dir=" +
         profile + " --virtual-time-budget=15000 --dump-dom '" + url + "' 2>/dev/null";
}

// Loads url in headless Chromium (its profile under dir) into *dom; fails
// the test when Chromium is missing or prints nothing.
void LoadPage(const std::string& dir, const std::string& url, std::string* dom) {
  const std::string command = DumpDomCommand(dir + "/chromium-profile", url);
  ASSERT_FALSE(command.empty())
      << "chromium is not installed (scripts/install-deps.sh installs it)";
  *dom = Shell(command);
  ASSERT_FALSE(dom->empty()) << "chromium printed nothing";
}

TEST(WebE2e, PagePlansOnAStoredSceneInHeadlessChromium) {
  const std::string dir = ::testing::TempDir() + "/cspace-web";
  std::filesystem::remove_all(dir);
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", dir, "--no-access-log"});
  ASSERT_TRUE(server.ok());
  httplib::Client c("127.0.0.1", server.port());
  auto page = c.Get("/");
  ASSERT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  // No CDN: the only URLs in the page are the SVG namespace.
  for (std::size_t at = page->body.find("http"); at != std::string::npos;
       at = page->body.find("http", at + 1)) {
    EXPECT_EQ(page->body.compare(at, 26, "http://www.w3.org/2000/svg"), 0)
        << page->body.substr(at, 60);
  }
  const auto scenes = nlohmann::json::parse(c.Get("/v1/scenes")->body);
  ASSERT_EQ(scenes["total"], 1);
  const std::string id = scenes["scenes"][0]["id"];
  const std::string url = "http://127.0.0.1:" + std::to_string(server.port()) + "/?scene=" + id +
                          "&start=2,2&goal=17,6";
  std::string dom;
  ASSERT_NO_FATAL_FAILURE(LoadPage(dir, url, &dom));
  EXPECT_NE(dom.find("data-state=\"planned:found\""), std::string::npos) << dom.substr(0, 2000);
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(dom, m, std::regex("<polyline id=\"path\"[^>]*points=\"([^\"]+)\"")))
      << "no path drawn";
  const std::string points = m[1];
  EXPECT_GE(std::count(points.begin(), points.end(), ','), 2) << points;  // at least two points
  EXPECT_NE(dom.find("<g id=\"c-obstacles\"><path"), std::string::npos) << "no C-obstacles drawn";
  EXPECT_NE(dom.find("demo: a room with furniture"), std::string::npos) << "scene list missing";
  // The grid panel drew its slice of the G surface (+) sphere.
  EXPECT_NE(dom.find("<div id=\"grid-view\" data-state=\"drawn\"><svg"), std::string::npos)
      << "no grid slice drawn";
  EXPECT_NE(dom.find("<g id=\"cspace\""), std::string::npos);
  // The server answered the page's requests: the scene's C-space was computed once and reused.
  const std::string metrics = c.Get("/metrics")->body;
  EXPECT_NE(metrics.find("route=\"/v1/scenes/{id}/plan\",status=\"200\"} 1"), std::string::npos)
      << metrics;
  EXPECT_NE(metrics.find("cspace_cache_hits_total"), std::string::npos);
}

// A scene of curved obstacles, planned for a disk robot: the page draws the
// disk as a circle and the capsule as a round-capped stroke, and plans.
TEST(WebE2e, PageDrawsCurvedObstaclesAndPlansForADisk) {
  const std::string dir = ::testing::TempDir() + "/cspace-web-curved";
  std::filesystem::remove_all(dir);
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", dir, "--no-access-log"});
  ASSERT_TRUE(server.ok());
  httplib::Client c("127.0.0.1", server.port());
  const nlohmann::json scene = {
      {"name", "round"},
      {"dimension", 2},
      {"obstacles",
       {{{"disk", 2}, {"center", {8, 4}}}, {{"capsule", {{14, 0}, {14, 6}}}, {"radius", 0.5}}}}};
  const auto created = c.Post("/v1/scenes", scene.dump(), "application/json");
  ASSERT_TRUE(created);
  ASSERT_EQ(created->status, 201) << created->body;
  const std::string id = nlohmann::json::parse(created->body)["id"];
  const std::string url = "http://127.0.0.1:" + std::to_string(server.port()) + "/?scene=" + id +
                          "&robot=disk&start=5.5,0&goal=15.2,3";
  std::string dom;
  ASSERT_NO_FATAL_FAILURE(LoadPage(dir, url, &dom));
  EXPECT_NE(dom.find("data-state=\"planned:found\""), std::string::npos) << dom.substr(0, 2000);
  EXPECT_NE(dom.find("<circle cx=\"8\" cy=\"-4\" r=\"2\""), std::string::npos) << "no disk drawn";
  EXPECT_NE(dom.find("stroke-linecap=\"round\""), std::string::npos) << "no capsule drawn";
  // The C-obstacles with their exact arcs: the disk's of radius 2.4 (2 +
  // the robot's 0.4, plus the pieces' lift).
  const std::size_t group = dom.find("<g id=\"c-obstacles\">");
  ASSERT_NE(group, std::string::npos);
  const std::string drawn = dom.substr(group, dom.find("</g>", group) - group);
  EXPECT_NE(drawn.find("A2.4"), std::string::npos) << drawn.substr(0, 2000);
  // A B-spline obstacle (a ring of pieces): drawn as chords of its curve
  // (its first point, then points on the curve), its C-obstacle too.
  const nlohmann::json blob = {{"name", "blob"},
                               {"dimension", 2},
                               {"obstacles",
                                {{{"outer",
                                   {{{"bspline",
                                      {{"degree", 2},
                                       {"knots", {0, 0, 0, 1, 2, 2, 2}},
                                       {"points", {{10, 0}, {12, 0}, {12, 2}, {10, 2}}}}}},
                                    {{"line", {{10, 2}, {10, 0}}}}}}}}}};
  const auto blob_created = c.Post("/v1/scenes", blob.dump(), "application/json");
  ASSERT_EQ(blob_created->status, 201) << blob_created->body;
  const std::string blob_id = nlohmann::json::parse(blob_created->body)["id"];
  ASSERT_NO_FATAL_FAILURE(LoadPage(dir,
                                   "http://127.0.0.1:" + std::to_string(server.port()) +
                                       "/?scene=" + blob_id +
                                       "&robot=disk&start=9.3,-0.8&goal=12.7,2.8",
                                   &dom));
  EXPECT_NE(dom.find("data-state=\"planned:found\""), std::string::npos) << dom.substr(0, 2000);
  EXPECT_NE(dom.find("d=\"M10,0 L"), std::string::npos) << "no B-spline obstacle drawn";
  EXPECT_NE(dom.find("<g id=\"c-obstacles\"><path"), std::string::npos) << "no C-obstacles drawn";
  const std::string metrics = c.Get("/metrics")->body;
  EXPECT_NE(metrics.find("route=\"/v1/scenes/{id}/plan\",status=\"200\"} 2"), std::string::npos)
      << metrics;
}

// A page on another origin (served here from another port) tries what any
// web page may do without asking: no-cors text/plain POSTs to the local
// server, to create a scene and to run a computation. The browser sends them;
// the server must refuse both (403), so nothing is stored or computed.
TEST(WebE2e, PageOnAnotherOriginCannotDriveTheServer) {
  const std::string dir = ::testing::TempDir() + "/cspace-web-xsite";
  std::filesystem::remove_all(dir);
  ServerProcess server(CSPACE_SERVER_BIN,
                       {"--data-dir", dir, "--no-access-log", "--no-demo-scene"});
  ASSERT_TRUE(server.ok());
  const std::string target = "http://127.0.0.1:" + std::to_string(server.port());
  const std::string page = R"(<!doctype html><html><body><p id="out">waiting</p><script>
const post = (path, body) => fetch(")" +
                           target + R"(" + path,
    {method: "POST", mode: "no-cors", headers: {"Content-Type": "text/plain"}, body});
Promise.allSettled([
  post("/v1/scenes", '{"name":"planted","dimension":2,"obstacles":[{"outer":[[0,0],[1,0],[0,1]]}]}'),
  post("/v1/minkowski/2d", '{"a":{"outer":[[0,0],[1,0],[0,1]]},"b":{"outer":[[0,0],[1,0],[0,1]]}}'),
]).then(r => { document.getElementById("out").textContent = "sent " + r.length; });
</script></body></html>)";
  httplib::Server other;
  other.Get("/", [&](const httplib::Request&, httplib::Response& res) {
    res.set_content(page, "text/html");
  });
  const int other_port = other.bind_to_any_port("127.0.0.1");
  std::thread serve([&] { other.listen_after_bind(); });
  const std::string command = DumpDomCommand(
      dir + "/chromium-profile", "http://localhost:" + std::to_string(other_port) + "/");
  const std::string dom = command.empty() ? std::string() : Shell(command);
  other.stop();
  serve.join();
  ASSERT_FALSE(command.empty())
      << "chromium is not installed (scripts/install-deps.sh installs it)";
  EXPECT_NE(dom.find("sent 2"), std::string::npos) << "the page did not send: " << dom;
  httplib::Client c("127.0.0.1", server.port());
  EXPECT_EQ(nlohmann::json::parse(c.Get("/v1/scenes")->body)["total"], 0)
      << "a page on another origin stored a scene";
  const std::string metrics = c.Get("/metrics")->body;
  EXPECT_NE(metrics.find("status=\"403\"} 2"), std::string::npos)
      << "the browser's two requests were not refused:\n"
      << metrics;
  EXPECT_EQ(metrics.find("route=\"/v1/minkowski/2d\",status=\"200\""), std::string::npos)
      << "the other origin's computation ran";
}

TEST(WebE2e, SvgPictureOfAScene) {
  const std::string dir = ::testing::TempDir() + "/cspace-svg";
  std::filesystem::remove_all(dir);
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", dir, "--no-access-log"});
  ASSERT_TRUE(server.ok());
  httplib::Client c("127.0.0.1", server.port());
  const std::string id = nlohmann::json::parse(c.Get("/v1/scenes")->body)["scenes"][0]["id"];
  const std::string robot = Encode(R"({"outer":[[-0.4,-0.4],[0.4,-0.4],[0.4,0.4],[-0.4,0.4]]})");
  const std::string path = Encode("[[2,2],[9,6],[17,6]]");
  auto r = c.Get("/v1/scenes/" + id + "/render.svg?robot=" + robot + "&path=" + path);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "image/svg+xml");
  EXPECT_EQ(r->body.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  // The demo scene's nine obstacles, each a grey path.
  std::size_t grey = 0;
  for (std::size_t at = r->body.find("<path fill=\"#888\""); at != std::string::npos;
       at = r->body.find("<path fill=\"#888\"", at + 1)) {
    ++grey;
  }
  EXPECT_EQ(grey, 9u);
  EXPECT_NE(r->body.find("<g id=\"c-obstacles\">"), std::string::npos);
  EXPECT_NE(r->body.find("<polyline id=\"path\""), std::string::npos);
  EXPECT_EQ(c.Get("/v1/scenes/" + id + "/render.svg?path=%5Bnot")->status, 400);
}

// A turning bar in an L corridor: the page plans over (x, y, heading) on
// the scene (/plan/se2) and draws the bar's footprints along the path;
// render.svg draws them for a path of poses, instead of one heading's
// C-obstacles.
TEST(WebE2e, PageAndPictureDrawATurningRobotsFootprints) {
  const std::string dir = ::testing::TempDir() + "/cspace-web-se2";
  std::filesystem::remove_all(dir);
  ServerProcess server(CSPACE_SERVER_BIN, {"--data-dir", dir, "--no-access-log"});
  ASSERT_TRUE(server.ok());
  httplib::Client c("127.0.0.1", server.port());
  auto box = [](double x0, double y0, double x1, double y1) {
    return nlohmann::json{{"outer", {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}};
  };
  const nlohmann::json scene = {{"name", "corridor"},
                                {"dimension", 2},
                                {"obstacles",
                                 {box(-1, -1, 11, 0), box(-1, 1, 9, 11), box(10, 0, 11, 11),
                                  box(-1, 0, 0, 1), box(9, 10, 10, 11)}}};
  const auto created = c.Post("/v1/scenes", scene.dump(), "application/json");
  ASSERT_TRUE(created);
  ASSERT_EQ(created->status, 201) << created->body;
  const std::string id = nlohmann::json::parse(created->body)["id"];
  // The bar is 8 x 2 half-heights: 1.2 x 0.3, too long to pass the corner end-on.
  const std::string url = "http://127.0.0.1:" + std::to_string(server.port()) + "/?scene=" + id +
                          "&robot=bar&half=0.15&start=1.5,0.5,0&goal=9.5,8,90";
  std::string dom;
  ASSERT_NO_FATAL_FAILURE(LoadPage(dir, url, &dom));
  EXPECT_NE(dom.find("data-state=\"planned:found\""), std::string::npos) << dom.substr(0, 2000);
  EXPECT_NE(dom.find("<g id=\"footprints\"><path"), std::string::npos) << "no footprints drawn";
  EXPECT_NE(dom.find("turned"), std::string::npos) << "the status does not say it turned";
  const std::string metrics = c.Get("/metrics")->body;
  EXPECT_NE(metrics.find("route=\"/v1/scenes/{id}/plan/se2\",status=\"200\"} 1"), std::string::npos)
      << metrics;

  const std::string robot =
      Encode(R"({"outer":[[-0.6,-0.15],[0.6,-0.15],[0.6,0.15],[-0.6,0.15]]})");
  const std::string path = Encode("[[1.5,0.5,0],[9.5,0.5,0],[9.5,0.5,1.5707963267948966]]");
  auto r = c.Get("/v1/scenes/" + id + "/render.svg?robot=" + robot + "&path=" + path);
  ASSERT_EQ(r->status, 200) << r->body;
  const std::size_t group = r->body.find("<g id=\"footprints\">");
  ASSERT_NE(group, std::string::npos) << r->body;
  EXPECT_EQ(r->body.find("<g id=\"c-obstacles\">"), std::string::npos);
  // Three poses, three footprints; the last one upright about (9.5, 0.5):
  // x from 9.35 to 9.65, y from -0.1 to 1.1 (SVG flips y).
  std::size_t drawn = 0;
  for (std::size_t at = r->body.find("fill=\"#13c\" fill-opacity", group); at != std::string::npos;
       at = r->body.find("fill=\"#13c\" fill-opacity", at + 1)) {
    ++drawn;
  }
  EXPECT_EQ(drawn, 3u);
  EXPECT_NE(r->body.find("d=\"M9.65,0.1 L9.65,-1.1 L9.35,-1.1 L9.35,0.1 Z\""), std::string::npos)
      << r->body;
}

}  // namespace
}  // namespace cspace::testing
