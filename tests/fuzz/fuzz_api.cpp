// libFuzzer target: the JSON decoders of every route, through Api::Handle as
// the server calls it (in process, a real SQLite store on /dev/shm for the
// scene routes). The first byte picks the route, the rest is the body; for
// raw points (application/octet-stream on a scene's query), the rest up to
// the first newline is the query string (k=v&k=v, already decoded) and the
// bytes after it the body.
// Invariants: never a 5xx other than 503 (timeout, overload, storage),
// every answer's body parses as JSON (or is OBJ / HTML / SVG / Prometheus
// text where the route says so), every 4xx is problem+json.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cspace/server/api.h"
#include "cspace/server/cspace_cache.h"
#include "cspace/server/scene_store.h"
#include "fuzz_support.h"

namespace {

using cspace::server::Api;
using cspace::server::ApiRequest;

enum class Header { kNone, kIfMatch, kIfNoneMatch };  // taken from the input's first line

struct Route {
  const char* method;
  const char* path;
  bool raw = false;  // raw float64 points
  Header header = Header::kNone;
};

constexpr std::array kRoutes = {
    Route{"POST", "/v1/minkowski/2d"},
    Route{"POST", "/v1/cspace/2d"},
    Route{"POST", "/v1/plan/2d"},
    Route{"POST", "/v1/minkowski/3d"},
    Route{"POST", "/v1/cspace/3d"},
    Route{"POST", "/v1/plan/3d"},
    Route{"POST", "/v1/scenes"},
    Route{"POST", "/v1/scenes/{id}/cspace"},
    Route{"POST", "/v1/scenes/{id}/plan"},
    Route{"POST", "/v1/scenes/{id}/query"},
    Route{"PUT", "/v1/scenes/{id}"},
    Route{"GET", "/v1/health"},
    Route{"POST", "/v1/scenes/{id}/query", true},
    Route{"POST", "/v1/cspace/se2"},
    Route{"POST", "/v1/plan/se2"},
    Route{"POST", "/v1/scenes/{id}/plan/se2"},
    Route{"PUT", "/v1/scenes/{id}", false, Header::kIfMatch},
    Route{"GET", "/v1/scenes/{id}", false, Header::kIfNoneMatch},
    Route{"POST", "/v1/cspace/grid"},
    Route{"POST", "/v1/minkowski/implicit"},
};

struct World {
  std::unique_ptr<cspace::server::SceneStore> store;
  cspace::server::CspaceCache cache{16u << 20};
  std::unique_ptr<Api> api;
  std::string scene_id;

  World() {
    const std::string dir = "/dev/shm/cspace-fuzz-" + std::to_string(getpid());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::string error;
    store = cspace::server::SceneStore::Open(dir, &error);
    cspace::server::ApiLimits limits;
    limits.default_timeout_ms = 2000;  // keeps each input short
    limits.max_timeout_ms = 2000;
    limits.max_grid_cells = 1u << 20;
    api = std::make_unique<Api>(limits, cspace::server::Service{store.get(), &cache});
    ApiRequest create{"POST", "/v1/scenes",
                      R"({"name":"f","dimension":2,"obstacles":[{"outer":[[0,0],[2,0],[2,1],[0,1]]},
                          {"outer":[[3,3],[5,3],[4,5]],"holes":[]}]})"};
    const auto r = api->Handle(create);
    scene_id = nlohmann::json::parse(r.body).value("id", "");
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static World world;
  if (size == 0) return 0;
  const Route& route = kRoutes[data[0] % kRoutes.size()];
  std::string path = route.path;
  if (const auto at = path.find("{id}"); at != std::string::npos)
    path.replace(at, 4, world.scene_id);
  ApiRequest request{route.method, path,
                     std::string(reinterpret_cast<const char*>(data + 1), size - 1)};
  if (route.header != Header::kNone) {
    const std::size_t newline = request.body.find('\n');
    const std::string value = request.body.substr(0, newline);
    request.body = newline == std::string::npos ? "" : request.body.substr(newline + 1);
    (route.header == Header::kIfMatch ? request.if_match : request.if_none_match) = value;
  }
  if (route.raw) {
    request.content_type = "application/octet-stream";
    const std::size_t newline = request.body.find('\n');
    const std::string query = request.body.substr(0, newline);
    request.body = newline == std::string::npos ? "" : request.body.substr(newline + 1);
    for (std::size_t at = 0; at <= query.size();) {
      const std::size_t amp = std::min(query.find('&', at), query.size());
      const std::string item = query.substr(at, amp - at);
      const std::size_t eq = item.find('=');
      request.query[item.substr(0, eq)] = eq == std::string::npos ? "" : item.substr(eq + 1);
      at = amp + 1;
    }
  }
  const cspace::server::ApiResponse r = world.api->Handle(request);
  CSPACE_FUZZ_CHECK(r.status < 500 || r.status == 503, "status %d on %s: %s", r.status,
                    path.c_str(), r.body.substr(0, 300).c_str());
  if (r.content_type.find("json") != std::string::npos) {
    CSPACE_FUZZ_CHECK(nlohmann::json::accept(r.body), "%s answered invalid JSON: %s", path.c_str(),
                      r.body.substr(0, 300).c_str());
  }
  if (r.status >= 400) {
    CSPACE_FUZZ_CHECK(r.content_type == "application/problem+json", "%d with %s", r.status,
                      r.content_type.c_str());
  }
  return 0;
}
