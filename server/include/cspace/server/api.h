#pragma once
// The request/response core shared by the HTTP server and the offline CLI:
// one Api object maps (method, path, body) to a status and a JSON body. It
// knows nothing of sockets, so `cspace minkowski2d` answers exactly what
// POST /v1/minkowski/2d answers.

#include <atomic>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace cspace::server {

struct ApiLimits {
  std::size_t max_body_bytes = 16u << 20;              // 16 MiB
  std::size_t max_vertices_per_polygon = 250000;       // per polygon, all rings
  std::size_t max_vertices_per_request = 500000;       // all polygons of a request
  int max_json_depth = 64;                             // nesting of arrays and objects
  std::size_t max_grid_cells = std::size_t{64} << 20;  // planning grids, 64 M cells
  double default_timeout_ms = 60000;  // a request's deadline unless it sets timeout_ms
  double max_timeout_ms = 600000;     // ceiling of timeout_ms
  // Budgets of the 2D sums (per sum; minkowski_sum_2d.h) and of the 3D
  // overlay edges (per request, about 150 bytes each); each has its own code
  // when exceeded.
  std::size_t max_candidate_pairs = 200'000'000;      // too_many_candidate_pairs
  std::size_t max_crossings = 4'000'000;              // too_many_crossings
  std::size_t max_convolution_segments = 20'000'000;  // too_many_convolution_segments
  std::size_t max_overlay_edges_3d = 20'000'000;      // too_many_edges_3d
};

struct ApiRequest {
  std::string method;  // "GET", "POST", ...
  std::string path;    // "/v1/minkowski/2d"
  std::string body;
  std::string format = {};  // the ?format= query parameter: "", "json" or "obj"
  std::map<std::string, std::string> query = {};  // all query parameters
  std::string authorization = {};                 // the Authorization header
  std::string content_type = {};  // the body's: JSON unless it names CBOR or MessagePack
  std::string accept = {};        // the Accept header: the answer's format likewise
  std::string if_match = {};       // the If-Match header (scene writes)
  std::string if_none_match = {};  // the If-None-Match header (scene reads)
  const std::atomic<bool>* cancel = nullptr;  // true once the client has gone
};

struct ApiResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::string allow;       // for 405: the methods the path accepts
  std::string route = {};  // the matched route template, e.g. "/v1/scenes/{id}" (metrics)
  std::vector<std::pair<std::string, std::string>> headers = {};  // extra response headers
};

class SceneStore;
class CspaceCache;
class Metrics;
class Admission;

// The stateful parts a server process has and the offline CLI has not.
struct Service {
  SceneStore* store = nullptr;  // stored scenes (/v1/scenes...); absent: those routes are 404
  CspaceCache* cache = nullptr;
  Metrics* metrics = nullptr;  // GET /metrics
  std::string token;           // when set, mutating scene routes need "Authorization: Bearer token"
  std::size_t max_query_points = 1000000;  // per /query request
  // Bounds the computations running at once (POST/PUT routes and pictures);
  // absent: no bound (the CLI runs one request).
  Admission* admission = nullptr;
  double admission_wait_ms = 30000;  // longest wait for a slot before 503
};

class Api {
 public:
  explicit Api(ApiLimits limits = {}, Service service = {});

  // Never throws: every failure becomes an RFC 9457 problem+json response.
  ApiResponse Handle(const ApiRequest& request) const;

  const ApiLimits& limits() const { return limits_; }

 private:
  ApiLimits limits_;
  Service service_;
};

// The semantic version of this build, e.g. "0.1.0".
const char* Version();

}  // namespace cspace::server
